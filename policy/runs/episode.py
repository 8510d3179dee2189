"""One direction followed in-process, no Zenoh (thesis Algorithm 1 over the real cores).

The same loop as the wire's (docs/contracts.md, "The follow loop"): the language package
reads the direction, the simulated robot senses, the mapper folds observations and the
direction's annotations into its distribution, the policy decides on that distribution;
a stop ends the SDC, a stop on the last one ends the run. Training, evaluation and the
benches call this so that they all exercise what `langmap follow` runs.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from dataclasses import dataclass, field
from typing import Callable, Optional

import language
from bridge.messages import Action, MapDistribution, Parse
from bridge.schema import WireError
from bridge.sim.robot import SimRobot
from mapper import Mapper

from ..decision import Decision, Policy
from ..settings import settings
from .record import SUCCESS_RADIUS_M, Step

Pose = tuple[float, float, float]
# observer(decision, distribution, sdc_index, robot) → index of the candidate to execute instead, or None
Observer = Callable[[Decision, MapDistribution, int, object], Optional[int]]
_RUNS = itertools.count()


@dataclass
class EpisodeResult:
    text: str
    command_id: str
    parse: Parse
    end_event: str                      # arrived | gave_up
    end_pose: Pose                      # true pose, world frame
    distance: float                     # metres traveled
    decisions: int
    sdcs_completed: int
    actions: list[Action] = field(default_factory=list)
    steps: list[Step] = field(default_factory=list)     # distributions kept at the first/stop/last steps
    goal_distance: Optional[float] = None
    reached: Optional[bool] = None
    rejected: list[str] = field(default_factory=list)   # inputs the mapper refused (as on the wire: skipped)


def with_start(world, pose: Pose):
    """The same world with the robot starting at `pose` (training starts each SDC at its own start)."""
    return dataclasses.replace(world, robot=tuple(float(v) for v in pose))


def run_episode(world, text: str, policy: Policy, mapper_config=None, seed: int = 0, known_map: bool = False,
                language_prior: bool = True, max_steps: Optional[int] = None, *, noise: bool = True,
                parse: Optional[Parse] = None, sdc_range: Optional[tuple[int, int]] = None,
                observer: Optional[Observer] = None, goal: Optional[tuple[float, float]] = None,
                success_radius: float = SUCCESS_RADIUS_M) -> EpisodeResult:
    """Follow `text` through `world` from its start pose; see the module docstring.

    `parse` skips the language step (training reuses one parse per direction); `sdc_range`
    follows only SDCs [first, last) (training solves SDCs from their own starts, §4.5.1);
    `observer` sees every decision and may substitute the action executed (DAgger's expert).
    """

    command_id = parse.command_id if parse else f"episode-{seed}-{next(_RUNS)}"
    parse = parse or language.read(text, command_id)
    max_steps = int(max_steps or settings("episode")["max_steps"])
    first, last = sdc_range or (0, len(parse.sdcs))
    policy.reset()
    mapper = Mapper(mapper_config, seed=seed)
    mapper.config["language_prior"] = bool(language_prior)   # without it annotations only set command_id
    robot = SimRobot(world, seed=seed, noise=noise, known_map=known_map)
    rejected: list[str] = []

    def fold(fold_input, message, what):
        """The mapper refuses bad input and keeps its state (contracts.md); so does the loop."""
        try:
            fold_input(message)
        except WireError as exc:
            rejected.append(f"{what}: {exc}")

    fold(mapper.fold_observation, robot.initial_observation(), "observation 0")
    fold(mapper.fold_annotations, parse.annotations, "annotations")

    actions: list[Action] = []
    steps: list[Step] = []
    k, end_event = first, "gave_up"
    distribution = mapper.distribution()
    while k < last and len(actions) < max_steps:
        if distribution.places.visited is None:
            rejected.append("the mapper has no current place to decide from")
            break
        decision = policy.evaluate(parse.sdcs, k, distribution)
        if observer is not None:
            override = observer(decision, distribution, k, robot)
            if override is not None:
                decision.chosen = override
        action = decision.action(distribution.command_id, k)
        actions.append(action)
        keep = not steps or action.kind == "stop"
        steps.append(Step(action, distribution if keep else None, tuple(robot.pose)))
        if action.kind == "stop":
            k += 1
            continue
        for observation in robot.execute(action):
            fold(mapper.fold_observation, observation, f"observation {observation.seq}")
        distribution = mapper.distribution()
        steps[-1].pose = tuple(robot.pose)
    if k >= last and last > first:
        end_event = "arrived"
    if steps and steps[-1].distribution is None:
        steps[-1].distribution = distribution

    goal = goal or (world.goal and (world.goal.x, world.goal.y))
    error = math.hypot(robot.pose[0] - goal[0], robot.pose[1] - goal[1]) if goal else None
    return EpisodeResult(
        text=text, command_id=command_id, parse=parse, end_event=end_event, end_pose=tuple(robot.pose),
        distance=robot.distance, decisions=len(actions), sdcs_completed=k - first, actions=actions, steps=steps,
        goal_distance=error, reached=None if error is None else (end_event == "arrived" and error <= success_radius),
        rejected=rejected)
