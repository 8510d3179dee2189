"""A simulated person who knows where the direction means and corrects a wrong heading.

For tests and benches: given the world's truth and its intended goal, seeing the robot head
for (or stop at) an object of the goal's label that is not the goal, the person says "not
that one", or names the label ("the other hydrant"). What the robot heads for is the object
of that label nearest the place its action targets, or the place it stops at, when that
object lies within `HEADING_RADIUS_M` of it (a place that near is where one goes for it) and,
for a move, within sensing range of the robot: a robot that has not seen the object is only
exploring near it, and "not that one" would name nothing it knows.
"""

from __future__ import annotations

import math
from typing import Optional

from bridge.messages import Action

from .world import World

HEADING_RADIUS_M = 2.0


def heading_for(world: World, action: Action, here: str, radius: float = HEADING_RADIUS_M) -> Optional[str]:
    """The id of the object of the goal's label that `action` (taken at place `here`) goes for, or None."""
    x0, y0 = world.places.nodes[here]
    goal = world.goal
    if goal is None or goal.object is None:
        return None
    label = next(o.label for o in world.objects if o.id == goal.object)
    place = here if action.kind == "stop" else action.target
    if place not in world.places.nodes:
        return None
    x, y = world.places.nodes[place]
    same = [o for o in world.objects if o.label == label]
    nearest = min(same, key=lambda o: math.hypot(o.x - x, o.y - y))
    if math.hypot(nearest.x - x, nearest.y - y) > radius:
        return None
    seen = action.kind == "stop" or math.hypot(nearest.x - x0, nearest.y - y0) <= world.sensor.range
    return nearest.id if seen else None


def correction(world: World, action: Action, here: str, name_label: bool = False,
               radius: float = HEADING_RADIUS_M) -> Optional[str]:
    """What the person says on seeing `action`: a correction when it goes for the wrong object, else None."""
    wrong = heading_for(world, action, here, radius)
    if wrong is None or wrong == world.goal.object:
        return None
    label = next(o.label for o in world.objects if o.id == wrong)
    return f"the other {label}" if name_label else "not that one"
