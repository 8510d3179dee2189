"""`langmap bench dialogue`: asking when the words do not decide, on Table 7.4's worlds (thesis §9.3).

Each row runs the same trials (worlds, seeds) three ways: without dialogue (Table 7.4 as it is),
with the policy asking and the oracle (bridge/sim/answering.py) answering from the world's goal,
and with the policy asking and nobody answering (it carries on with its best guess). "go to the
hydrant" in 2H1C is ambiguous; "behind the cone" in 1H1C and 1H2C is not, and should not make it
ask. The trials are Table 7.4's (policy/experiments/table7.py), scored by `record.reached`.
A second table (policy/experiments/corrections.py) corrects a wrong first heading once mid-run,
beside no correction and a restart with the corrected command; a third (policy/experiments/
across.py) goes back across clauses on the two-cones world, beside the same runs with final stops.
"""

from __future__ import annotations

import json
import time
from dataclasses import replace

from bridge.sim import detector

from ..learning import rollouts
from ..learning.progress import wanted
from ..runs.record import SUCCESS_RADIUS_M, Run
from . import across, corrections
from .table7 import (ENVIRONMENTS, _pct, _pm, add_trial_arguments, crash_notes, hydrant_trials, refused, run_groups,
                     summarize)

SCENARIOS = (("2H1C", None), ("1H1C", "behind"), ("1H2C", "behind"))
CONDITIONS = (("without", None), ("oracle", "oracle"), ("silent", "silent"))
SENSOR_RANGE = 3.0   # Table 7.4's rows


def configure(parser, command: str) -> None:
    parser.description = (f"{parser.description}. Each row: the same runs without dialogue, with the oracle "
                          "answering and with nobody answering; in process, like bench table7.4.")
    parser.add_argument("--runs", type=int, default=10,
                        help="runs per row and condition (default %(default)s, one per world: minutes, not an hour, "
                             "on a shared 2-core machine; the issue's 100 is --runs 100)")
    add_trial_arguments(parser)
    parser.add_argument("--json", action="store_true", help="print the results as one JSON object")
    parser.add_argument("--no-corrections", dest="corrections", action="store_false",
                        help="skip the table of a wrong heading corrected once mid-run")
    parser.add_argument("--no-across", dest="across", action="store_false",
                        help="skip the table of going back across clauses (the two-cones world)")
    detector.add_arguments(parser)


def questions(results: list) -> dict:
    """Questions per run, and the share of runs (%) with at least one."""
    n = len(results)
    asked = [len(r.questions) if isinstance(r, Run) else 0 for r in results]
    return {"per_run": round(sum(asked) / n, 2) if n else None,
            "runs_asking": round(100.0 * sum(a > 0 for a in asked) / n, 1) if n else None}


def dialogue_rows(args) -> list[dict]:
    groups = {}
    for world, relation in SCENARIOS:
        trials = hydrant_trials(world, SENSOR_RANGE, relation, args.runs, False, args)
        for condition, dialogue in CONDITIONS:
            groups[f"{world} {relation or 'null'}, {condition}"] = [replace(t, dialogue=dialogue) for t in trials]
    results = run_groups(groups, rollouts.from_args(args), "dialogue", wanted(args.quiet, args.json))
    rows = []
    for world, relation in SCENARIOS:
        name = f"{world} {relation or 'null'}"
        rows.append({"row": name, "text": hydrant_trials(world, SENSOR_RANGE, relation, 1, False, args)[0].text,
                     **{condition: {**summarize(results[f"{name}, {condition}"]),
                                    "questions": questions(results[f"{name}, {condition}"])}
                        for condition, _ in CONDITIONS}})
    return rows


def _per_run(value) -> str:
    return "-" if value is None else f"{value:.2f}"


def format_rows(result: dict) -> str:
    head = (f"{'Row':<12} {'Condition':<9} | {'Success %':>9} {'Distance (m)':>13} {'Decisions':>12} | "
            f"{'Questions/run':>13} {'Runs asking %':>13}")
    lines = [head, "-" * len(head)]
    for r in result["rows"]:
        for condition, _ in CONDITIONS:
            c = r.get(condition)
            if c is None:
                continue
            q = c.get("questions", {})
            lines.append(f"{r['row']:<12} {condition:<9} | {_pct(c['success']):>9} {_pm(c['distance']):>13} "
                         f"{_pm(c['decisions']):>12} | {_per_run(q.get('per_run')):>13} {_pct(q.get('runs_asking')):>13}")
    lines.append(f"{result['runs']} runs per row and condition over {min(result['runs'], ENVIRONMENTS)} generated "
                 f"worlds (seed {result['seed']}), sensing range {SENSOR_RANGE:g} m; success = stopped within "
                 f"{SUCCESS_RADIUS_M} m of the intended hydrant. without: no questions; oracle: the policy asks and "
                 "the world's goal answers; silent: it asks and nobody answers.")
    lines += crash_notes([r[c] for r in result["rows"] for c, _ in CONDITIONS if c in r])
    return "\n".join(lines)


def run(args) -> int:
    if refused(args):
        return 2
    started = time.monotonic()
    rows = dialogue_rows(args)
    corrected = corrections.correction_rows(args.runs, args.seed, args.jobs) if args.corrections else None
    went_back = across.across_rows(args.runs, args.seed) if args.across else None
    result = {"rows": rows, "corrections": corrected, "across": went_back, "runs": args.runs, "seed": args.seed,
              "wall_time_s": round(time.monotonic() - started, 1)}
    if args.json:
        print(json.dumps(result))
    else:
        print(format_rows(result))
        if corrected is not None:
            print()
            print(corrections.describe(corrected, args.runs))
            print(corrections.format_rows(corrected))
        if went_back is not None:
            print()
            print(across.format_rows(went_back))
        print(f"wall time {result['wall_time_s']:.0f} s")
    return 0
