"""The record of one direction-following run, and the one definition of its success (thesis §7.3).

A `Run` is what was seen of one command, in process (`run_episode`) or on the wire
(`follow`): the parse, each decision with the map distribution the policy had when it
chose it, and how it ended. `score_against` relates it to the world's truth; `reached`
and `goal_error` then score it, the same for `langmap follow`, `langmap eval` and every
bench; `outcome` gives its numbers for `--json`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

from bridge.messages import Action, MapDistribution, Parse
from bridge.sim.geometry import point_in_polygon
from bridge.sim.world import Goal

# Thesis §7.3/§7.4: "a run is successful if the robot's final destination is within
# 1.5 m of the intended goal". The metric of the simulated experiments and `langmap eval`;
# Table 4.1 scores its corpora within 5 m (`langmap bench corpus --radius`).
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
    success_radius: float = SUCCESS_RADIUS_M  # how near the goal point a stop counts as reaching it
    # inputs refused and skipped: by the mapper in process, undecodable messages on the wire
    rejected: list[str] = field(default_factory=list)
    questions: list = field(default_factory=list)   # the policy's questions (langmap.question/1), in order
    answers: list = field(default_factory=list)     # the option each one's answer picked (label), None unanswered
    utterances: list[str] = field(default_factory=list)   # what was said after the command, in order
    reopened: list = field(default_factory=list)    # earlier clauses gone back to (policy/across.py), in order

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


def score_against(run: Run, world, goal: Optional[Goal] = None, success_radius: float = SUCCESS_RADIUS_M) -> Run:
    """Relate the run to the world's truth: its intended goal (`goal`, else the world's: a point,
    and the polygon of a goal region), how near counts, and where the mapper's `map` frame (the
    robot's start) sits in the world."""
    if not success_radius > 0:
        raise ValueError(f"the success radius must be a positive number of metres, got {success_radius!r}")
    goal = goal or world.goal
    polygon = None
    if goal is not None and goal.region is not None:
        polygon = next((r.polygon for r in world.regions if r.id == goal.region), None)
        if polygon is None:
            raise ValueError(f"goal region {goal.region!r} is not a region of world {world.name!r}")
    run.goal = (goal.x, goal.y) if goal is not None else None
    run.goal_region = [tuple(p) for p in polygon] if polygon is not None else None
    run.success_radius = float(success_radius)
    run.map_origin = tuple(world.robot)
    run.places = dict(world.places.nodes)
    return run


def goal_error(run: Run) -> Optional[float]:
    """How far from the goal point the run ended (m); None without a goal or an end pose."""
    if run.goal is None or run.end_pose is None:
        return None
    return math.hypot(run.end_pose[0] - run.goal[0], run.end_pose[1] - run.goal[1])


def at_goal(run: Run, x: float, y: float) -> bool:
    """Whether a stop at (x, y) is at the run's goal: within its success radius of the goal point,
    or anywhere inside the goal region when the goal is one (the kitchen of Table 7.5)."""
    if run.goal is None:
        raise ValueError("the run has no goal to compare with: score it against its world first")
    return (math.hypot(x - run.goal[0], y - run.goal[1]) <= run.success_radius
            or (run.goal_region is not None and point_in_polygon(x, y, run.goal_region)))


def reached(run: Run) -> Optional[bool]:
    """Thesis §7.3: the policy declared arrival (stopped on its last SDC) at the goal (`at_goal`);
    None without a goal."""
    if goal_error(run) is None:
        return None
    return run.end_event == "arrived" and at_goal(run, run.end_pose[0], run.end_pose[1])


def outcome(run: Run) -> dict:
    """The run's numbers, for `--json`."""
    error = goal_error(run)
    return {
        "text": run.text,
        "command_id": run.command_id,
        "end": run.end_event,
        "reached": reached(run),
        "goal": list(run.goal) if run.goal else None,
        "goal_error_m": _round(error),
        "success_radius_m": run.success_radius,
        "end_pose": [_round(v) for v in run.end_pose] if run.end_pose else None,
        "pose_source": run.pose_source,
        "distance_m": _round(run.distance),
        "distance_source": run.distance_source,
        "decisions": run.decisions,
        "sdcs_completed": run.sdcs_completed,
        "sdcs_total": run.sdcs_total,
        "wall_time_s": _round(run.wall_time),
        "rejected": list(run.rejected),
        "questions": [{"question_id": q.question_id, "text": q.text} for q in run.questions],
        "answers": list(run.answers),
        "actions": [{"sdc_index": s.action.sdc_index, "kind": s.action.kind, "target": s.action.target,
                     "landmark": s.action.landmark, "cost": _round(s.action.cost)} for s in run.steps],
    }


def _round(value, digits: int = 3):
    return None if value is None else round(float(value), digits)

