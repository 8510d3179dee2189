"""`langmap bench language`: parser accuracy on the hand-annotated gold SDCs.

Per gold set: how often the number of SDCs is right, per-field accuracy over SDC
slots (a missing or extra SDC counts as wrong in every field) for the fields the set
annotates, and whole-direction exact match over them. The thesis corpus, the user
development set and the people development set are what the parser was tuned on; the
held-out set was written before the parser and never tuned on; the late held-out set was
written after it and never run before it was committed, nor tuned on; the people held-out
set (ordinals, sides, distances, constraints, modes, headings) was written before the
parser read those fields and is never tuned on; the SAIL sets (route instructions in the style
of MacMahon's corpus: floors and pictures, counts of alleys, remarks that confirm the way) were
both written before the parser read them, the development one tuned on, the held-out one never; the
held-out routes set (run-on, typed and outdoor route instructions: "hang a left", "on your 2
o'clock", "if you reach X you've gone too far") was written before the parser read it and is never
tuned on; the routes development set, written after it, is.
"""

from __future__ import annotations

import dataclasses
import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

from bridge.messages import SDC
from bridge.schema import WireError

from .gold import ALL_FIELDS, GOLD_DIR, GoldDirection, load_gold
from .sdc import parse

# (name, gold file, tuned on it?)
SETS = (("corpus", "corpus.yaml", True), ("user", "user.yaml", True), ("held-out", "heldout.yaml", False),
        ("held-out-late", "heldout_late.yaml", False), ("people", "people.yaml", True),
        ("held-out-people", "heldout_people.yaml", False), ("sail", "sail.yaml", True),
        ("held-out-sail", "heldout_sail.yaml", False), ("routes", "routes.yaml", True),
        ("held-out-routes", "heldout_routes.yaml", False))
# column headings of the fields in the table
SHORT = {"verb": "verb", "relation": "rel", "landmark": "lmk", "nav_relation": "nav_rel", "nav_landmark": "nav_lmk",
         "ordinal": "ord", "distance": "dist", "side": "side", "constraints": "constr", "mode": "mode",
         "heading": "head", "verifications": "verify"}


@dataclass
class Score:
    name: str
    tuned: bool
    directions: int
    sdcs: int
    count: float
    fields: dict[str, Optional[float]]   # None: the set does not annotate the field
    exact: float
    ms_per_direction: float
    misses: list[dict]

    def to_dict(self, with_misses: bool) -> dict:
        out = {k: v for k, v in vars(self).items() if k != "misses"}
        if with_misses:
            out["misses"] = self.misses
        return out


def _predict(text: str) -> list[SDC]:
    try:
        return parse(text)
    except WireError:
        return []


def score(name: str, gold: list[GoldDirection], tuned: bool) -> Score:
    """Accuracy of `language.parse` against `gold`, over the fields each direction annotates."""
    right_count = exact = 0
    right = dict.fromkeys(ALL_FIELDS, 0)
    slots = dict.fromkeys(ALL_FIELDS, 0)
    misses = []
    started = time.perf_counter()
    predictions = [_predict(g.text) for g in gold]
    elapsed = time.perf_counter() - started
    for g, got in zip(gold, predictions):
        for f in g.fields:
            slots[f] += max(len(g.sdcs), len(got))
        right_count += len(got) == len(g.sdcs)
        exact += g.matches(got)
        for i in range(min(len(got), len(g.sdcs))):
            for f in g.fields:
                right[f] += getattr(got[i], f) == getattr(g.sdcs[i], f)
        if not g.matches(got):
            misses.append({"text": g.text, "gold": [dataclasses.asdict(s) for s in g.sdcs],
                           "got": [dataclasses.asdict(s) for s in got]})
    total = len(gold) or 1
    annotated = {f for g in gold for f in g.fields}
    return Score(name=name, tuned=tuned, directions=len(gold), sdcs=sum(len(g.sdcs) for g in gold),
                 count=right_count / total,
                 fields={f: right[f] / (slots[f] or 1) if f in annotated else None for f in ALL_FIELDS},
                 exact=exact / total, ms_per_direction=1000 * elapsed / total, misses=misses)


def run_bench(gold_dir: Path = GOLD_DIR) -> list[Score]:
    parse("go to the door")  # load WordNet and the tables before timing
    return [score(name, load_gold(gold_dir / file), tuned) for name, file, tuned in SETS
            if (gold_dir / file).exists()]


def render(scores: list[Score]) -> str:
    head = ["set", "tuned", "dirs", "sdcs", "#sdcs", *(SHORT[f] for f in ALL_FIELDS), "exact", "ms/dir"]
    rows = [head] + [[s.name, "yes" if s.tuned else "no", str(s.directions), str(s.sdcs), f"{s.count:.1%}",
                      *("-" if s.fields[f] is None else f"{s.fields[f]:.1%}" for f in ALL_FIELDS),
                      f"{s.exact:.1%}", f"{s.ms_per_direction:.2f}"]
                     for s in scores]
    widths = [max(len(r[i]) for r in rows) for i in range(len(head))]
    return "\n".join("  ".join(c.rjust(w) if j else c.ljust(w) for j, (c, w) in enumerate(zip(r, widths)))
                     for r in rows)


def configure(parser, command: str) -> None:
    parser.add_argument("--json", action="store_true", help="print the scores as JSON")
    parser.add_argument("--gold", type=Path, default=GOLD_DIR,
                        help="directory of gold sets (default: the shipped language/gold)")
    parser.add_argument("--misses", action="store_true", help="also list every direction not matched exactly")


def run(args) -> int:
    scores = run_bench(args.gold)
    if args.json:
        print(json.dumps({"sets": [s.to_dict(args.misses) for s in scores]}, indent=2))
        return 0
    print("language parser vs hand-annotated gold SDCs (per-field accuracy over SDC slots; - not annotated)")
    print(render(scores))
    if args.misses:
        for s in scores:
            for m in s.misses:
                print(f"\n[{s.name}] {m['text']}\n  gold: {m['gold']}\n  got:  {m['got']}")
    return 0
