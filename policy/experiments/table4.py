"""`langmap bench corpus`: thesis Tables 4.1 and 4.2 on generated office-floor corpora (§4.5).

Regimes (§4.5.1): *fixed* splits the directions by where they start (those left of the median
start x train, the rest test); *random* draws a fresh half/half split per trial. Each
configuration is trained with DAgger on the training half and followed on the test half from
its start pose; reported are the mean ending-distance error and the success rate within 5 m
(Table 4.1's metric, scored as `langmap eval` scores: a region goal counts anywhere inside),
for the full policy, supervised learning (expert states only), no language prior, the known
map and a random destination, and the feature ablations of Table 4.2. `--directions`
subsamples the corpus so that a run fits the time at hand.
"""

from __future__ import annotations

import json
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from bridge.config import config_path

from ..decision import Policy
from ..learning.corpus import Corpus, load_corpus
from ..learning.evaluate import evaluate, random_destination, summary
from ..learning.training import train

DEFAULT_DIR = config_path("worlds", "office-floor")
THESIS_TABLE_4_1 = {"full": (2.63, 85), "supervised": (7.12, 75), "known-map": (9.53, 60), "random": (32.43, 6)}
THESIS_TABLE_4_2 = {"full": (2.63, 85), "similarity": (7.49, 60), "geometric": (20.21, 10), "combinations": (5.71, 65),
                    "stop": (9.63, 40), "verbs": (6.96, 65), "relations": (7.50, 70), "verbs+relations": (9.21, 60)}
CONFIGS = {"full": {}, "supervised": {"supervised": True}, "no-language-prior": {"language_prior": False},
           "known-map": {"known_map": True}}


def configure(parser, command: str) -> None:
    parser.add_argument("--corpus-dir", default=str(DEFAULT_DIR), help="office-floor corpora (default %(default)s)")
    parser.add_argument("--directions", type=int, default=40, help="directions drawn from the corpora (default %(default)s)")
    parser.add_argument("--regime", choices=["fixed", "random"], default="fixed")
    parser.add_argument("--trials", type=int, default=1, help="random-regime trials (the thesis ran 200)")
    parser.add_argument("--iterations", type=int, default=None, help="DAgger iterations (default configs/policy.yaml)")
    parser.add_argument("--configs", nargs="*", default=["full", "supervised", "no-language-prior", "random"],
                        choices=[*CONFIGS, "random"])
    parser.add_argument("--ablations", nargs="*", default=[],
                        choices=["similarity", "geometric", "combinations", "stop", "verbs", "relations", "verbs+relations"])
    parser.add_argument("--radius", type=float, default=5.0, help="success radius, m (Table 4.1: 5)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true")


def directions(corpora: list[Corpus], n: int, rng) -> list[tuple[Corpus, object]]:
    pool = [(c, d) for c in corpora for d in c.directions]
    pick = rng.choice(len(pool), size=min(n, len(pool)), replace=False)
    return [pool[i] for i in sorted(pick)]


def split(pool, regime: str, rng):
    if regime == "fixed":                          # §4.5.1: by where each direction begins
        xs = np.array([d.start[0] for _, d in pool])
        cut = np.median(xs)
        train = [p for p, x in zip(pool, xs) if x < cut]
        test = [p for p, x in zip(pool, xs) if x >= cut]
        return train, test
    order = rng.permutation(len(pool))
    half = len(pool) // 2
    return [pool[i] for i in order[:half]], [pool[i] for i in order[half:]]


def regroup(pairs) -> list[Corpus]:
    """(corpus, direction) pairs back into one Corpus per world."""
    out: dict[str, Corpus] = {}
    for corpus, d in pairs:
        out.setdefault(str(corpus.path), replace(corpus, directions=[])).directions.append(d)
    return list(out.values())


def run_config(name: str, ablate: list[str], train_set, test_set, args) -> dict:
    test = regroup(test_set)
    if name == "random":
        results = [r for c in test for r in random_destination(c, args.radius)]
    else:
        options = CONFIGS[name]
        result = train(regroup(train_set), args.iterations, options.get("supervised", False),
                       options.get("known_map", False), options.get("language_prior", True), ablate)
        policy = Policy(result.model, similarity=None)
        results = evaluate(test, policy, args.radius, options.get("known_map", False), options.get("language_prior", True),
                           args.seed)
    return summary(results)


def run(args) -> int:
    if not args.radius > 0:
        print(f"langmap bench corpus: --radius must be a positive number of metres, got {args.radius:g}",
              file=sys.stderr)
        return 2
    corpora = [load_corpus(p) for p in sorted(Path(args.corpus_dir).glob("*.corpus.yaml"))]
    if not corpora:
        print(f"langmap bench corpus: no *.corpus.yaml in {args.corpus_dir}", file=sys.stderr)
        return 2
    rng = np.random.default_rng(args.seed)
    pool = directions(corpora, args.directions, rng)
    rows: dict[str, list[dict]] = {}
    started = time.monotonic()
    trials = 1 if args.regime == "fixed" else args.trials
    jobs = [(c, []) for c in args.configs] + [("full", a.split("+")) for a in args.ablations]
    for t in range(trials):
        train_set, test_set = split(pool, args.regime, rng)
        for name, ablate in jobs:
            label = name if not ablate else "no " + "+".join(ablate)
            print(f"[trial {t + 1}/{trials}] {label}: train {len(train_set)}, test {len(test_set)} directions",
                  file=sys.stderr, flush=True)
            rows.setdefault(label, []).append(run_config(name, ablate, train_set, test_set, args))
    table = {label: {"mean_error_m": float(np.mean([r["mean_error_m"] for r in rs])),
                     "success_rate": float(np.mean([r["success_rate"] for r in rs])), "trials": len(rs)}
             for label, rs in rows.items()}
    report = {"regime": args.regime, "directions": len(pool), "radius_m": args.radius, "table": table,
              "thesis_table_4_1": THESIS_TABLE_4_1, "thesis_table_4_2": THESIS_TABLE_4_2,
              "wall_time_s": round(time.monotonic() - started, 1)}
    if args.json:
        print(json.dumps(report, indent=1))
        return 0
    print(f"thesis Table 4.1/4.2 layout, {args.regime} regime, {len(pool)} office-floor directions, "
          f"success within {args.radius:g} m or in a goal region")
    print(f"{'configuration':<26} {'mean error (m)':>15} {'success (%)':>12}   thesis")
    for label, row in table.items():
        key = label.replace("no ", "") if label.startswith("no ") and label != "no-language-prior" else label
        ref = THESIS_TABLE_4_1.get(key) or THESIS_TABLE_4_2.get(key)
        thesis = f"{ref[0]:.2f} m, {ref[1]}%" if ref else "-"
        print(f"{label:<26} {row['mean_error_m']:15.2f} {100 * row['success_rate']:12.0f}   {thesis}")
    print(f"({report['wall_time_s']:.0f} s)")
    return 0
