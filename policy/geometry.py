"""Path geometry for the §3.4 features: the shapes of shortest paths and their relation to points.

Every action's path is measured from the same place (the SDC's start, Fig. 3.8), so all of
them are branches of one shortest-path tree. `PathTree` walks that tree once, level by
level, and gives every place's path shape and the projection of every landmark point onto
every place's path (places × points) without a Python loop over paths or points: a path's
closest segment to a point is its parent path's, unless its own last segment is strictly
closer (the first closest segment wins, as along a single polyline).
"""

from __future__ import annotations

import numpy as np

MOVING = 1e-9           # m; a path step shorter than this does not change the heading
MIN_SEGMENT2 = 1e-12    # m²; floor of a segment's squared length in the projection


def wrap(angle):
    """Angle(s) to [-π, π)."""
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


def tree_levels(parent: np.ndarray, root: int) -> list[np.ndarray]:
    """The places at depth 1, 2, ... below `root` (parents are at the previous level);
    places whose parent chain does not reach the root belong to no level."""
    levels, current = [], np.array([root])
    while current.size:
        current = np.flatnonzero(np.isin(parent, current))
        if current.size:
            levels.append(current)
    return levels


class PathTree:
    """The shortest paths from `root` to every place, as polylines through `xy` (places × 2).

    `parent` is Dijkstra's predecessor array (negative for the root and for unreachable
    places). A place off the tree has the one-point path made of itself, as has the root.
    Per place: `origin` (the path's first place), `length`, `total_turn`, `net_turn`,
    `forward` and `left` (displacement in the start frame) and `final_heading` (the last
    heading of a moving step, else `heading`).
    """

    def __init__(self, xy: np.ndarray, parent: np.ndarray, root: int, heading: float):
        self.xy = np.asarray(xy, float).reshape(-1, 2)
        n = len(self.xy)
        self.parent = np.asarray(parent).astype(int)
        self.root = int(root)
        self.heading = float(heading)
        self.levels = tree_levels(self.parent, self.root)
        on_tree = np.zeros(n, dtype=bool)
        on_tree[self.root] = True
        for level in self.levels:
            on_tree[level] = True
        self.origin = np.where(on_tree, self.root, np.arange(n))
        self.length = np.zeros(n)
        self.total_turn = np.zeros(n)
        self.final_heading = np.full(n, self.heading)
        for c in self.levels:
            p = self.parent[c]
            step = self.xy[c] - self.xy[p]
            seg = np.hypot(step[:, 0], step[:, 1])
            moving = seg > MOVING
            h = np.arctan2(step[:, 1], step[:, 0])
            self.length[c] = self.length[p] + seg
            self.total_turn[c] = self.total_turn[p] + np.where(moving, np.abs(wrap(h - self.final_heading[p])), 0.0)
            self.final_heading[c] = np.where(moving, h, self.final_heading[p])
        self.net_turn = wrap(self.final_heading - self.heading)
        d = self.xy - self.xy[self.origin]
        cos, sin = np.cos(self.heading), np.sin(self.heading)
        self.forward = cos * d[:, 0] + sin * d[:, 1]
        self.left = -sin * d[:, 0] + cos * d[:, 1]

    def project(self, q: np.ndarray, signed: bool = False) -> tuple[np.ndarray, ...]:
        """For every place's path and every point of q (m×2): the arc length along the path of
        the point's closest point on it, and the distance to it (places × m). A one-point path
        projects everything to arc length 0. `signed` adds the side the point is on, seen along
        the closest segment's heading (the start heading for a one-point path): the sine of its
        bearing there, +1 straight left, -1 straight right (REP-103, y left)."""
        q = np.asarray(q, float).reshape(-1, 2)
        n, m = len(self.xy), len(q)
        qx, qy = q[:, 0], q[:, 1]
        arc = np.zeros((n, m))
        lateral2 = np.full((n, m), np.inf)          # squared; the root's children start their own polyline
        side = np.zeros((n, m)) if signed else None
        cum = np.zeros(n)                           # arc length at each place along its path
        for c in self.levels:
            p = self.parent[c]
            ax, ay = self.xy[p, 0, None], self.xy[p, 1, None]
            abx, aby = self.xy[c, 0, None] - ax, self.xy[c, 1, None] - ay
            seg_len2 = np.maximum(abx * abx + aby * aby, MIN_SEGMENT2)
            seg_len = np.sqrt(seg_len2)
            rx, ry = qx - ax, qy - ay                                                 # level × m
            cross = (abx * ry - aby * rx) / seg_len if signed else None               # signed offset from the line
            t = rx * abx
            t += ry * aby
            t /= seg_len2
            np.clip(t, 0.0, 1.0, out=t)
            rx -= t * abx
            ry -= t * aby
            rx *= rx
            ry *= ry
            rx += ry                                                                  # squared distance
            before = lateral2[p]
            closer = rx < before
            lateral2[c] = np.minimum(rx, before)
            if signed:
                side[c] = np.where(closer, cross / np.sqrt(np.maximum(rx, MIN_SEGMENT2)), side[p])
            t *= seg_len
            t += cum[p, None]
            arc[c] = np.where(closer, t, arc[p])
            cum[c] = cum[p] + seg_len[:, 0]
        alone = self.origin == np.arange(n)
        dx, dy = qx - self.xy[alone, 0, None], qy - self.xy[alone, 1, None]
        lateral2[alone] = dx ** 2 + dy ** 2
        if not signed:
            return arc, np.sqrt(lateral2)
        left = np.cos(self.heading) * dy - np.sin(self.heading) * dx
        side[alone] = left / np.sqrt(np.maximum(lateral2[alone], MIN_SEGMENT2))
        return arc, np.sqrt(lateral2), np.clip(side, -1.0, 1.0)
