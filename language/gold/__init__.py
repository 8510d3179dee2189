"""Hand-annotated gold directions, one compact line per SDC.

A line is "verb | relation | landmark | nav_relation | nav_landmark", empty or missing
trailing parts null, then any keyed parts for what people add (docs/contracts.md, "What a
clause carries"): `ordinal=2` (`last` is -1), `distance=3.05 m`, `distance=2 block`,
`side=left`, `mode=quickly`, `heading=back`, one `constraint=[not ]RELATION, LANDMARK[,
SIDE]` per path constraint and one `verify=RELATION, LANDMARK[, SIDE]` per remark that
confirms the clause. A file annotates the thesis' five fields unless its top-level
`annotates` says `all`; a field it does not annotate is not scored. The YAML files beside this
module ship with the package so that `langmap bench language` runs from an install.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import yaml

from bridge.messages import SDC, Distance, PathConstraint, Verification
from bridge.schema import WireError, decode, encode

GOLD_DIR = Path(__file__).resolve().parent
FIELDS = ("verb", "relation", "landmark", "nav_relation", "nav_landmark")
ALL_FIELDS = tuple(f.name for f in dataclasses.fields(SDC))
LISTS = {"constraint": "constraints", "verify": "verifications"}   # a keyed part per list item
KEYS = tuple(f for f in ALL_FIELDS if f not in FIELDS and f not in LISTS.values()) + tuple(LISTS)


@dataclass(frozen=True)
class GoldDirection:
    group: str
    text: str
    sdcs: tuple[SDC, ...]
    fields: tuple[str, ...] = FIELDS   # the fields this direction's file annotates

    def view(self, sdcs) -> tuple[tuple, ...]:
        """`sdcs` reduced to the annotated fields, to compare with `self.view(self.sdcs)`."""
        return tuple(tuple(getattr(s, f) for f in self.fields) for s in sdcs)

    def matches(self, sdcs) -> bool:
        return self.view(sdcs) == self.view(self.sdcs)


def _constraint(value: str) -> PathConstraint:
    relation, *rest = [p.strip() for p in value.split(",")]
    negated = relation.startswith("not ")
    relation = relation[4:].strip() if negated else relation
    if not relation or len(rest) > 2:
        raise ValueError("is not '[not ]relation, landmark[, side]'")
    landmark = rest[0] if rest and rest[0] not in ("", "-") else None
    return PathConstraint(relation, landmark, rest[1] if len(rest) == 2 else None, negated)


def _verification(value: str) -> Verification:
    parts = [p.strip() for p in value.split(",")]
    if not 2 <= len(parts) <= 3 or not all(parts):
        raise ValueError("is not 'relation, landmark[, side]'")
    return Verification(*parts)


def _keyed(key: str, value: str):
    if key == "ordinal":
        return -1 if value == "last" else int(value)
    if key == "distance":
        number, _, unit = value.partition(" ")
        return Distance(float(number), unit.strip())
    if key == "constraint":
        return _constraint(value)
    if key == "verify":
        return _verification(value)
    return value


def sdc_from_gold(line: str) -> SDC:
    """The SDC of one compact gold line; a malformed line raises ValueError naming it."""
    parts = [p.strip() for p in line.split("|")]
    positional = []
    while parts and "=" not in parts[0]:
        positional.append(parts.pop(0) or None)
    if len(positional) > len(FIELDS):
        raise ValueError(f"gold SDC {line!r} has more than {len(FIELDS)} fields")
    values = dict(zip(FIELDS, positional))
    lists: dict[str, list] = {name: [] for name in LISTS.values()}
    for part in parts:
        key, sep, value = (p.strip() for p in part.partition("="))
        if not sep or key not in KEYS:
            raise ValueError(f"gold SDC {line!r}: part {part!r} is not one of {', '.join(k + '=' for k in KEYS)}")
        if key not in LISTS and key in values:
            raise ValueError(f"gold SDC {line!r}: {key} given twice")
        try:
            parsed = _keyed(key, value)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"gold SDC {line!r}: {key}={value!r} ({exc})") from None
        if key in LISTS:
            lists[LISTS[key]].append(parsed)
        else:
            values[key] = parsed
    sdc = SDC(**values, **lists)
    try:
        decode(SDC, encode(sdc), "sdc")
    except WireError as exc:
        raise ValueError(f"gold SDC {line!r}: {exc}") from None
    return sdc


def load_gold(path: Path) -> list[GoldDirection]:
    """Every direction of a gold file; top-level keys are groups (basic, complex, ...),
    besides `annotates`."""
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    annotates = data.pop("annotates", None)
    if annotates not in (None, "all"):
        raise ValueError(f"{path}: annotates must be 'all' or absent, got {annotates!r}")
    fields = ALL_FIELDS if annotates == "all" else FIELDS
    return [GoldDirection(group, item["text"], tuple(sdc_from_gold(s) for s in item["sdcs"]), fields)
            for group, items in data.items() for item in items]


UTTERANCES = "utterances.yaml"   # utterances said while a command runs, with their kind (not directions)


@dataclass(frozen=True)
class GoldUtterance:
    """One utterance said while `running` runs: its kind and what it carries."""

    text: str
    kind: str
    control: Optional[str] = None
    reject: Optional[str] = None
    relations: tuple[tuple[str, str, str], ...] = ()   # (relation, figure label, ground label)


def load_utterances(path: Path = GOLD_DIR / UTTERANCES) -> tuple[dict, list[GoldUtterance]]:
    """The running command ({command, landmark, place}) and the utterances of an utterance gold file."""
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    items = [GoldUtterance(item["text"], item["kind"], item.get("control"), item.get("reject"),
                           tuple(tuple(p.strip() for p in r.split("|")) for r in item.get("relations", ())))
             for item in data["utterances"]]
    return data["running"], items
