"""The story of one run for people: what it read, hypothesized, looked at and where it stopped (thesis §7.3)."""

from __future__ import annotations

import math
from typing import Optional

from bridge.client import most_probable_hypotheses
from bridge.messages import MapDistribution
from bridge.sim.geometry import from_frame

from .record import SUCCESS_RADIUS_M, Run, Step, goal_error, reached


def summary(run: Run) -> str:
    """The outcome in a few lines: reached or not, end pose, distance, decisions, SDCs, time."""
    verdict = {True: "REACHED the goal", False: "did NOT reach the goal", None: "no goal to score against"}[reached(run)]
    lines = [f"{verdict} ({_ending(run)})"]
    error = goal_error(run)
    if error is not None:
        anywhere = " or anywhere in the goal region" if run.goal_region is not None else ""
        lines.append(f"  goal ({run.goal[0]:.2f}, {run.goal[1]:.2f}), stopped {error:.2f} m from it "
                     f"(success within {run.success_radius:g} m{anywhere})")
    if run.end_pose is not None:
        x, y, theta = run.end_pose
        lines.append(f"  end pose    x={x:.2f} m  y={y:.2f} m  yaw={math.degrees(theta):.0f} deg ({run.pose_source})")
    if run.distance is not None:
        lines.append(f"  distance    {run.distance:.2f} m ({run.distance_source})")
    total = run.sdcs_total if run.sdcs_total is not None else "?"
    lines.append(f"  decisions   {run.decisions}")
    lines.append(f"  SDCs done   {run.sdcs_completed} of {total}")
    if run.questions:
        picked = ", ".join(a if a is not None else "no answer" for a in run.answers)
        lines.append(f"  questions   {len(run.questions)} asked; answers: {picked or 'none yet'}")
    lines.append(f"  wall time   {run.wall_time:.1f} s")
    return "\n".join(lines)


def _ending(run: Run) -> str:
    return {"arrived": "the policy declared it had arrived",
            "gave_up": "the policy gave up",
            "max_steps": "stopped by the --max-steps bound",
            "timeout": "stopped by the timeout"}.get(run.end_event, run.end_event)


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

