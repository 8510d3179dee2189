"""`langmap train-costmaps`: learn one cost function per term from town demonstrations (Eq. 8.4).

    langmap train-costmaps --towns 16 --seed 100 --out costmaps.json

Towns SEED..SEED+TOWNS-1 are generated and demonstrated in parallel; the last `heldout`
fraction of them is kept out of training and reports the held-out loss per epoch and how much
of each learned path keeps within `loss_radius` of its demonstration.
"""

from __future__ import annotations

import multiprocessing
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from bridge.sim.worlds import town

from .expert import Demo, demonstrations
from .features import settings
from .learning import combined_cost, far_from, learn
from .planner import shortest_path


def town_demos(seed: int) -> list[Demo]:
    return demonstrations(town.generate(seed=seed))


def demos_for(seeds, jobs: int) -> list[list[Demo]]:
    """Demonstrations per town, one process per town when `jobs` > 1 (seed order kept)."""
    if jobs <= 1:
        return [town_demos(s) for s in seeds]
    with multiprocessing.get_context("spawn").Pool(jobs) as pool:
        return pool.map(town_demos, list(seeds))


def agreement(model, demos) -> float:
    """Mean fraction of each learned path within `loss_radius` of its demonstration."""
    p, min_cost = settings("learning"), settings("planner")["min_cost"]
    out = []
    for d in demos:
        cost = combined_cost(model.weights, d.phi, min_cost)
        path = shortest_path(cost, d.scene.blocked, d.scene.grid.cell, d.start, d.goals)
        far = far_from(d.path, d.scene.blocked.shape, d.scene.grid.cell, p["loss_radius"]).ravel()
        out.append(1.0 - float(far[path].mean()))
    return float(np.mean(out)) if out else float("nan")


def _commit() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              cwd=Path(__file__).parent, timeout=5).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def configure(parser, command: str) -> None:
    parser.add_argument("--towns", type=int, default=16, help="towns to demonstrate in (default %(default)s)")
    parser.add_argument("--seed", type=int, default=100, help="first town seed (default %(default)s; "
                                                              "bench ch8 tests on seeds below 100)")
    parser.add_argument("--epochs", type=int, default=None, help="MMP epochs (default configs/costmaps.yaml)")
    parser.add_argument("--jobs", type=int, default=2, help="processes demonstrating towns (default %(default)s)")
    parser.add_argument("--out", required=True, help="model file to write (JSON)")


def run(args) -> int:
    if args.towns < 2:
        print("langmap train-costmaps: --towns must be at least 2 (one is held out)", file=sys.stderr)
        return 2
    started = time.monotonic()
    p = settings("learning")
    if args.epochs is not None:
        if args.epochs < 1:
            print("langmap train-costmaps: --epochs must be at least 1", file=sys.stderr)
            return 2
        p["epochs"] = args.epochs
    held_towns = max(1, int(round(args.towns * p["heldout"])))
    train_seeds = range(args.seed, args.seed + args.towns - held_towns)
    held_seeds = range(train_seeds.stop, args.seed + args.towns)
    per_town = demos_for(range(args.seed, args.seed + args.towns), args.jobs)
    train = [d for ds in per_town[:len(train_seeds)] for d in ds]
    heldout = [d for ds in per_town[len(train_seeds):] for d in ds]
    print(f"{len(train)} demonstrations in {len(train_seeds)} towns, {len(heldout)} held out in "
          f"{len(held_seeds)} ({time.monotonic() - started:.1f} s)", flush=True)

    def progress(epoch, history):
        print(f"epoch {epoch + 1}: loss {history.train[-1]:.3f} train, {history.heldout[-1]:.3f} held out",
              flush=True)

    model, history = learn(train, heldout, p, seed=args.seed, progress=progress)
    fit = {"train": agreement(model, train), "heldout": agreement(model, heldout)}
    model.provenance = {
        "method": "maximum margin planning (thesis Eq. 8.4) with loss augmentation",
        "train_towns": [train_seeds.start, train_seeds.stop - 1], "heldout_towns": [held_seeds.start, held_seeds.stop - 1],
        "demonstrations": {"train": len(train), "heldout": len(heldout)}, "learning": p,
        "loss": {"train": [round(v, 4) for v in history.train], "heldout": [round(v, 4) for v in history.heldout]},
        "path_within_loss_radius": {k: round(v, 4) for k, v in fit.items()}, "commit": _commit(),
    }
    model.save(args.out)
    print(f"learned paths within {p['loss_radius']:g} m of the demonstration: {fit['train']:.1%} train, "
          f"{fit['heldout']:.1%} held out")
    print(f"wrote {args.out}: terms {', '.join(model.terms)} ({time.monotonic() - started:.1f} s)")
    return 0
