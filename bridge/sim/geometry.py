"""Plane geometry for the simulated sensor: line of sight, polygons, frames.

The simulated robot must obey line of sight and sensing range computed from the
metric map (thesis §4.5.1, §6.3). Walls are segments `(x1, y1, x2, y2)`; batches of
segments are numpy arrays of shape (N, 4) so that one sight line is tested against
every wall at once.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

Point = tuple[float, float]
Pose = tuple[float, float, float]  # x, y, theta (yaw, counter-clockwise)
Segment = tuple[float, float, float, float]
EPS = 1e-9


def wrap_angle(a: float) -> float:
    """An angle in (-π, π]."""
    return math.atan2(math.sin(a), math.cos(a))


def to_frame(pose: Pose, x: float, y: float) -> Point:
    """Express the point (x, y) in the frame of `pose` (REP-103: x forward, y left)."""
    px, py, th = pose
    dx, dy = x - px, y - py
    c, s = math.cos(th), math.sin(th)
    return (c * dx + s * dy, -s * dx + c * dy)


def from_frame(pose: Pose, x: float, y: float) -> Point:
    """The inverse of `to_frame`: a point given in the frame of `pose`, in the parent frame."""
    px, py, th = pose
    c, s = math.cos(th), math.sin(th)
    return (px + c * x - s * y, py + s * x + c * y)


def compose(pose: Pose, dx: float, dy: float, dtheta: float) -> Pose:
    """`pose ⊕ (dx, dy, dtheta)` with the increment in the robot frame of `pose`."""
    x, y = from_frame(pose, dx, dy)
    return (x, y, wrap_angle(pose[2] + dtheta))


def relative(a: Pose, b: Pose) -> Pose:
    """The increment that takes pose `a` to pose `b`, in the frame of `a` (`a ⊕ rel = b`)."""
    dx, dy = to_frame(a, b[0], b[1])
    return (dx, dy, wrap_angle(b[2] - a[2]))


def as_segments(walls: Sequence[Sequence[float]] | np.ndarray) -> np.ndarray:
    arr = np.asarray(walls, dtype=float)
    return arr.reshape(-1, 4)


def polyline_segments(polylines) -> np.ndarray:
    """Every consecutive pair of points of every polyline, as segments."""
    return as_segments([[*w[k], *w[k + 1]] for w in polylines for k in range(len(w) - 1)])


def _cross(ax, ay, bx, by):
    return ax * by - ay * bx


def _crossings(p: Point, rx, ry, walls: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(crosses, collinear) of the rays from p along (rx, ry) with every wall: scalars for one
    ray, columns for many (one broadcast over rays × walls)."""
    x1, y1, x2, y2 = walls.T
    sx, sy = x2 - x1, y2 - y1
    denom = _cross(rx, ry, sx, sy)
    qpx, qpy = x1 - p[0], y1 - p[1]
    t_num = _cross(qpx, qpy, sx, sy)
    u_num = _cross(qpx, qpy, rx, ry)
    parallel = np.abs(denom) < EPS
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(parallel, -1.0, t_num / np.where(parallel, 1.0, denom))
        u = np.where(parallel, -1.0, u_num / np.where(parallel, 1.0, denom))
    crosses = (~parallel) & (t >= -EPS) & (t <= 1 + EPS) & (u >= -EPS) & (u <= 1 + EPS)
    return crosses, parallel & (np.abs(t_num) < EPS)


def segments_cross(p: Point, q: Point, walls: np.ndarray) -> np.ndarray:
    """Boolean per wall: does the closed segment p–q touch or cross it?"""
    if len(walls) == 0:
        return np.zeros(0, dtype=bool)
    rx, ry = q[0] - p[0], q[1] - p[1]
    hit, collinear = _crossings(p, rx, ry, walls)
    # collinear overlap: parallel and on the same line, with overlapping projections
    if collinear.any():
        x1, y1, x2, y2 = walls.T
        sx, sy = x2 - x1, y2 - y1
        qpx, qpy = x1 - p[0], y1 - p[1]
        rr = rx * rx + ry * ry
        if rr < EPS:
            return hit | (collinear & (point_segment_distance(p, walls) < 1e-7))
        t0 = (qpx * rx + qpy * ry) / rr
        t1 = t0 + (sx * rx + sy * ry) / rr
        lo, hi = np.minimum(t0, t1), np.maximum(t0, t1)
        hit |= collinear & (hi >= -EPS) & (lo <= 1 + EPS)
    return hit


def line_of_sight(p: Point, q: Point, walls: np.ndarray, end_margin: float = 1e-6) -> bool:
    """True when no wall blocks the sight line from p to q.

    The last `end_margin` metres before q are not tested, so that a point lying on a
    wall (a seen wall portion) or at a wall's end is visible from the free side.
    """
    d = math.hypot(q[0] - p[0], q[1] - p[1])
    if d <= end_margin:
        return True
    k = 1.0 - end_margin / d
    q_short = (p[0] + k * (q[0] - p[0]), p[1] + k * (q[1] - p[1]))
    return not bool(segments_cross(p, q_short, walls).any())


def lines_of_sight(p: Point, qs, walls: np.ndarray, end_margin: float = 1e-6) -> np.ndarray:
    """`line_of_sight` from p to each of `qs` at once, with the same result bit for bit.

    The sensors test hundreds of sight lines from one pose per observation; one broadcast over
    rays × walls does the elementwise arithmetic `segments_cross` does for one ray. A ray that
    lies along a wall (the rare collinear case) is decided by `segments_cross` itself."""
    seen = np.ones(len(qs), dtype=bool)
    rays, shortened = [], []
    for i, q in enumerate(qs):
        d = math.hypot(q[0] - p[0], q[1] - p[1])
        if d > end_margin:
            k = 1.0 - end_margin / d
            rays.append(i)
            shortened.append((p[0] + k * (q[0] - p[0]), p[1] + k * (q[1] - p[1])))
    if not rays or len(walls) == 0:
        return seen
    ends = np.array(shortened, dtype=float)
    crosses, collinear = _crossings(p, ends[:, 0:1] - p[0], ends[:, 1:2] - p[1], walls)
    hit, collinear = crosses.any(axis=1), collinear.any(axis=1)
    for row in np.flatnonzero(collinear & ~hit):
        hit[row] = bool(segments_cross(p, shortened[row], walls).any())
    seen[rays] = ~hit
    return seen


def points_segments_distance(points: np.ndarray, walls: np.ndarray) -> np.ndarray:
    """Distance matrix (points × segments)."""
    if len(walls) == 0 or len(points) == 0:
        return np.full((len(points), len(walls)), np.inf)
    px, py = points[:, 0:1], points[:, 1:2]
    x1, y1, x2, y2 = (walls[:, k][None, :] for k in range(4))
    sx, sy = x2 - x1, y2 - y1
    ll = sx * sx + sy * sy
    safe = np.where(ll > EPS, ll, 1.0)
    t = np.where(ll > EPS, ((px - x1) * sx + (py - y1) * sy) / safe, 0.0)
    t = np.clip(t, 0.0, 1.0)
    return np.hypot(x1 + t * sx - px, y1 + t * sy - py)


def point_segment_distance(p: Point, walls: np.ndarray) -> np.ndarray:
    """Distance from p to each segment."""
    return points_segments_distance(np.array([p], dtype=float), walls)[0]


def segment_clearance(p: Point, q: Point, walls: np.ndarray) -> float:
    """Smallest distance between segment p–q and any wall (0 when they touch)."""
    if len(walls) == 0:
        return math.inf
    if segments_cross(p, q, walls).any():
        return 0.0
    ends = points_segments_distance(np.array([p, q], dtype=float), walls).min()
    wall_ends = np.concatenate([walls[:, :2], walls[:, 2:]])
    back = points_segments_distance(wall_ends, as_segments([p[0], p[1], q[0], q[1]])).min()
    return float(min(ends, back))


def polygon_area(poly: Sequence[Point]) -> float:
    """Signed area (shoelace): positive when counter-clockwise."""
    a = 0.0
    n = len(poly)
    for i in range(n):
        x1, y1 = poly[i]
        x2, y2 = poly[(i + 1) % n]
        a += x1 * y2 - x2 * y1
    return a / 2.0


def polygon_centroid(poly: Sequence[Point]) -> Point:
    a = polygon_area(poly)
    if abs(a) < EPS:
        xs, ys = zip(*poly)
        return (sum(xs) / len(xs), sum(ys) / len(ys))
    cx = cy = 0.0
    n = len(poly)
    for i in range(n):
        x1, y1 = poly[i]
        x2, y2 = poly[(i + 1) % n]
        f = x1 * y2 - x2 * y1
        cx += (x1 + x2) * f
        cy += (y1 + y2) * f
    return (cx / (6 * a), cy / (6 * a))


def polygon_edges(poly: Sequence[Point]) -> np.ndarray:
    """The closed polygon's edges as segments."""
    n = len(poly)
    return as_segments([[*poly[i], *poly[(i + 1) % n]] for i in range(n)])


def point_in_polygon(x: float, y: float, poly: Sequence[Point]) -> bool:
    """Even-odd rule; points on the boundary count as inside."""
    edges = polygon_edges(poly)
    if (point_segment_distance((x, y), edges) < 1e-9).any():
        return True
    inside = False
    n = len(poly)
    for i in range(n):
        x1, y1 = poly[i]
        x2, y2 = poly[(i + 1) % n]
        if (y1 > y) != (y2 > y):
            xi = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            if xi > x:
                inside = not inside
    return inside


def self_crossing(poly: Sequence[Point]) -> tuple[int, int] | None:
    """The first pair of non-adjacent edges that touch, or None for a simple polygon."""
    edges = polygon_edges(poly)
    n = len(edges)
    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue  # adjacent through the closing vertex
            e = edges[i]
            if segments_cross((e[0], e[1]), (e[2], e[3]), edges[j:j + 1])[0]:
                return (i, j)
    return None
