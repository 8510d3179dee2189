"""The office world of thesis Table 7.5: "go to the kitchen that is down the hallway".

A hallway with rooms on both sides, each behind a door; the robot starts in an office
at the hallway's west end and the kitchen is one of the rooms at the far (east) end
(§7.3 "Reasoning about regions", §7.4). Walls run on half-metre lines and doors are
centred on whole metres so that the 1 m place lattice (anchored at the start) passes
through every door.
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from ..config import load_config
from ..geometry import polygon_centroid
from ..world import World, load_world

COMMAND = "go to the kitchen that is down the hallway"
FURNITURE = {"kitchen": ["refrigerator", "microwave"], "office": ["desk"], "lab": ["table"],
             "conference room": ["table"], "elevator lobby": ["elevator"], "bathroom": ["sink"]}


def room_widths(rng, total: int, lo: int, hi: int) -> list[int]:
    """Room widths (whole metres) filling `total` along one side of the hallway."""
    widths = []
    while total > 0:
        w = int(rng.integers(lo, hi + 1))
        if total - w < lo:
            w = total
        widths.append(w)
        total -= w
    return widths


def generate(seed: int = 0, sensor_range: Optional[float] = None, params: Optional[dict] = None) -> World:
    """A validated office-hallway-kitchen World, deterministic per seed."""
    p = params or load_config()["generators"]["office-kitchen"]
    rng = np.random.default_rng(seed)
    sensor_range = float(sensor_range if sensor_range is not None else p["sensor_range"])
    length = int(rng.integers(p["hallway_length"][0], p["hallway_length"][1] + 1))
    half = p["hallway_width"] / 2
    x0, x1 = 0.5, 0.5 + length
    depth = {side: int(rng.integers(p["room_depth"][0], p["room_depth"][1] + 1)) for side in (1, -1)}

    rooms = []  # (side, xa, xb, door_x)
    for side in (-1, 1):
        xa = x0
        for w in room_widths(rng, length, *p["room_width"]):
            door = int(rng.integers(int(xa + 1.5), int(xa + w - 1.5) + 1))
            rooms.append((side, xa, xa + w, door))
            xa += w
    office = rooms[0]  # south side, west end: the start
    far = [r for r in rooms if r is not office and r[2] >= x1 - 0.5 and r[1] >= x0 + length / 2]
    far = far or [r for r in rooms if r is not office][-2:]
    kitchen = far[int(rng.integers(len(far)))]

    walls = [[[x0, -half - depth[-1]], [x1, -half - depth[-1]], [x1, half + depth[1]],
              [x0, half + depth[1]], [x0, -half - depth[-1]]]]
    regions, objects = [], []
    others = list(p["other_rooms"])
    for k, (side, xa, xb, door) in enumerate(rooms):
        y_wall, y_back = side * half, side * (half + depth[side])
        gap = p["door_width"] / 2
        walls.append([[xa, y_wall], [door - gap, y_wall]])
        walls.append([[door + gap, y_wall], [xb, y_wall]])
        if xb < x1:
            walls.append([[xb, y_wall], [xb, y_back]])
        rid = "office" if (side, xa) == office[:2] else "kitchen" if (side, xa) == kitchen[:2] else f"room{k + 1}"
        label = rid if rid in ("office", "kitchen") else others[int(rng.integers(len(others)))]
        regions.append({"id": rid, "label": label,
                        "polygon": [[xa, y_wall], [xb, y_wall], [xb, y_back], [xa, y_back]]})
        for f, name in enumerate(FURNITURE.get(label, [])):
            fx = xa + 1.25 + f * (xb - xa - 2.5) / max(1, len(FURNITURE[label]) - 1)
            objects.append({"id": f"{rid}-{name}", "label": name, "x": fx, "y": y_back - side * 0.75})
    regions.append({"id": "hallway", "label": "hallway", "polygon": [[x0, -half], [x1, -half], [x1, half], [x0, half]]})

    cx, cy = polygon_centroid(next(r["polygon"] for r in regions if r["id"] == "kitchen"))
    side, xa, xb, door = office
    start = (float(int(xa + (xb - xa) / 2)), float(side * int(half + depth[side] / 2 + 0.5)))
    data = {
        "name": f"office-kitchen-s{seed}",
        "command": COMMAND,
        "robot": {"x": start[0], "y": start[1], "theta": float(np.pi / 2 * -side)},
        "sensor": {"range": sensor_range, "fov_deg": float(p["fov_deg"])},
        "walls": walls,
        "objects": objects,
        "regions": regions,
        "places": {"grid": float(p["spacing"])},
        "goal": {"region": "kitchen", "x": round(cx, 3), "y": round(cy, 3)},
    }
    return load_world(data)
