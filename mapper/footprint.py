"""What the robot has already seen: sensor footprints (range, field of view, line of sight).

New hypothesized nodes must not be sampled in observed space (thesis §5.3), and a hypothesized
object inside this step's footprint that was not detected is negative information (Eq. 5.13).
With a detector that misses, observed space is soft: a spot looked at still hides an object
with the probability that every look there missed it (`ObservedSpace.unseen`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from matplotlib.path import Path as Polygon

from bridge.detection import DetectorModel


def _blocked(origin: np.ndarray, points: np.ndarray, walls: np.ndarray) -> np.ndarray:
    """For each point, whether the segment origin → point crosses any wall segment (m, 4)."""
    if len(walls) == 0 or len(points) == 0:
        return np.zeros(len(points), dtype=bool)
    d = points - origin                                  # (n, 2)
    a, b = walls[:, :2], walls[:, 2:]                    # (m, 2)
    e = b - a
    denom = d[:, None, 0] * e[None, :, 1] - d[:, None, 1] * e[None, :, 0]   # (n, m)
    w = a[None, :, :] - origin                           # (1, m, 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[..., 0] * e[None, :, 1] - w[..., 1] * e[None, :, 0]) / denom   # along the ray
        u = (w[..., 0] * d[:, None, 1] - w[..., 1] * d[:, None, 0]) / denom   # along the wall
    hit = (np.abs(denom) > 1e-12) & (t > 1e-9) & (t < 1 - 1e-9) & (u >= 0) & (u <= 1)
    return hit.any(axis=1)


@dataclass(frozen=True)
class Footprint:
    """One observation's sensed area, map frame. `walls` are occluder segments (m, 4)."""

    x: float
    y: float
    theta: float
    range: float
    fov: float
    walls: np.ndarray

    def contains(self, points: np.ndarray) -> np.ndarray:
        points = np.atleast_2d(np.asarray(points, dtype=float))
        origin = np.array([self.x, self.y])
        d = points - origin
        dist = np.hypot(d[:, 0], d[:, 1])
        bearing = np.arctan2(d[:, 1], d[:, 0]) - self.theta
        bearing = (bearing + math.pi) % (2 * math.pi) - math.pi
        inside = (dist <= self.range) & ((np.abs(bearing) <= self.fov / 2) | (self.fov >= 2 * math.pi - 1e-9))
        if inside.any():
            inside[inside] = ~_blocked(origin, points[inside], self.walls)
        return inside

    def local(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Map-frame points (n, 2) in the sensor's frame: (x ahead, y left)."""
        d = np.atleast_2d(np.asarray(points, dtype=float)) - np.array([self.x, self.y])
        c, s = math.cos(self.theta), math.sin(self.theta)
        return c * d[:, 0] + s * d[:, 1], c * d[:, 1] - s * d[:, 0]

    def missed(self, points: np.ndarray, model: DetectorModel) -> np.ndarray:
        """p(an object at each point is not detected from here): 1 outside the footprint, the
        detector's p_miss inside (1 nearer than its minimum range)."""
        points = np.atleast_2d(np.asarray(points, dtype=float))
        out = np.ones(len(points))
        inside = self.contains(points)
        if inside.any():
            out[inside] = model.miss(*self.local(points[inside]), self.range, self.fov)
        return out


def _no_walls() -> np.ndarray:
    return np.zeros((0, 4))


@dataclass(frozen=True)
class ObservedSpace:
    """The union of footprints and traversed region extents so far (immutable: folds build a new one).
    `walls` are every wall segment seen so far (m, 4), each once, carried from fold to fold so a
    fold adds only its own footprint's walls rather than stacking a whole run's again."""

    footprints: tuple[Footprint, ...] = ()
    regions: tuple[np.ndarray, ...] = ()
    walls: np.ndarray = field(default_factory=_no_walls, compare=False)

    def with_footprint(self, footprint: Footprint) -> "ObservedSpace":
        walls = self.walls
        if len(footprint.walls):
            walls = np.unique(np.round(np.vstack([walls, footprint.walls]), 3), axis=0)
        return ObservedSpace(self.footprints + (footprint,), self.regions, walls)

    def with_region(self, polygon: np.ndarray) -> "ObservedSpace":
        return ObservedSpace(self.footprints, self.regions + (np.asarray(polygon, dtype=float),), self.walls)

    def behind_walls(self, origin, points: np.ndarray) -> np.ndarray:
        """For each point, whether a wall seen so far stands between `origin` and it."""
        points = np.atleast_2d(np.asarray(points, dtype=float))
        return _blocked(np.asarray(origin, dtype=float)[:2], points, self.walls)

    def unseen(self, points: np.ndarray, model: DetectorModel, include_regions: bool = False) -> np.ndarray:
        """p(an object at each point went undetected by every look so far): Π p_miss over the
        footprints containing it; 0 inside a traversed region (`include_regions`), which the
        robot stood in. A detector that never misses gives 0 or 1, outside `contains` or not."""
        if model.miss_rate == 0:
            return (~self.contains(points, include_regions)).astype(float)
        points = np.atleast_2d(np.asarray(points, dtype=float))
        out = np.ones(len(points))
        for fp in self.footprints:
            out *= fp.missed(points, model)
        if include_regions:
            for poly in self.regions:
                out[Polygon(poly).contains_points(points)] = 0.0
        return out

    def contains(self, points: np.ndarray, include_regions: bool = False) -> np.ndarray:
        points = np.atleast_2d(np.asarray(points, dtype=float))
        seen = np.zeros(len(points), dtype=bool)
        for fp in self.footprints:
            todo = ~seen
            if not todo.any():
                break
            seen[todo] = fp.contains(points[todo])
        if include_regions:
            for poly in self.regions:
                seen |= Polygon(poly).contains_points(points)
        return seen
