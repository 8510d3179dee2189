"""A wrong first heading corrected once mid-run, beside no correction and a restart (thesis §9.3).

Two hydrants and a cone, "go to the hydrant" (Table 7.4's 2H1C row, 3 m sensing): the words do
not say which hydrant, and the robot often heads for the wrong one. A simulated person who
knows the goal (bridge/sim/corrections.py) says "not that one" the first time it does; the
correction is folded into the same distribution and the run goes on. Beside it, for the same
worlds and seeds: the run nobody corrects, and a restart from scratch with the corrected
command: a fresh belief from where the robot was when corrected, the command said again and
corrected again the first time it heads wrong (its distance counts what was driven before).
Only worlds where the robot headed for the wrong hydrant enter the rows.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from typing import Optional

from bridge.sim import detector
from bridge.sim.config import load_config as sim_config
from bridge.sim.corrections import correction
from bridge.sim.worlds import hydrant_cone

from ..decision import Policy
from ..learning.rollouts import Workers
from ..runs.episode import run_episode, with_start
from ..runs.record import reached, score_against

WORLD = "2H1C"
TEXT = hydrant_cone.COMMANDS[None]
SENSOR_RANGE_M = 3.0          # Table 7.4's 2H1C rows
CONDITIONS = ("no correction", "corrected once", "restart with the corrected command")


@dataclass(frozen=True)
class CorrectionTrial:
    env_seed: int
    run_seed: int
    name_label: bool = False          # "the other hydrant" instead of "not that one"
    model: Optional[str] = None
    max_steps: Optional[int] = None


class Person:
    """Corrects once: the first action that goes for the wrong object; remembers where and after how far."""

    def __init__(self, world, name_label: bool):
        self.world, self.name_label = world, name_label
        self.said: Optional[str] = None
        self.pose, self.distance = None, 0.0

    def __call__(self, action, robot) -> Optional[str]:
        if self.said is not None:
            return None
        said = correction(self.world, action, robot.place, self.name_label)
        if said is not None:
            self.said, self.pose, self.distance = said, tuple(robot.pose), float(robot.distance)
        return said


_POLICIES: dict = {}


def _policy(model) -> Policy:
    if model not in _POLICIES:
        _POLICIES[model] = Policy(model)
    return _POLICIES[model]


def run_trial(trial: CorrectionTrial) -> Optional[dict]:
    """The three conditions in one world, each {success, distance}; None when the robot never
    headed for the wrong hydrant there."""
    world = hydrant_cone.generate(WORLD, seed=trial.env_seed, sensor_range=SENSOR_RANGE_M)
    mapper_config = {"detector": detector.characterization(world, sim_config())}
    policy = _policy(trial.model)

    def episode(w, speaker=None):
        run = run_episode(w, TEXT, policy, mapper_config, seed=trial.run_seed, max_steps=trial.max_steps,
                          speaker=speaker)
        return score_against(run, w)

    person = Person(world, trial.name_label)
    corrected = episode(world, person)
    if person.said is None:
        return None
    plain = episode(world)
    start = with_start(world, person.pose)
    restart = episode(start, Person(start, trial.name_label))
    return {"no correction": (bool(reached(plain)), plain.distance),
            "corrected once": (bool(reached(corrected)), corrected.distance),
            "restart with the corrected command": (bool(reached(restart)), person.distance + restart.distance)}


def _run(_context, trial: CorrectionTrial) -> Optional[dict]:
    return run_trial(trial)


def correction_rows(runs: int, seed: int = 0, jobs: int = 1, name_label: bool = False,
                    model: Optional[str] = None) -> list[dict]:
    """One row per condition over the worlds SEED..SEED+runs-1 where the robot headed wrong:
    {condition, said, worlds, runs, success (%), distance [mean, sd] (m)}."""
    trials = [CorrectionTrial(seed + i, seed + i, name_label, model) for i in range(runs)]
    with Workers(jobs=jobs).open() as backend:
        results = [r for r in backend.map(_run, trials) if r is not None]
    said = "the other hydrant" if name_label else "not that one"
    rows = []
    for condition in CONDITIONS:
        outcomes = [r[condition] for r in results]
        distances = [d for _, d in outcomes]
        rows.append({"condition": condition, "command": TEXT, "said": said if condition != CONDITIONS[0] else None,
                     "worlds": runs, "runs": len(outcomes),
                     "success": round(100.0 * sum(ok for ok, _ in outcomes) / len(outcomes), 1) if outcomes else None,
                     "distance": [round(statistics.fmean(distances), 2), round(statistics.pstdev(distances), 2)]
                     if distances else [None, None]})
    return rows


def format_rows(rows: list[dict]) -> str:
    """The rows as a table, for a bench to print."""
    lines = [f"{'condition':<36} {'runs':>5} {'success %':>10} {'distance m':>14}"]
    for r in rows:
        mean, sd = r["distance"]
        distance = "-" if mean is None else f"{mean:.1f} ± {sd:.1f}"
        success = "-" if r["success"] is None else f"{r['success']:.1f}"
        lines.append(f"{r['condition']:<36} {r['runs']:>5} {success:>10} {distance:>14}")
    return "\n".join(lines)


def describe(rows: list[dict], worlds: int) -> str:
    """The line above the table: what was said, where, and in how many of the worlds."""
    return (f'{TEXT!r} in {WORLD} worlds, {SENSOR_RANGE_M:g} m sensing; {rows[0]["runs"]} of {worlds} worlds '
            f'had a wrong heading, corrected once with {rows[1]["said"]!r}')
