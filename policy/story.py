"""The record of one direction-following run, and its story for people (thesis §7.3).

A `Run` is what an observer of the wire sees of one command: the parse, each decision
with the map distribution the policy had when it chose it, and how it ended. `outcome`
scores it the way thesis §7.3/§7.4 score runs (stopped within 1.5 m of the intended
goal); `tell` narrates it: what it hypothesized, where it looked, where it stopped.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

from bridge.client import most_probable_hypotheses
from bridge.messages import Action, MapDistribution, Parse
from bridge.sim.geometry import from_frame, point_in_polygon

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


def summary(run: Run) -> str:
    """The outcome in a few lines: reached or not, end pose, distance, decisions, SDCs, time."""
    verdict = {True: "REACHED the goal", False: "did NOT reach the goal", None: "no goal to score against"}[reached(run)]
    lines = [f"{verdict} ({_ending(run)})"]
    error = goal_error(run)
    if error is not None:
        lines.append(f"  goal ({run.goal[0]:.2f}, {run.goal[1]:.2f}), stopped {error:.2f} m from it "
                     f"(success within {SUCCESS_RADIUS_M} m)")
    if run.end_pose is not None:
        x, y, theta = run.end_pose
        lines.append(f"  end pose    x={x:.2f} m  y={y:.2f} m  yaw={math.degrees(theta):.0f} deg ({run.pose_source})")
    if run.distance is not None:
        lines.append(f"  distance    {run.distance:.2f} m ({run.distance_source})")
    total = run.sdcs_total if run.sdcs_total is not None else "?"
    lines.append(f"  decisions   {run.decisions}")
    lines.append(f"  SDCs done   {run.sdcs_completed} of {total}")
    lines.append(f"  wall time   {run.wall_time:.1f} s")
    return "\n".join(lines)


def _ending(run: Run) -> str:
    return {"arrived": "the policy declared it had arrived",
            "gave_up": "the policy gave up",
            "max_steps": "stopped by the --max-steps bound",
            "timeout": "stopped by the timeout"}.get(run.end_event, run.end_event)


# ---------------------------------------------------------------- the story

def tell(run: Run) -> list[str]:
    """What it read, hypothesized, looked at and where it stopped, one line per event.

    Positions are in the world frame when the run knows where the map frame sits
    (`score_against`), else in the mapper's `map` frame.
    """
    lines = [f'Direction: "{run.text}"']
    if run.parse is not None:
        clauses = "; ".join(f"{i + 1}) {_clause(sdc)}" for i, sdc in enumerate(run.parse.sdcs)) or "nothing to follow"
        lines.append(f"Read it as {len(run.parse.sdcs)} clause(s): {clauses}")
    if run.start_pose is not None:
        lines.append(f"Started at {_xy(run.start_pose)}.")
    here = _to_world(run)
    seen: list[tuple[str, float, float]] = []
    for i, step in enumerate(run.steps, start=1):
        dist = step.distribution
        if dist is not None:
            lines += _saw(dist, seen, here)
            hyps = most_probable_hypotheses(dist, top=2)
            if hyps:
                lines.append("  believed " + ", ".join(
                    f"{_a(label)} exists with p={p:.2f}, around {_xy(here(x, y))}" for label, p, (x, y) in hyps))
        lines.append(f"Step {i}: {_decision(step, run.places, here)}")
    if run.final_distribution is not None:
        lines += _saw(run.final_distribution, seen, here)
    lines.append(_where_it_stopped(run))
    return lines


def _to_world(run: Run):
    origin = run.map_origin
    return (lambda x, y: from_frame(origin, x, y)) if origin is not None else (lambda x, y: (x, y))


def _a(label: str) -> str:
    return f"{'an' if label[:1].lower() in 'aeiou' else 'a'} {label}"


def _xy(point) -> str:
    return f"({point[0]:.1f}, {point[1]:.1f})"


def _clause(sdc) -> str:
    words = [sdc.verb or "go", sdc.relation, sdc.landmark, sdc.nav_relation, sdc.nav_landmark]
    return " ".join(w for w in words if w)


def _decision(step: Step, places: Optional[dict], here) -> str:
    action = step.action
    where = f" at {_xy(step.pose)}" if step.pose else ""
    if action.kind == "stop":
        return f"declared clause {action.sdc_index + 1} done and stopped{where}"
    if places and action.target in places:
        place = places[action.target]  # the truth, when the world is known
    else:
        place = _place_position(step.distribution, action.target)
        place = here(*place) if place else None
    target = f"place {action.target}" + (f" {_xy(place)}" if place else "")
    toward = f", looking for the {action.landmark}" if action.landmark else ""
    verb = "backtracked to" if action.kind == "backtrack" else "explored toward"
    return f"{verb} {target}{toward} (clause {action.sdc_index + 1}, cost {action.cost:.2f}); now{where}"


def _place_position(dist: Optional[MapDistribution], place_id) -> Optional[tuple[float, float]]:
    if dist is None or dist.places is None:
        return None
    for node in dist.places.nodes:
        if node.id == place_id:
            return node.x, node.y
    return None


def _saw(dist: MapDistribution, seen: list, here, radius: float = SUCCESS_RADIUS_M) -> list[str]:
    """The observed objects/regions of the most probable map not yet told (none within `radius` of one told)."""
    if not dist.particles:
        return []
    best = max(dist.particles, key=lambda p: p.weight)
    new = []
    for node in best.nodes:
        if node.status != "observed":
            continue
        x, y = here(*node.mean)
        if any(label == node.label and math.hypot(x - sx, y - sy) < radius for label, sx, sy in seen):
            continue
        seen.append((node.label, x, y))
        new.append(f"{_a(node.label)} region around {_xy((x, y))}" if node.kind == "region"
                   else f"{_a(node.label)} at {_xy((x, y))}")
    return ["  saw " + ", ".join(new)] if new else []


def _where_it_stopped(run: Run) -> str:
    where = f" at {_xy(run.end_pose)}" if run.end_pose else ""
    error = goal_error(run)
    verdict = {True: "the goal was reached", False: "the goal was NOT reached", None: "no goal to compare"}[reached(run)]
    off = f", {error:.1f} m from the goal" if error is not None else ""
    return f"Ended{where} ({_ending(run)}){off}: {verdict}."


# ---------------------------------------------------------------- the picture

def path_by_sdc(run: Run, world) -> tuple[list[tuple[float, float]], list[int]]:
    """The places the robot passed, in the world frame, and the indices where each SDC began.

    Read from the actions' place paths (the robot moves place to place, and a path starts
    at the robot's place), so it works for any run whose world is known, in process or
    over the wire.
    """
    nodes = world.places.nodes
    points: list[tuple[float, float]] = []
    breaks, sdc = [], 0
    for step in run.steps:
        if step.action.sdc_index != sdc and points:
            breaks.append(len(points) - 1)
        sdc = step.action.sdc_index
        points += [tuple(nodes[p]) for p in step.action.path if p in nodes and (not points or tuple(nodes[p]) != points[-1])]
    if not points:
        points = [tuple(run.start_pose[:2]) if run.start_pose else tuple(world.robot[:2])]
    return points, breaks


def path_length(points) -> float:
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(points, points[1:]))


def chosen_steps(run: Run, panels: int = 3) -> list[int]:
    """Which steps to picture (thesis Figs 7.6/7.7: the start, the middle, the end)."""
    have = [i for i, s in enumerate(run.steps) if s.distribution is not None]
    if len(have) <= panels:
        return have
    return sorted({have[round(k * (len(have) - 1) / (panels - 1))] for k in range(panels)})


def draw_run(world, run: Run, path: str, panels: int = 3) -> None:
    """One PNG: the map distribution at chosen steps with the path so far, coloured by SDC."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bridge.sim.render import draw_distribution, draw_path, draw_world

    points, breaks = path_by_sdc(run, world)
    chosen = chosen_steps(run, panels) or [None]
    fig, axes = plt.subplots(1, len(chosen), figsize=(max(6.0, 4.6 * len(chosen)), 5.3), squeeze=False)
    for ax, index in zip(axes[0], chosen):
        draw_world(ax, world, places=False, truth_alpha=0.3)
        if index is None:
            draw_path(ax, points, breaks)
            ax.set_title("path")
            continue
        step = run.steps[index]
        draw_distribution(ax, step.distribution, origin=run.map_origin or world.robot)
        upto = _points_before(run, index, world)
        draw_path(ax, points[:upto], [b for b in breaks if b < upto])
        ax.set_title(f"step {index + 1} of {run.decisions}: {step.action.kind}", fontsize=9)
    handles, names = axes[0][-1].get_legend_handles_labels()
    if handles:  # below the panels, where it hides nothing
        fig.legend(handles, names, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    verdict = {True: "reached", False: "not reached", None: "no goal"}[reached(run)]
    fig.suptitle(f'"{run.text}": {verdict}, {run.distance or 0:.1f} m, {run.decisions} decisions', fontsize=10)
    fig.tight_layout(rect=(0, 0.1, 1, 0.95))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _points_before(run: Run, index: int, world) -> int:
    """How many path points the robot had reached when it made decision `index` (+1: the start)."""
    before = Run(text=run.text, command_id=run.command_id, start_pose=run.start_pose, steps=run.steps[:index])
    return len(path_by_sdc(before, world)[0])
