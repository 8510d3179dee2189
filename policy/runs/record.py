"""The record of one direction-following run, and the one definition of its success (thesis §7.3).

A `Run` is what an observer of the wire sees of one command: the parse, each decision
with the map distribution the policy had when it chose it, and how it ended. `reached`
scores it the way thesis §7.3/§7.4 score runs (stopped within 1.5 m of the intended
goal); `outcome` gives its numbers for `--json` and the bench tables.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

from bridge.messages import Action, MapDistribution, Parse
from bridge.sim.geometry import point_in_polygon

# Thesis §7.3/§7.4: "a run is successful if the robot's final destination is within
# 1.5 m of the intended goal". A definition of the metric, not a tunable parameter.
SUCCESS_RADIUS_M = 1.5

# how a run can end: the policy's own verdicts, then the follower's safety bounds
END_EVENTS = ("arrived", "gave_up", "max_steps", "timeout")

Pose = tuple[float, float, float]


@dataclass
class Step:
    """One decision: the action and the distribution the policy chose it on."""

    action: Action
    distribution: Optional[MapDistribution] = None
    pose: Optional[Pose] = None  # the robot's pose once the action was done


@dataclass
class Run:
    text: str
    command_id: str
    parse: Optional[Parse] = None
    start_pose: Optional[Pose] = None
    steps: list[Step] = field(default_factory=list)
    final_distribution: Optional[MapDistribution] = None
    end_event: str = "timeout"
    end_pose: Optional[Pose] = None
    distance: Optional[float] = None  # metres traveled
    distance_source: str = "simulator"
    goal: Optional[tuple[float, float]] = None
    goal_region: Optional[list[tuple[float, float]]] = None  # polygon, when the goal is a region
    wall_time: float = 0.0
    pose_source: str = "simulator"  # or "mapper estimate" when only the wire was seen
    map_origin: Optional[Pose] = None  # the mapper's `map` frame (the start pose) in the world frame
    places: Optional[dict] = None  # place id → true (x, y), when the world is known

    @property
    def decisions(self) -> int:
        return len(self.steps)

    @property
    def sdcs_total(self) -> Optional[int]:
        return len(self.parse.sdcs) if self.parse else None

    @property
    def sdcs_completed(self) -> int:
        """SDCs the policy declared done: a stop on SDC i ends it (contracts.md, step 4)."""
        return len({s.action.sdc_index for s in self.steps if s.action.kind == "stop"})


def score_against(run: Run, world) -> Run:
    """Relate the run to the world's truth: its intended goal (a point, and the polygon of a
    goal region) and where the mapper's `map` frame (the robot's start) sits in the world."""
    goal = world.goal
    if goal is not None:
        run.goal = (goal.x, goal.y)
        if goal.region is not None:
            run.goal_region = [tuple(p) for p in next(r.polygon for r in world.regions if r.id == goal.region)]
    run.map_origin = tuple(world.robot)
    run.places = dict(world.places.nodes)
    return run


def goal_error(run: Run) -> Optional[float]:
    if run.goal is None or run.end_pose is None:
        return None
    return math.hypot(run.end_pose[0] - run.goal[0], run.end_pose[1] - run.goal[1])


def reached(run: Run) -> Optional[bool]:
    """Thesis §7.3: the robot stopped (arrived) within 1.5 m of the goal, or inside the goal
    region when the goal is one (the kitchen of Table 7.5); None without a goal."""
    error = goal_error(run)
    if error is None:
        return None
    near = error <= SUCCESS_RADIUS_M or (run.goal_region is not None
                                              and point_in_polygon(run.end_pose[0], run.end_pose[1], run.goal_region))
    return run.end_event == "arrived" and near


def outcome(run: Run) -> dict:
    """The run's numbers, for `--json` and the bench tables."""
    error = goal_error(run)
    return {
        "text": run.text,
        "command_id": run.command_id,
        "end": run.end_event,
        "reached": reached(run),
        "goal": list(run.goal) if run.goal else None,
        "goal_error_m": _round(error),
        "end_pose": [_round(v) for v in run.end_pose] if run.end_pose else None,
        "pose_source": run.pose_source,
        "distance_m": _round(run.distance),
        "distance_source": run.distance_source,
        "decisions": run.decisions,
        "sdcs_completed": run.sdcs_completed,
        "sdcs_total": run.sdcs_total,
        "wall_time_s": _round(run.wall_time),
        "actions": [{"sdc_index": s.action.sdc_index, "kind": s.action.kind, "target": s.action.target,
                     "landmark": s.action.landmark, "cost": _round(s.action.cost)} for s in run.steps],
    }


def _round(value, digits: int = 3):
    return None if value is None else round(float(value), digits)

