"""Per-cell features of a cost map (thesis §8.1, Eq. 8.3: f_σ(ξ) = w_σᵀφ(ξ)).

A `Scene` is what a cost map is computed over, as plain arrays on a `Grid`: which cells are
blocked, which the robot has not seen, each cell's terrain, and where the landmarks of each
class are. `cell_features` turns a scene, the route (from the clause's start to a goal) and
the term's grounded landmark into φ for every cell at once (numpy and scipy.ndimage, no loop
over cells). Every feature lies in [0, 1], so with non-negative weights every cost map is
non-negative and the shortest path is well defined.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Optional, Sequence

import numpy as np
from scipy import ndimage

from bridge.config import config_path, load_yaml

Point = tuple[float, float]

# open_view: how many watchers on open ground (cells `far_from_obstacles` clear of anything
# blocked, on a lattice this coarse) within sight range have a clear line to a cell, saturating at
# VIEW_FULL (about 200 m² of open ground in view): a person on an open square spots someone at
# street scale. Unlike `exposure` (openness within a few metres) it tells ground in view of a
# plaza from a street behind buildings, which covert travel needs.
VIEW_SPACING_M = 3.0
OPEN_VIEW_M = 15.0
VIEW_FULL = 24.0


@lru_cache(maxsize=None)
def _settings() -> dict:
    return load_yaml(config_path("costmaps.yaml"))


def settings(section: str) -> dict:
    """One section of configs/costmaps.yaml, as a fresh dict."""
    return dict(_settings()[section])


def feature_names(params: Optional[dict] = None) -> tuple[str, ...]:
    """The layout of φ: what a model file records so that its weights mean the same on load."""
    p = params or settings("features")
    return ("one", "exposure", "open_far", "obstacle_near", "open_view",
            *(f"near:{c}" for c in p["landmark_classes"]), "landmark_near", "left_side", "right_side",
            *(f"terrain:{t}" for t in p["terrains"]), "unknown")


@dataclass(frozen=True)
class Grid:
    """Cells of side `cell` with the centre of cell (0, 0) at (x0, y0); arrays are [row=y, col=x]."""

    x0: float
    y0: float
    cell: float
    nx: int
    ny: int

    @classmethod
    def covering(cls, points: np.ndarray, cell: float, margin: float) -> "Grid":
        lo, hi = points.min(axis=0) - margin, points.max(axis=0) + margin
        nx, ny = (int(np.ceil((hi[k] - lo[k]) / cell)) + 1 for k in range(2))
        return cls(float(lo[0]), float(lo[1]), float(cell), nx, ny)

    def centres(self) -> np.ndarray:
        """(ny, nx, 2) cell centres."""
        xs = self.x0 + self.cell * np.arange(self.nx)
        ys = self.y0 + self.cell * np.arange(self.ny)
        return np.stack(np.meshgrid(xs, ys), axis=-1)

    def index(self, points) -> np.ndarray:
        """(…, 2) points → (…, 2) [row, col], clipped into the grid."""
        p = np.asarray(points, dtype=float)
        col = np.clip(np.rint((p[..., 0] - self.x0) / self.cell), 0, self.nx - 1).astype(int)
        row = np.clip(np.rint((p[..., 1] - self.y0) / self.cell), 0, self.ny - 1).astype(int)
        return np.stack([row, col], axis=-1)

    def flat(self, points) -> np.ndarray:
        rc = self.index(points)
        return rc[..., 0] * self.nx + rc[..., 1]

    def point(self, flat_index) -> np.ndarray:
        flat_index = np.asarray(flat_index)
        return np.stack([self.x0 + self.cell * (flat_index % self.nx),
                         self.y0 + self.cell * (flat_index // self.nx)], axis=-1)


@dataclass
class Scene:
    """A world as the planner sees it: the truth for demonstrations, an estimate when unknown."""

    grid: Grid
    blocked: np.ndarray                 # (ny, nx) bool: walls, footprints, outside the known world
    unknown: np.ndarray                 # (ny, nx) bool: not seen yet (planned through optimistically)
    terrain: np.ndarray                 # (ny, nx) int: index into the terrain list, -1 for none
    landmarks: dict[str, list[Point]]   # class label → positions


def obstacle_distance(scene: Scene) -> np.ndarray:
    """Metres from each cell to the nearest blocked cell (large when nothing is blocked)."""
    if not scene.blocked.any():
        return np.full(scene.blocked.shape, 1e3)
    return ndimage.distance_transform_edt(~scene.blocked) * scene.grid.cell


def _nearest_distance(centres: np.ndarray, points: Sequence[Point]) -> Optional[np.ndarray]:
    if not points:
        return None
    pts = np.asarray(points, dtype=float)
    d = np.linalg.norm(centres[:, :, None, :] - pts[None, None, :, :], axis=-1)
    return d.min(axis=-1)


def side_features(centres: np.ndarray, start: Point, goal: Point, landmark: Point, p: dict) -> tuple:
    """(left, right): how far a cell is on each side of `landmark`, relative to the line from the
    route's start to its goal ("left of X", thesis Table 8.1), fading along the route away from X."""
    direction = np.subtract(goal, start)
    norm = float(np.hypot(*direction))
    d = direction / norm if norm > 1e-9 else np.array([1.0, 0.0])
    rel = centres - np.asarray(landmark, dtype=float)
    lateral = d[0] * rel[..., 1] - d[1] * rel[..., 0]          # > 0: left of the landmark
    along = np.abs(rel @ d)
    band = np.exp(-(np.maximum(along - p["side_band"], 0.0) / p["side_falloff"]) ** 2)
    left = band / (1.0 + np.exp(-lateral / p["side_softness"]))
    return left, band - left


def visibility(opaque: np.ndarray, grid: Grid, observers: np.ndarray, sight: float) -> np.ndarray:
    """(ny, nx) how many of `observers` within `sight` metres have a clear line to each cell (ray marching)."""
    centres = grid.centres().reshape(-1, 2)
    seen = np.zeros(len(centres))
    samples = np.linspace(0.0, 1.0, int(np.ceil(sight / (grid.cell / 2))) + 1)[1:-1]
    for o in observers:
        near = np.flatnonzero(np.linalg.norm(centres - o, axis=1) <= sight)
        rc = grid.index(o + samples[None, :, None] * (centres[near][:, None, :] - o))
        seen[near[~opaque[rc[..., 0], rc[..., 1]].any(axis=1)]] += 1
    return seen.reshape(grid.ny, grid.nx)


_VIEWS: dict = {}


def open_view(scene: Scene, p: dict) -> np.ndarray:
    """The open_view column (see VIEW_SPACING_M) over what the robot knows: watchers stand only on
    ground known to be open, and ground not known to be free hides as a wall does (the place
    graph leaves a building's inside unknown, not blocked, until the robot comes by it). It
    depends only on the blocked and unknown cells, so the last scene's is kept: every hypothesis
    and term of one plan shares it."""
    g = scene.grid
    opaque = scene.blocked | scene.unknown
    key = (g, p["view_clearance"], opaque.tobytes())
    if key not in _VIEWS:
        d_open = ndimage.distance_transform_edt(~opaque) * g.cell if opaque.any() else np.full(opaque.shape, 1e3)
        step = max(1, int(round(VIEW_SPACING_M / g.cell)))
        lattice = (np.arange(g.ny)[:, None] % step == 0) & (np.arange(g.nx)[None, :] % step == 0)
        watchers = g.centres()[lattice & ~opaque & (d_open >= p["view_clearance"])]
        _VIEWS.clear()
        _VIEWS[key] = np.minimum(visibility(opaque, g, watchers, OPEN_VIEW_M) / VIEW_FULL, 1.0)
    return _VIEWS[key]


def cell_features(scene: Scene, start: Point, goal: Point, landmark: Optional[Point] = None,
                  params: Optional[dict] = None) -> np.ndarray:
    """φ for every cell: (ny, nx, F) in the order of `feature_names`."""
    p = params or settings("features")
    g = scene.grid
    centres = g.centres()
    shape = scene.blocked.shape
    d_obs = obstacle_distance(scene)
    free = (~scene.blocked).astype(float)
    width = max(1, int(round(p["open_radius"] / g.cell)))
    exposure = ndimage.uniform_filter(free, size=width, mode="constant", cval=1.0)
    columns = [np.ones(shape), exposure, np.minimum(d_obs, p["far_from_obstacles"]) / p["far_from_obstacles"],
               np.maximum(0.0, 1.0 - d_obs / p["obstacle_near"]), open_view(scene, p)]
    for label in p["landmark_classes"]:
        d = _nearest_distance(centres, scene.landmarks.get(label, []))
        columns.append(np.zeros(shape) if d is None else np.exp(-d / p["near_scale"]))
    if landmark is None:
        columns += [np.zeros(shape)] * 3
    else:
        d = np.linalg.norm(centres - np.asarray(landmark, dtype=float), axis=-1)
        columns += [np.exp(-d / p["near_scale"]), *side_features(centres, start, goal, landmark, p)]
    columns += [(scene.terrain == k).astype(float) for k in range(len(p["terrains"]))]
    columns.append(scene.unknown.astype(float))
    return np.stack(columns, axis=-1)
