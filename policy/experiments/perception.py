"""`langmap bench perception`: Table 7.4's rows and Table 7.5 with a detector that errs.

Thesis §7.4's numbers are for a simulated detector that sees every object in view with the
right label; its robots (§7.2-7.3) had a real one. This sweeps the simulated detector's miss
rate and false-detection rate (bridge/detection.py) over every Table 7.4 row and Table 7.5's
"with language" condition, each cell twice: with the mapper expecting the detector's faults
(its `detector` model set to the robot's characterization, mapper/observe.py) and with the
mapper assuming a perfect detector. Runs go through table7's trials and pool, so a cell's
runs are exactly `langmap bench table7.4 --miss-rate R --false-rate F` runs.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from ..learning import rollouts
from ..learning.progress import wanted
from .perception_picture import draw
from .table7 import (ENVIRONMENTS, KITCHEN_COMMAND, THESIS_TABLE_7_4, Trial, add_trial_arguments, crash_notes,
                     hydrant_trials, run_groups, summarize)

MISS_RATES = (0.0, 0.1, 0.2, 0.3)
FALSE_RATES = (0.0, 0.05, 0.2)
GOAL = (0.2, 0.05)          # the cell the goal is stated for: 20% misses, 0.05 false detections per observation
GOAL_POINTS = 5.0           # ... every Table 7.4 row within this many points of its perfect-detector success


def configure(parser, command: str) -> None:
    parser.description = (f"{parser.description}. Each cell runs with the mapper expecting the faults "
                          "(detector model on) and assuming a perfect detector (off).")
    parser.add_argument("--runs", type=int, default=10, help="runs per row and cell (default %(default)s)")
    parser.add_argument("--miss-rates", type=float, nargs="+", default=list(MISS_RATES), metavar="P",
                        help="miss rates to sweep (default %(default)s)")
    parser.add_argument("--false-rates", type=float, nargs="+", default=list(FALSE_RATES), metavar="F",
                        help="false detections per observation to sweep (default %(default)s)")
    add_trial_arguments(parser)
    parser.add_argument("--picture", default=None, metavar="PNG",
                        help="also draw one run with a missed look and a false detection (Fig 7.6 layout)")
    parser.add_argument("--no-sweep", action="store_true", help="only the picture (with --picture)")
    parser.add_argument("--json", action="store_true", help="print the results as one JSON object")


def cells(miss_rates, false_rates) -> list[tuple[float, float, bool]]:
    """(miss, false, detector model on) per condition; a perfect detector is one cell (on = off)."""
    out = []
    for miss in miss_rates:
        for false in false_rates:
            out.append((miss, false, True))
            if miss or false:
                out.append((miss, false, False))
    return out


def row_names() -> list[str]:
    return [f"{r.world} {r.range:g} m {r.relation or 'null'}" for r in THESIS_TABLE_7_4] + ["7.5 kitchen"]


def cell_trials(miss: float, false: float, aware: bool, args) -> dict[str, list[Trial]]:
    """The runs of one cell, per row: the Table 7.4 rows' "ours" runs and Table 7.5 "with language"."""
    flags = argparse.Namespace(**{**vars(args), "miss_rate": miss, "false_rate": false, "confusion": None,
                                  "no_detector_model": not aware})
    groups = {name: hydrant_trials(r.world, r.range, r.relation, args.runs, False, flags)
              for name, r in zip(row_names(), THESIS_TABLE_7_4)}
    faults = (("false_rate", false), ("miss_rate", miss))
    groups["7.5 kitchen"] = [Trial("office-kitchen", "", None, None, KITCHEN_COMMAND,
                                   env_seed=args.seed + i % ENVIRONMENTS, run_seed=args.seed + i, model=args.model,
                                   max_steps=args.max_steps, faults=faults, detector_model=aware)
                             for i in range(args.runs)]
    return groups


def _key(miss: float, false: float, aware: bool, row: str) -> str:
    return f"miss {miss:g} false {false:g} {'model' if aware else 'no model'}: {row}"


def sweep(args) -> dict:
    """Every cell's runs through one pool; per cell and row the table7 summary."""
    conditions = cells(args.miss_rates, args.false_rates)
    groups = {}
    for miss, false, aware in conditions:
        for row, trials in cell_trials(miss, false, aware, args).items():
            groups[_key(miss, false, aware, row)] = trials
    results = run_groups(groups, rollouts.from_args(args), "perception", wanted(args.quiet, args.json))
    return {"cells": [{"miss_rate": miss, "false_rate": false, "detector_model": aware,
                       "rows": {row: summarize(results[_key(miss, false, aware, row)]) for row in row_names()}}
                      for miss, false, aware in conditions]}


def cell(result: dict, miss: float, false: float, aware: bool):
    """The cell of `result` for those rates (a perfect detector's for either model setting), or None."""
    aware = aware or not (miss or false)
    return next((c for c in result["cells"] if (c["miss_rate"], c["false_rate"], c["detector_model"])
                 == (miss, false, aware)), None)


def goal_check(result: dict) -> list[str]:
    """The goal at 20% misses and 0.05 false detections: each Table 7.4 row's drop from its
    perfect-detector success, and the model against no model, when both cells were run."""
    perfect, aware, unaware = cell(result, 0.0, 0.0, True), cell(result, *GOAL, True), cell(result, *GOAL, False)
    if not (perfect and aware and unaware):
        return []
    rows = row_names()[:-1]
    drops = {row: perfect["rows"][row]["success"] - aware["rows"][row]["success"] for row in rows}
    worst = max(drops, key=drops.get)
    gain = [aware["rows"][r]["success"] - unaware["rows"][r]["success"] for r in row_names()]
    met = all(d <= GOAL_POINTS for d in drops.values())
    return [f"At {GOAL[0]:.0%} misses and {GOAL[1]:g} false detections per observation: the largest drop from the "
            f"perfect detector is {drops[worst]:.1f} points ({worst}); every Table 7.4 row within "
            f"{GOAL_POINTS:g} points: {'yes' if met else 'no'}. Model on minus off, success points per row: "
            + ", ".join(f"{g:+.0f}" for g in gain) + f" (mean {sum(gain) / len(gain):+.1f})."]


def format_sweep(result: dict, args) -> str:
    """Two tables, success % and mean distance (m), rows by cells; each entry "model on/off"."""
    names = row_names()
    pairs = [(m, f) for m in args.miss_rates for f in args.false_rates]
    lines = []
    for title, value in (("success %", lambda s: s["success"]), ("distance (m)", lambda s: s["distance"][0])):
        head = f"{title:<20}" + "".join(f"{f'{m:.0%}/{f:g}':>12}" for m, f in pairs)
        lines += [head, "-" * len(head)]
        for row in names:
            entries = []
            for m, f in pairs:
                on, off = cell(result, m, f, True), cell(result, m, f, False)
                a = value(on["rows"][row])
                b = value(off["rows"][row]) if (m or f) else a
                entries.append("-" if a is None else f"{a:.0f}/{b:.0f}" if b is not None else f"{a:.0f}/-")
            lines.append(f"{row:<20}" + "".join(f"{e:>12}" for e in entries))
        lines.append("")
    lines.append(f"Columns: miss rate / false detections per observation; entries: mapper with the detector "
                 f"model / assuming a perfect detector. {args.runs} runs per row and cell over "
                 f"{min(args.runs, ENVIRONMENTS)} environments (Table 7.4 rows: the thesis' hydrant-cone rooms; "
                 f"7.5 kitchen: \"{KITCHEN_COMMAND}\").")
    lines += goal_check(result)
    lines += crash_notes([s for c in result["cells"] for s in c["rows"].values()])
    return "\n".join(lines)


def run(args) -> int:
    rates = list(args.miss_rates) + list(args.false_rates)
    if args.runs < 1 or any(not 0 <= r for r in rates) or any(r > 1 for r in args.miss_rates):
        print(f"langmap {args.command}: --runs must be at least 1, miss rates in [0, 1] and false "
              "rates at least 0", file=sys.stderr)
        return 2
    try:
        rollouts.from_args(args)
    except rollouts.BackendError as exc:
        print(f"langmap {args.command}: {exc}", file=sys.stderr)
        return 2
    if args.no_sweep and not args.picture:
        print(f"langmap {args.command}: --no-sweep draws the picture only: give --picture PNG", file=sys.stderr)
        return 2
    started = time.monotonic()
    result = {"cells": []} if args.no_sweep else sweep(args)
    result.update(runs=args.runs, seed=args.seed)
    if args.picture:
        result["picture"] = draw(args.picture, seed=args.seed, model=args.model)
    result["wall_time_s"] = round(time.monotonic() - started, 1)
    if args.json:
        print(json.dumps(result))
    else:
        if not args.no_sweep:
            print(format_sweep(result, args))
        if args.picture:
            print(f"picture: {args.picture} ({result['picture']})")
        print(f"wall time {result['wall_time_s']:.0f} s")
    return 0
