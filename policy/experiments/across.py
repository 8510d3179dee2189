"""Going back across clauses on the two-cones world, beside the same runs whose stops are final (thesis §9.3).

"go to the cone, then go to the hydrant" in configs/worlds/two_cones.yaml: two cones in sight
from the start, one in each of two rooms, the hydrant in the north room only. A run that stops
at the south cone finds no hydrant from there; with `across.reopen` (policy/across.py) the policy
may go back to the first clause and its other cone, without it the stop is final and the second
clause explores from where it is. Each seed is run both ways; the rows are over all seeds, and
over those that reopened a clause.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass

from bridge.config import config_path
from bridge.sim import detector
from bridge.sim.config import load_config as sim_config
from bridge.sim.world import load_world

from ..across import Across
from ..decision import Policy
from ..settings import settings
from ..runs.episode import run_episode
from ..runs.record import reached, score_against

WORLD = "worlds/two_cones.yaml"
CONDITIONS = ("stops are final", "reopening")


@dataclass(frozen=True)
class Outcome:
    success: bool
    distance: float
    reopened: int


def follow(world, policy: Policy, seed: int, reopen: bool) -> Outcome:
    config = {"detector": detector.characterization(world, sim_config())}
    run = run_episode(world, world.command, policy, config, seed=seed,
                      across=Across(dict(settings("across"), reopen=reopen)))
    score_against(run, world)
    return Outcome(bool(reached(run)), float(run.distance), len(run.reopened))


def summary(outcomes: list[Outcome]) -> dict:
    distances = [o.distance for o in outcomes]
    return {"runs": len(outcomes),
            "success": round(100.0 * sum(o.success for o in outcomes) / len(outcomes), 1) if outcomes else None,
            "distance": [round(statistics.fmean(distances), 1), round(statistics.pstdev(distances), 1)]
            if distances else [None, None]}


def across_rows(runs: int, seed: int = 0) -> list[dict]:
    """Per condition, over seeds SEED..SEED+runs-1 and over the seeds where a clause was reopened:
    {condition, command, all: {runs, success, distance}, reopened: {...}}."""
    world = load_world(config_path(WORLD))
    policy = Policy()
    pairs = [(follow(world, policy, s, False), follow(world, policy, s, True)) for s in range(seed, seed + runs)]
    went_back = [i for i, (_, with_it) in enumerate(pairs) if with_it.reopened]
    return [{"condition": name, "command": world.command, "all": summary([p[c] for p in pairs]),
             "reopened": summary([pairs[i][c] for i in went_back])}
            for c, name in enumerate(CONDITIONS)]


def format_rows(rows: list[dict]) -> str:
    lines = [f"{rows[0]['command']!r} in {WORLD}: each seed with its stops final and with reopening",
             f"{'condition':<18} {'runs':>5} {'success %':>10} {'distance m':>14} | "
             f"{'reopened runs':>13} {'success %':>10} {'distance m':>14}"]
    for r in rows:
        cells = []
        for part in (r["all"], r["reopened"]):
            mean, sd = part["distance"]
            cells.append((part["runs"], "-" if part["success"] is None else f"{part['success']:.1f}",
                          "-" if mean is None else f"{mean:.1f} ± {sd:.1f}"))
        (n, s, d), (rn, rs, rd) = cells
        lines.append(f"{r['condition']:<18} {n:>5} {s:>10} {d:>14} | {rn:>13} {rs:>10} {rd:>14}")
    return "\n".join(lines)
