"""`langmap bench corpus`: thesis Tables 4.1 and 4.2 on generated office-floor corpora (§4.5).

Regimes (§4.5.1): *fixed* splits the directions by where they start (the left half by start x
trains, the rest test: never trained on); *random* draws a fresh half/half split per trial. Each
configuration is trained with DAgger on the training half and followed on the test half from
its start pose, through the same loop as `langmap follow` with the training rollouts' map
particles (`--particles`; follow's 50 take about 3.5x the time per test run); reported are the mean ending-distance error and the success rate within 5 m
(Table 4.1's metric, scored as `langmap eval` scores: a region goal counts anywhere inside),
for the rows of Table 4.1 (the full policy, supervised learning on the expert's states only, the
full semantic map revealed, a random destination; `--configs no-language-prior` adds the mapper
without the direction's hypotheses) and with `--ablations` the feature ablations of Table 4.2;
over `--trials` of the random regime, mean ± sd (Fig 4.5/4.6). Rollouts and test runs are spread
over `--jobs` processes or `--ray`, with the same numbers for any number of workers.
"""

from __future__ import annotations

import json
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from bridge.config import config_path

from ..settings import settings

from ..learning import rollouts
from ..learning.corpus import Corpus, load_corpus
from ..learning.evaluate import evaluate, random_destination, summary
from ..learning.progress import Progress, quiet_argument, wanted
from ..learning.training import train

DEFAULT_DIR = config_path("worlds", "office-floor")
THESIS_TABLE_4_1 = {"full": (2.63, 85), "supervised": (7.12, 75), "known-map": (9.53, 60), "random": (32.43, 6)}
THESIS_TABLE_4_2 = {"full": (2.63, 85), "similarity": (7.49, 60), "geometric": (20.21, 10), "combinations": (5.71, 65),
                    "stop": (9.63, 40), "verbs": (6.96, 65), "relations": (7.50, 70), "verbs+relations": (9.21, 60)}
CONFIGS = {"full": {}, "supervised": {"supervised": True}, "no-language-prior": {"language_prior": False},
           "known-map": {"known_map": True}}


ABLATIONS = ["similarity", "geometric", "combinations", "stop", "verbs", "relations", "verbs+relations"]
THESIS_ITERATIONS = 16   # §4.5.1: N = 16 DAgger iterations for Tables 4.1 and 4.2
ITERATIONS = 3           # 16 would be ~1,900 training rollouts of ~1 s: 16 minutes on 2 cores before any test run


def configure(parser, command: str) -> None:
    parser.add_argument("--corpus-dir", default=str(DEFAULT_DIR), help="office-floor corpora (default %(default)s)")
    parser.add_argument("--directions", type=int, default=40, help="directions drawn from the corpora, split half and half (default %(default)s: "
                             "§4.5.1's 20 training and 20 test)")
    parser.add_argument("--regime", choices=["fixed", "random"], default="fixed")
    parser.add_argument("--trials", type=int, default=1, help="random-regime trials (the thesis ran 200)")
    parser.add_argument("--iterations", type=int, default=ITERATIONS,
                        help=f"DAgger iterations (default %(default)s; the thesis' §4.5.1 ran {THESIS_ITERATIONS}, "
                             "whose rollouts alone take about 16 minutes on 2 cores here)")
    parser.add_argument("--configs", nargs="*", default=["full", "supervised", "known-map", "random"],
                        choices=[*CONFIGS, "random"], help="Table 4.1 rows (default %(default)s)")
    parser.add_argument("--ablations", nargs="*", default=None, choices=ABLATIONS,
                        help="Table 4.2: the full policy retrained without each named feature group (all when none is named)")
    parser.add_argument("--particles", type=int, default=int(settings("learning")["rollout_particles"]),
                        help="map particles when following the test directions (default %(default)s, as in the "
                             "training rollouts; `langmap follow` and `langmap eval` use the mapper's 50, about 3.5x "
                             "the time per test run)")
    parser.add_argument("--radius", type=float, default=5.0, help="success radius, m (Table 4.1: 5)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true")
    rollouts.add_arguments(parser)
    quiet_argument(parser)


def directions(corpora: list[Corpus], n: int, rng) -> list[tuple[Corpus, object]]:
    pool = [(c, d) for c in corpora for d in c.directions]
    pick = rng.choice(len(pool), size=min(n, len(pool)), replace=False)
    return [pool[i] for i in sorted(pick)]


def split(pool, regime: str, rng):
    """(train, test) halves: *fixed* by start x, train the left half (§4.5.1: the cut chosen for 20
    and 20; starts tied at the cut go by pool order), *random* a fresh permutation from `rng`."""
    half = len(pool) // 2
    if regime == "fixed":                          # §4.5.1: by where each direction begins, the cut
        order = np.argsort([d.start[0] for _, d in pool], kind="stable")   # chosen for halves (20/20)
        return [pool[i] for i in sorted(order[:half])], [pool[i] for i in sorted(order[half:])]
    order = rng.permutation(len(pool))
    return [pool[i] for i in order[:half]], [pool[i] for i in order[half:]]


def regroup(pairs) -> list[Corpus]:
    """(corpus, direction) pairs back into one Corpus per world."""
    out: dict[str, Corpus] = {}
    for corpus, d in pairs:
        out.setdefault(str(corpus.path), replace(corpus, directions=[])).directions.append(d)
    return list(out.values())


def run_config(name: str, ablate: list[str], train_set, test_set, args, workers, progress) -> dict:
    test = regroup(test_set)
    if name == "random":
        results = [r for c in test for r in random_destination(c, args.radius)]
    else:
        options = CONFIGS[name]
        known_map, prior = options.get("known_map", False), options.get("language_prior", True)
        result = train(regroup(train_set), args.iterations, options.get("supervised", False), known_map, prior, ablate,
                       progress=progress, workers=workers)
        results = evaluate(test, result.model, args.radius, known_map, prior, args.seed, progress=progress,
                           workers=workers, mapper_config={"particles": args.particles})
    return summary(results)


def run(args) -> int:
    if not args.radius > 0:
        print(f"langmap bench corpus: --radius must be a positive number of metres, got {args.radius:g}",
              file=sys.stderr)
        return 2
    if args.iterations < 1 or args.trials < 1 or args.particles < 1 or args.directions < 2:
        print("langmap bench corpus: --iterations, --trials and --particles must be at least 1, --directions at least 2",
              file=sys.stderr)
        return 2
    corpora = [load_corpus(p) for p in sorted(Path(args.corpus_dir).glob("*.corpus.yaml"))]
    if not corpora:
        print(f"langmap bench corpus: no *.corpus.yaml in {args.corpus_dir}", file=sys.stderr)
        return 2
    try:
        workers = rollouts.from_args(args)
    except rollouts.BackendError as exc:
        print(f"langmap bench corpus: {exc}", file=sys.stderr)
        return 2
    rng = np.random.default_rng(args.seed)
    pool = directions(corpora, args.directions, rng)
    ablations = ABLATIONS if args.ablations == [] else (args.ablations or [])
    rows: dict[str, list[dict]] = {}
    seconds: dict[str, float] = {}                 # wall time per row: where a run's time went
    started = time.monotonic()
    trials = 1 if args.regime == "fixed" else args.trials
    jobs = [(c, []) for c in args.configs] + [("full", a.split("+")) for a in ablations]
    with Progress("bench corpus", wanted(args.quiet, args.json)) as progress:
        for t in range(trials):
            train_set, test_set = split(pool, args.regime, rng)
            for name, ablate in jobs:
                label = name if not ablate else "no " + "+".join(ablate)
                progress.stage(f"trial {t + 1}/{trials} {label}")
                began = time.monotonic()
                try:
                    rows.setdefault(label, []).append(run_config(name, ablate, train_set, test_set, args, workers,
                                                                 progress))
                except rollouts.BackendError as exc:
                    print(f"langmap bench corpus: {exc}", file=sys.stderr)
                    return 2
                seconds[label] = seconds.get(label, 0.0) + time.monotonic() - began
    table = {label: {"mean_error_m": float(np.mean([r["mean_error_m"] for r in rs])),
                     "mean_error_sd": float(np.std([r["mean_error_m"] for r in rs])),
                     "success_rate": float(np.mean([r["success_rate"] for r in rs])),
                     "success_sd": float(np.std([r["success_rate"] for r in rs])), "trials": len(rs),
                     "wall_time_s": round(seconds[label], 1)}
             for label, rs in rows.items()}
    report = {"regime": args.regime, "directions": len(pool), "train": len(train_set), "test": len(test_set),
              "iterations": args.iterations, "particles": args.particles, "radius_m": args.radius, "table": table,
              "thesis_table_4_1": THESIS_TABLE_4_1, "thesis_table_4_2": THESIS_TABLE_4_2,
              "wall_time_s": round(time.monotonic() - started, 1)}
    if args.json:
        print(json.dumps(report, indent=1))
        return 0
    print(format_table(report))
    return 0


def format_table(report: dict) -> str:
    """Tables 4.1/4.2 beside the thesis'; over several random-regime trials, mean ± sd (Fig 4.5/4.6)."""
    trials = max(r["trials"] for r in report["table"].values())
    lines = [f"thesis Table 4.1/4.2 layout, {report['regime']} regime, {report['directions']} office-floor directions "
             f"({report['train']} train, {report['test']} test), {report['iterations']} DAgger iterations, "
             f"{report['particles']} map particles, "
             f"success within {report['radius_m']:g} m or in a goal region"
             + (f", mean ± sd over {trials} trials" if trials > 1 else ""),
             f"{'configuration':<26} {'mean error (m)':>16} {'success (%)':>13} {'time (s)':>9}   thesis"]
    for label, row in report["table"].items():
        key = label[3:] if label.startswith("no ") and label != "no-language-prior" else label
        ref = THESIS_TABLE_4_1.get(key) or THESIS_TABLE_4_2.get(key)
        thesis = f"{ref[0]:.2f} m, {ref[1]}%" if ref else "-"
        if trials > 1:
            error = f"{row['mean_error_m']:.2f} ± {row['mean_error_sd']:.2f}"
            success = f"{100 * row['success_rate']:.0f} ± {100 * row['success_sd']:.0f}"
        else:
            error, success = f"{row['mean_error_m']:.2f}", f"{100 * row['success_rate']:.0f}"
        lines.append(f"{label:<26} {error:>16} {success:>13} {row['wall_time_s']:>9.0f}   {thesis}")
    lines.append(f"({report['wall_time_s']:.0f} s)")
    return "\n".join(lines)
