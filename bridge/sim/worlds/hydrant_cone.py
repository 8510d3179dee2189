"""Open-room hydrant/cone worlds of thesis Tables 7.2 and 7.4 (§7.3-7.4).

A room free of obstacles with nH hydrants and mC cones at random poses (minimum
separations), the robot at one side facing into it. The goal hydrant follows the
command's meaning: "behind the cone" is behind a cone as seen from the start (and no
other hydrant is), "nearest to the cone" is the hydrant clearly nearest to a cone, and
with no relation it is the (first) hydrant.
"""

from __future__ import annotations

import math
import re
from typing import Optional

import numpy as np

from ..config import load_config
from ..world import World, load_world

COMMANDS = {
    None: "go to the hydrant",
    "behind": "go to the hydrant behind the cone",
    "nearest": "go to the hydrant nearest to the cone",
}
_CONFIG = re.compile(r"^\s*(\d+)\s*H\s*,?\s*(\d+)\s*C\s*$", re.IGNORECASE)


def parse_config(config: str) -> tuple[int, int]:
    """"2H1C" (or "2H, 1C") → (2 hydrants, 1 cone)."""
    m = _CONFIG.match(config or "")
    if not m:
        raise ValueError(f"world configuration {config!r} must look like 2H1C (hydrants, cones)")
    hydrants, cones = int(m.group(1)), int(m.group(2))
    if hydrants < 1:
        raise ValueError(f"world configuration {config!r} needs at least one hydrant")
    return hydrants, cones


def relation_of(command: Optional[str]) -> Optional[str]:
    """The spatial relation a `--command` names: behind, nearest, or None."""
    if command is None or command.lower() in ("null", "none", ""):
        return None
    if command.lower() not in COMMANDS:
        raise ValueError(f"command {command!r} must be one of behind, nearest, null")
    return command.lower()


def is_behind(hydrant, cone, start, max_angle: float, max_distance: float) -> bool:
    """Behind `cone` as seen from `start`: beyond it, within `max_angle` of the start→cone ray."""
    ray = np.subtract(cone, start)
    beyond = np.subtract(hydrant, cone)
    d = float(np.hypot(*beyond))
    if d < 1e-9 or d > max_distance:
        return False
    cos = float(np.dot(ray, beyond) / (np.hypot(*ray) * d))
    return math.degrees(math.acos(max(-1.0, min(1.0, cos)))) <= max_angle


def generate(config: str = "1H1C", seed: int = 0, sensor_range: Optional[float] = None,
             relation: Optional[str] = None, params: Optional[dict] = None) -> World:
    """A validated hydrant/cone World; the same arguments always give the same world."""
    relation = relation_of(relation)
    hydrants, cones = parse_config(config)
    p = params or load_config()["generators"]["hydrant-cone"]
    sensor_range = float(sensor_range if sensor_range is not None else load_config()["sensor"]["range"])
    if not 0 < sensor_range <= 100:
        raise ValueError(f"sensing range {sensor_range} m must be in (0, 100]")
    if relation and cones < 1:
        raise ValueError(f"the relation {relation!r} needs at least one cone, {config} has none")
    rng = np.random.default_rng(seed)
    length, width = p["room"]
    usable = (length - 2 * p["wall_margin"]) * (width - 2 * p["wall_margin"])
    if (hydrants + cones) * math.pi * (p["min_separation"] / 2) ** 2 > 0.9069 * usable:  # densest disc packing
        raise ValueError(f"could not place {config}: {hydrants + cones} objects {p['min_separation']} m apart "
                         f"do not fit in a {length:g} x {width:g} m room")
    start = (float(p["start_margin"]), 0.0)
    for _ in range(int(p["max_tries"])):
        placed = _attempt(rng, hydrants, cones, relation, start, length, width, p)
        if placed is not None:
            break
    else:
        raise ValueError(f"could not place {config} with the separations of configs/sim.yaml "
                         f"after {p['max_tries']} tries")
    cone_pts, hydrant_pts, goal = placed
    objects = [{"id": f"hydrant{i + 1}", "label": "hydrant", "x": _r(x), "y": _r(y)} for i, (x, y) in enumerate(hydrant_pts)]
    objects += [{"id": f"cone{i + 1}", "label": "cone", "x": _r(x), "y": _r(y)} for i, (x, y) in enumerate(cone_pts)]
    room = [[0.0, -width / 2], [length, -width / 2], [length, width / 2], [0.0, width / 2]]
    goal_obj = objects[goal]
    data = {
        "name": f"hydrant-cone-{config.upper().replace(' ', '').replace(',', '')}-{relation or 'null'}"
                f"-r{sensor_range:g}-s{seed}",
        "command": COMMANDS[relation],
        "robot": {"x": start[0], "y": start[1], "theta": 0.0},
        "sensor": {"range": sensor_range, "fov_deg": float(p["fov_deg"])},
        "walls": [room + [room[0]]],
        "objects": objects,
        "regions": [{"id": "room", "label": "room", "polygon": room}],
        "places": {"grid": float(p["spacing"])},
        "goal": {"object": goal_obj["id"], "x": goal_obj["x"], "y": goal_obj["y"]},
    }
    return load_world(data)


def _r(v: float) -> float:
    return round(float(v), 3)


def _attempt(rng, hydrants, cones, relation, start, length, width, p):
    """One try at placing everything; None when a constraint cannot be met this time."""
    margin, sep = p["wall_margin"], p["min_separation"]
    behind = p["behind"]
    far = behind["distance"][1]

    def free(pt, taken):
        x, y = pt
        return (margin <= x <= length - margin and abs(y) <= width / 2 - margin
                and math.dist(pt, start) >= p["min_start_distance"]
                and all(math.dist(pt, q) >= sep for q in taken))

    def sample(taken, ok=lambda pt: True):
        for _ in range(200):
            pt = (rng.uniform(margin, length - margin), rng.uniform(-width / 2 + margin, width / 2 - margin))
            if free(pt, taken) and ok(pt):
                return pt
        return None

    cone_pts = []
    for _ in range(cones):
        pt = sample(cone_pts)
        if pt is None:
            return None
        cone_pts.append(pt)
    hydrant_pts = []
    goal = 0
    if relation == "behind":
        cone = cone_pts[int(rng.integers(len(cone_pts)))]
        ray = math.atan2(cone[1] - start[1], cone[0] - start[0])
        angle = ray + math.radians(rng.uniform(-behind["max_angle_deg"], behind["max_angle_deg"]))
        d = rng.uniform(*behind["distance"])
        pt = (cone[0] + d * math.cos(angle), cone[1] + d * math.sin(angle))
        if not free(pt, cone_pts):
            return None
        hydrant_pts.append(pt)

    def not_behind_any(pt):
        return not any(is_behind(pt, c, start, behind["others_min_angle_deg"], 2 * far) for c in cone_pts)

    while len(hydrant_pts) < hydrants:
        pt = sample(cone_pts + hydrant_pts, not_behind_any if relation == "behind" else (lambda q: True))
        if pt is None:
            return None
        hydrant_pts.append(pt)
    if relation == "nearest":
        to_cone = [min(math.dist(h, c) for c in cone_pts) for h in hydrant_pts]
        order = np.argsort(to_cone)
        goal = int(order[0])
        if len(order) > 1 and to_cone[order[1]] - to_cone[order[0]] < p["nearest_margin"]:
            return None
    return cone_pts, hydrant_pts, goal
