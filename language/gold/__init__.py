"""Hand-annotated gold directions: "verb | relation | landmark | nav_relation | nav_landmark" per SDC.

The YAML files beside this module are the parser's gold sets, shipped with the package so
that `langmap bench language` runs from an install; the compact form keeps them readable;
empty or missing trailing fields are null.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from bridge.messages import SDC

GOLD_DIR = Path(__file__).resolve().parent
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
    """Every direction of a gold file; top-level keys are groups (basic, complex, ...)."""
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    return [GoldDirection(group, item["text"], tuple(sdc_from_gold(s) for s in item["sdcs"]))
            for group, items in data.items() for item in items]
