"""Where a clause's path ends on the grid: the goal point of a relation and the cells that reach it.

"to a traffic barrel" ends at the barrel; "to the building" at any free cell beside it (a
building's own cells are blocked); "to the right of the building" at a point past the
building's edge on the right of the line from the route's start to it (Table 8.1's last
command). The same rules serve the truth (demonstrations, scoring) and the robot's estimate.
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from .features import Point, Scene

# (along, left) of the ray from the route's start to the landmark, per relation
DIRECTIONS = {"behind": (1.0, 0.0), "in front of": (-1.0, 0.0), "left of": (0.0, 1.0), "right of": (0.0, -1.0)}
MAX_MARCH_M = 30.0   # a building's edge lies within this of its centre


def beyond_point(scene: Scene, start: Point, landmark: Point, relation: str, gap: float,
                 unseen_extent: float = 0.0) -> Point:
    """The point `gap` past the landmark's blocked cells in the `relation` direction, as seen from
    `start` ("to the right of the building", "a barrel behind the building" not yet seen). A body
    the robot has not seen all of (the march from the landmark runs on into unseen cells) is
    taken to reach at least `unseen_extent` from the landmark: a building seen from its front is
    as deep as buildings are, not as deep as its front wall."""
    ray = np.subtract(landmark, start)
    ray = ray / max(float(np.hypot(*ray)), 1e-9)
    along, left = DIRECTIONS[relation]
    direction = along * ray + left * np.array([-ray[1], ray[0]])
    g = scene.grid
    steps = np.arange(0.0, MAX_MARCH_M, g.cell / 2)
    rc = g.index(np.asarray(landmark) + steps[:, None] * direction)
    blocked = scene.blocked[rc[:, 0], rc[:, 1]]
    inside = np.flatnonzero(blocked)
    edge = 0.0
    if inside.size:      # only the run of blocked cells that starts at the landmark is its body
        breaks = np.flatnonzero(np.diff(inside) > 1)
        edge = steps[inside[breaks[0]] if breaks.size else inside[-1]]
    if unseen_extent > 0:
        hidden = blocked | scene.unknown[rc[:, 0], rc[:, 1]]
        seen_free = np.flatnonzero(~hidden)
        if not seen_free.size or steps[seen_free[0]] > unseen_extent:
            edge = max(edge, unseen_extent)
    return tuple(np.asarray(landmark) + (edge + gap) * direction)


def goal_cells(scene: Scene, point: Point, radius: float, seen: bool = False) -> np.ndarray:
    """Flat indices of the free cells within `radius` of the free space nearest `point` (so a goal
    inside a footprint is reached beside it). For a `seen` goal only known free space counts when
    there is any: a building's unseen inside is not where the robot can stand beside it."""
    g = scene.grid
    free = ~scene.blocked
    if seen and (free & ~scene.unknown).any():
        free = free & ~scene.unknown
    d = np.linalg.norm(g.centres() - np.asarray(point, dtype=float), axis=-1)
    if not free.any():
        return np.zeros(0, dtype=int)
    nearest = float(d[free].min())
    return np.flatnonzero(free & (d <= nearest + radius))


def relation_goal(scene: Scene, start: Point, landmark: Point, relation: Optional[str], gap: float,
                  unseen_extent: float = 0.0) -> Point:
    """The goal point of "to the <relation> of <landmark>"; the landmark itself for any other relation."""
    if relation in ("left of", "right of"):
        return beyond_point(scene, start, landmark, relation, gap, unseen_extent)
    return tuple(map(float, landmark))
