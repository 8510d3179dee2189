"""`langmap bench hallways`: directions as people write them, followed through hallway worlds.

A model is trained with DAgger (`policy.learning.training.train`) on generated hallway worlds
and their composed directions (`bridge/sim/worlds/hallway_directions.py`), then every test
direction is followed from its start (`policy.learning.evaluate.evaluate`) on two sets the
training never saw: generated worlds of other seeds, and the hand-written held-out set of
configs/worlds/hallways/ (seeds 901-903, frozen before any tuning). Training seeds may not meet
either. `--dev` adds the development set of configs/worlds/hallways-dev/ (directions written by
hand on a training world, s1004, to find what fails: tuned on, so no measure of generalisation).
A direction succeeds when the robot declares arrival within 1.5 m of the gold end
(`policy.runs.record.reached`) or at the gold path's last place or one next to it; "+ heading"
also asks that it face within `--heading-tolerance` of the goal's heading when the direction
names one. Rows: ours; ours with the map known (`--known-map` in `langmap eval`); a robot that
stops at once; a random destination (the expectation over every place, facing each axis).
"""

from __future__ import annotations

import json
import math
import re
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Sequence

import numpy as np

from bridge.config import config_path
from bridge.sim.worlds import hallway_directions, hallways
from bridge.sim.worlds.generate import write_pairs

from ..learning import rollouts
from ..learning.corpus import Corpus, Direction, load_corpus
from ..learning.evaluate import DirectionResult, evaluate, score_direction
from ..learning.progress import Progress, quiet_argument, wanted
from ..learning.training import train
from ..runs.record import Run

HANDWRITTEN_DIR = config_path("worlds", "hallways")
HANDWRITTEN_SEEDS = range(901, 904)
DEVELOPMENT_DIR = config_path("worlds", "hallways-dev")
CONFIGS = ("ours", "known-map", "stop", "random")
# known-map is asked for by name: the model trained on maps revealed as the robot drives makes
# long moves on a revealed map (README, hallways), which takes the bench past 15 minutes here
DEFAULT_CONFIGS = ("ours", "stop", "random")
RANDOM_HEADINGS = (0.0, math.pi / 2, math.pi, -math.pi / 2)
SENTENCE_END = re.compile(r"[.!?;]+\s+(?=\S)")


def configure(parser, command: str) -> None:
    parser.add_argument("--train-seed", type=int, default=1000, help="first training world seed (default %(default)s)")
    parser.add_argument("--train-worlds", type=int, default=6, help="training worlds (default %(default)s)")
    parser.add_argument("--train-directions", type=int, default=8, help="directions per training world (default %(default)s)")
    parser.add_argument("--test-seed", type=int, default=1100, help="first held-out generated world seed (default %(default)s)")
    parser.add_argument("--test-worlds", type=int, default=8, help="held-out generated worlds (default %(default)s)")
    parser.add_argument("--test-directions", type=int, default=4, help="directions per held-out world (default %(default)s)")
    parser.add_argument("--handwritten", type=int, default=15,
                        help="hand-written directions followed, evenly drawn from the 66 (default %(default)s; 0: none)")
    parser.add_argument("--dev", action="store_true",
                        help="also follow the development set (configs/worlds/hallways-dev; tuned on, not held out)")
    parser.add_argument("--iterations", type=int, default=4, help="DAgger iterations (default %(default)s)")
    parser.add_argument("--particles", type=int, default=10,
                        help="map particles in training and test episodes (default %(default)s)")
    parser.add_argument("--max-decisions", type=int, default=20, help="decisions before a test run gives up "
                                                                      "(default %(default)s)")
    parser.add_argument("--heading-tolerance", type=float, default=45.0,
                        help="degrees from the goal's heading that count as facing it (default %(default)s)")
    parser.add_argument("--configs", nargs="*", default=list(DEFAULT_CONFIGS), choices=CONFIGS,
                        help="rows (default %(default)s; add known-map for the map-given rows, slow)")
    parser.add_argument("--model", default=None, help="follow with this model file instead of training one")
    parser.add_argument("--save-model", default=None, metavar="FILE", help="write the trained model here")
    parser.add_argument("--corpus-dir", default=None, help="where the generated worlds go (default: a temporary dir)")
    parser.add_argument("--seed", type=int, default=0, help="the episodes' noise seed (default %(default)s)")
    parser.add_argument("--json", action="store_true")
    rollouts.add_arguments(parser)
    quiet_argument(parser)


def generated(out: Path, first: int, worlds: int, per_world: int) -> list[Corpus]:
    return [load_corpus(p) for p in write_pairs(out, range(first, first + worlds), per_world, hallways,
                                                hallway_directions, quiet=True)]


def handwritten(count: int) -> list[Corpus]:
    """`count` of the hand-written directions, spread evenly over the three worlds' lists."""
    corpora = [load_corpus(p) for p in sorted(HANDWRITTEN_DIR.glob("*.heldout.corpus.yaml"))]
    pool = [(c, d) for c, corpus in enumerate(corpora) for d in range(len(corpus.directions))]
    keep = sorted(set(np.linspace(0, len(pool) - 1, min(count, len(pool))).round().astype(int))) if count > 0 else []
    picked: dict[int, list[Direction]] = {}
    for i in keep:
        c, d = pool[i]
        picked.setdefault(c, []).append(corpora[c].directions[d])
    return [replace(corpora[c], directions=ds) for c, ds in sorted(picked.items())]


def stopped_at(corpus: Corpus, direction: Direction, pose) -> DirectionResult:
    """The direction scored as if the robot had declared arrival at `pose` without moving on."""
    run = Run(direction.text, direction.id, start_pose=direction.start, end_event="arrived",
              end_pose=tuple(pose), distance=math.dist(direction.start[:2], pose[:2]))
    return score_direction(run, corpus, direction)


def stop_at_once(corpora: Sequence[Corpus]) -> list[DirectionResult]:
    return [stopped_at(c, d, d.start) for c in corpora for d in c.directions]


def random_destination(corpora: Sequence[Corpus]) -> list[list[DirectionResult]]:
    """Per direction, the stop at every place facing every axis: its mean is the random baseline."""
    return [[stopped_at(c, d, (x, y, h)) for x, y in c.world.places.nodes.values() for h in RANDOM_HEADINGS]
            for c in corpora for d in c.directions]


def succeeded(r: DirectionResult) -> bool:
    return bool(r.success) or r.near_last_place


def faced(r: DirectionResult, tolerance: float) -> bool:
    return succeeded(r) and (r.heading_error is None or r.heading_error <= tolerance)


def sentences(text: str) -> int:
    return len(SENTENCE_END.split(text.strip()))


def row(results: Sequence[Sequence[DirectionResult]], tolerance: float) -> dict:
    """Rates over directions, each the mean over its results (one run, or the random baseline's stops)."""
    def rate(ok, among=None):
        chosen = [rs for rs in results if among is None or among(rs[0])]
        return float(np.mean([np.mean([ok(r) for r in rs]) for rs in chosen])) if chosen else float("nan")

    multi = lambda r: sentences(r.text) > 1
    return {"directions": len(results), "multi_sentence": sum(multi(rs[0]) for rs in results),
            "success_rate": rate(succeeded), "heading_success_rate": rate(lambda r: faced(r, tolerance)),
            "multi_sentence_success_rate": rate(succeeded, multi),
            "mean_error_m": float(np.mean([np.mean([r.error for r in rs]) for rs in results])) if results else float("nan"),
            "gave_up": sum(rs[0].end_event != "arrived" for rs in results)}


def seeds_clash(args) -> str:
    train = set(range(args.train_seed, args.train_seed + args.train_worlds))
    test = set(range(args.test_seed, args.test_seed + args.test_worlds))
    for name, other in (("--test-seed's", test), ("the hand-written set's", set(HANDWRITTEN_SEEDS))):
        if train & other:
            return f"training world seeds {min(train)}-{max(train)} meet {name} {sorted(train & other)}"
    if test & set(HANDWRITTEN_SEEDS):
        return f"held-out seeds {sorted(test & set(HANDWRITTEN_SEEDS))} are the hand-written set's own"
    return ""


def refusal(args) -> str:
    """What is wrong with the arguments, or ""."""
    counts = {"--train-worlds": args.train_worlds, "--train-directions": args.train_directions,
              "--iterations": args.iterations, "--particles": args.particles, "--max-decisions": args.max_decisions}
    bad = [k for k, v in counts.items() if v < 1] + [k for k, v in (("--test-worlds", args.test_worlds),
                                                                   ("--test-directions", args.test_directions),
                                                                   ("--handwritten", args.handwritten)) if v < 0]
    if bad or not 0 < args.heading_tolerance <= 180:
        return (f"{', '.join(bad) or '--heading-tolerance'} out of range (counts at least 1, --test-* and "
                "--handwritten at least 0, the tolerance in (0, 180] degrees)")
    return seeds_clash(args)


def run(args) -> int:
    try:
        problem = refusal(args)
        if problem:
            raise ValueError(problem)
        report = bench(args, rollouts.from_args(args))
    except ValueError as exc:                 # bad arguments, a bad --model, an unusable backend
        print(f"langmap bench hallways: {exc}", file=sys.stderr)
        return 2
    print(json.dumps(report, indent=1) if args.json else format_table(report))
    return 0


def bench(args, workers) -> dict:
    started = time.monotonic()
    out = Path(args.corpus_dir or tempfile.mkdtemp(prefix="langmap-hallways-"))
    mapper = {"particles": args.particles}
    tests = {f"generated s{args.test_seed}-s{args.test_seed + args.test_worlds - 1}":
             generated(out / "test", args.test_seed, args.test_worlds, args.test_directions) if args.test_worlds else [],
             f"hand-written ({args.handwritten} of 66)": handwritten(args.handwritten),
             "development (tuned on)": [load_corpus(p) for p in sorted(DEVELOPMENT_DIR.glob("*.corpus.yaml"))]
             if args.dev else []}
    tests = {k: v for k, v in tests.items() if v}
    tolerance = math.radians(args.heading_tolerance)
    report = {"test_sets": {}, "particles": args.particles, "max_decisions": args.max_decisions,
              "heading_tolerance_deg": args.heading_tolerance}
    with Progress("bench hallways", wanted(args.quiet, args.json)) as progress:
        model = args.model
        if model is None and {"ours", "known-map"} & set(args.configs):
            progress.stage("training")
            corpora = generated(out / "train", args.train_seed, args.train_worlds, args.train_directions)
            result = train(corpora, args.iterations, mapper_config=mapper, progress=progress, workers=workers,
                           provenance={"command": "langmap bench hallways " + " ".join(sys.argv[3:]),
                                       "corpora": [str(c.path.name) for c in corpora]})
            model = result.model
            report["training"] = {"worlds": f"s{args.train_seed}-s{args.train_seed + args.train_worlds - 1}",
                                  "directions": sum(len(c.directions) for c in corpora),
                                  "skipped_directions": model.provenance["skipped_directions"],
                                  "sdcs": model.provenance["tasks"], "iterations": args.iterations,
                                  "examples": result.reports[-1].examples,
                                  "seconds": round(time.monotonic() - started, 1)}
            if args.save_model:
                model.provenance["train_seconds"] = report["training"]["seconds"]
                model.provenance["final_hinge"] = round(result.reports[-1].hinge_after, 4)
                model.save(args.save_model)
        for name, corpora in tests.items():
            rows = {}
            for config in args.configs:
                progress.stage(f"{name} {config}")
                if config == "stop":
                    results = [[r] for r in stop_at_once(corpora)]
                elif config == "random":
                    results = random_destination(corpora)
                else:
                    results = [[r] for r in evaluate(corpora, model, known_map=config == "known-map", seed=args.seed,
                                                     max_steps=args.max_decisions, progress=progress,
                                                     workers=workers, mapper_config=mapper)]
                rows[config] = row(results, tolerance)
            report["test_sets"][name] = rows
    report["wall_time_s"] = round(time.monotonic() - started, 1)
    return report


def _pct(rate: float) -> str:
    return "-" if math.isnan(rate) else f"{100 * rate:.0f}"


def format_table(report: dict) -> str:
    lines = []
    t = report.get("training")
    if t:
        skipped = t["skipped_directions"]
        why = f"; {skipped} skipped, their clauses not aligned to their segments" if skipped else ""
        lines.append(f"trained on hallway worlds {t['worlds']}: {t['directions'] - skipped} of {t['directions']} "
                     f"directions ({t['sdcs']} SDCs{why}), {t['iterations']} DAgger iterations, {t['examples']} "
                     f"examples, {t['seconds']:.0f} s")
    lines.append(f"{report['particles']} particles, at most {report['max_decisions']} decisions; success: arrived "
                 f"within 1.5 m of the gold end or one place from it; + heading: also facing within "
                 f"{report['heading_tolerance_deg']:g}° of the goal's heading when it names one")
    lines.append(f"{'test set':<28} {'configuration':<11} {'n':>3} {'success %':>9} {'+heading %':>10} "
                 f"{'multi-sentence %':>16} {'mean error m':>12} {'gave up':>7}")
    for name, rows in report["test_sets"].items():
        for config, r in rows.items():
            multi = f"{_pct(r['multi_sentence_success_rate'])}% of {r['multi_sentence']}"
            lines.append(f"{name:<28} {config:<11} {r['directions']:>3} {_pct(r['success_rate']):>9} "
                         f"{_pct(r['heading_success_rate']):>10} {multi:>16} {r['mean_error_m']:>12.2f} "
                         f"{r['gave_up']:>7}")
    lines.append(f"({report['wall_time_s']:.0f} s)")
    return "\n".join(lines)
