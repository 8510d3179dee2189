"""Gold SDC fixtures: "verb | relation | landmark | nav_relation | nav_landmark" per SDC.

The compact form keeps the hand-annotated gold (tests/fixtures/language/) readable; empty
or missing trailing fields are null.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from bridge.messages import SDC

FIXTURE_DIR = Path(__file__).resolve().parent.parent / "tests" / "fixtures" / "language"
FIELDS = ("verb", "relation", "landmark", "nav_relation", "nav_landmark")


@dataclass(frozen=True)
class GoldDirection:
    group: str
    text: str
    sdcs: tuple[SDC, ...]


def sdc_from_gold(line: str) -> SDC:
    parts = [p.strip() or None for p in line.split("|")]
    if len(parts) > len(FIELDS):
        raise ValueError(f"gold SDC {line!r} has more than {len(FIELDS)} fields")
    return SDC(**dict(zip(FIELDS, parts)))


def load_gold(path: Path) -> list[GoldDirection]:
    """Every direction of a fixture file; top-level keys are groups (basic, complex, ...)."""
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    return [GoldDirection(group, item["text"], tuple(sdc_from_gold(s) for s in item["sdcs"]))
            for group, items in data.items() for item in items]
