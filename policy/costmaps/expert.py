"""Demonstrated paths for Table 8.1's commands, planned over hand-specified "true" costs.

The thesis learns its cost functions from paths people demonstrated (§8.1, Eq. 8.4). Here the
demonstrator is a planner over costs written by hand from what each term means, computed on
the whole true world: "quickly" is short, "covertly" keeps out of sight of the town's open area
under watch (its plaza, bridge/sim/worlds/town.py) and near walls, "left of X" never passes X on its right as seen along the route from start to goal.
These costs exist only to make demonstrations and to score runs; the learner sees the paths and
its own features (policy/costmaps/features.py), never these numbers.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np
from matplotlib.path import Path as MplPath
from scipy import ndimage

from bridge.messages import SDC, PathConstraint
from bridge.sim import geometry as geo
from bridge.sim.world import World
from bridge.sim.worlds.town import PLAZA_ID

from .features import Grid, Point, Scene, cell_features, settings, visibility
from .goals import goal_cells, relation_goal
from .model import BASE, constraint_term
from .planner import shortest_path

# the demonstrator's costs per metre (thesis Table 8.1's terms)
GRASS = 0.4             # base: paved ground is preferred
NEAR_OBSTACLE = 3.0     # base: within CLEARANCE_M of anything blocked
CLEARANCE_M = 0.75
QUICKLY = 1.5           # quickly: length outweighs terrain
EXPOSED = 30.0          # covertly: per unit of exposure to the plaza (above length: a detour out of its sight pays) ...
AWAY_FROM_WALLS = 2.0   # ... and per unit of distance from walls (saturating at WALL_SCALE_M)
WALL_SCALE_M = 5.0
WRONG_SIDE = 6.0        # left of / right of: on the other side, alongside the landmark
SIDE_MARGIN_M = 2.0     # "alongside": within the landmark's extent along the route, plus this
POINT_EXTENT_M = 0.5    # the extent of a landmark without a footprint
OPEN_SPACING_M = 3.0    # observers of the open area: a lattice this fine over its free cells ...
SIGHT_RANGE_M = 15.0    # ... each seeing this far


@dataclass
class Truth:
    """The whole true world on the grid: what the demonstrator and the scorer know."""

    world: World
    scene: Scene
    exposure: np.ndarray        # (ny, nx) observers of the plaza that see the cell, over the most any cell has
    wall_distance: np.ndarray   # (ny, nx) metres to the nearest building wall


def wall_cells(segments: np.ndarray, grid: Grid) -> np.ndarray:
    """(ny, nx) bool: the cells the wall segments pass through."""
    walls = np.zeros((grid.ny, grid.nx), dtype=bool)
    for x1, y1, x2, y2 in segments:
        n = max(2, int(np.ceil(np.hypot(x2 - x1, y2 - y1) / (grid.cell / 4))) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        rc = grid.index(np.hstack([x1 + t * (x2 - x1), y1 + t * (y2 - y1)]))
        walls[rc[:, 0], rc[:, 1]] = True
    return walls


def blocked_cells(world: World, grid: Grid) -> np.ndarray:
    """Cells a wall passes through, inside a footprint, or outside the world."""
    centres = grid.centres().reshape(-1, 2)
    blocked = wall_cells(world.segments, grid).ravel()
    for o in world.objects:
        if o.footprint:
            blocked |= MplPath(o.footprint).contains_points(centres)
    xmin, ymin, xmax, ymax = world.bounds()
    blocked |= (centres[:, 0] < xmin) | (centres[:, 0] > xmax) | (centres[:, 1] < ymin) | (centres[:, 1] > ymax)
    return blocked.reshape(grid.ny, grid.nx)


def terrain_of(world: World, grid: Grid, terrains) -> np.ndarray:
    """Per cell the index of its region's label in `terrains` (first region wins), -1 for none."""
    centres = grid.centres().reshape(-1, 2)
    out = np.full(len(centres), -1)
    for r in reversed(world.regions):     # regions are listed innermost first: let the first win
        if r.label in terrains:
            out[MplPath(r.polygon).contains_points(centres)] = list(terrains).index(r.label)
    return out.reshape(grid.ny, grid.nx)


def truth(world: World) -> Truth:
    g, f = settings("grid"), settings("features")
    xmin, ymin, xmax, ymax = world.bounds()
    grid = Grid.covering(np.array([[xmin, ymin], [xmax, ymax]]), g["cell"], 0.0)
    blocked = blocked_cells(world, grid)
    # the first wall of a town is its fence: it bounds the world and hides nothing
    building_walls = wall_cells(geo.polyline_segments(world.walls[1:]), grid)
    landmarks: dict[str, list[Point]] = {}
    for o in world.objects:
        landmarks.setdefault(o.label, []).append((o.x, o.y))
    scene = Scene(grid, blocked, np.zeros_like(blocked), terrain_of(world, grid, f["terrains"]), landmarks)
    wall_distance = ndimage.distance_transform_edt(~building_walls) * grid.cell
    plazas = [r for r in world.regions if r.id == PLAZA_ID]
    if not plazas:
        raise ValueError(f"world {world.name} has no region {PLAZA_ID!r}: no open area to keep out of sight of")
    centres = grid.centres()
    on_plaza = MplPath(plazas[0].polygon).contains_points(centres.reshape(-1, 2)).reshape(blocked.shape)
    lattice = (np.arange(grid.ny)[:, None] % int(OPEN_SPACING_M / grid.cell) == 0) & \
              (np.arange(grid.nx)[None, :] % int(OPEN_SPACING_M / grid.cell) == 0)
    observers = centres[on_plaza & ~blocked & lattice]
    exposure = visibility(building_walls, grid, observers, SIGHT_RANGE_M)
    return Truth(world, scene, exposure / max(float(exposure.max()), 1e-9), wall_distance)


def extent_along(world: World, landmark_id: str, direction: np.ndarray) -> float:
    o = world.object(landmark_id)
    if not o.footprint:
        return POINT_EXTENT_M
    return float(np.abs((np.asarray(o.footprint) - [o.x, o.y]) @ direction).max())


def true_cost(t: Truth, task: dict, start: Point, goal: Point) -> np.ndarray:
    """The demonstrator's cost per metre in every cell for one task."""
    s = t.scene
    d_obs = ndimage.distance_transform_edt(~s.blocked) * s.grid.cell
    grass = settings("features")["terrains"].index("grass")
    cost = 1.0 + GRASS * (s.terrain == grass) + NEAR_OBSTACLE * (d_obs < CLEARANCE_M)
    if task["mode"] == "quickly":
        cost = cost + QUICKLY
    elif task["mode"] == "covertly":
        cost = cost + EXPOSED * t.exposure + AWAY_FROM_WALLS * np.minimum(t.wall_distance, WALL_SCALE_M) / WALL_SCALE_M
    route = np.subtract(goal, start)
    d = route / max(float(np.hypot(*route)), 1e-9)
    centres = s.grid.centres()
    for c in task["constraints"]:
        o = t.world.object(c["landmark"])
        rel = centres - [o.x, o.y]
        lateral = d[0] * rel[..., 1] - d[1] * rel[..., 0]
        alongside = np.abs(rel @ d) <= extent_along(t.world, o.id, d) + SIDE_MARGIN_M
        wrong = lateral < 0 if c["relation"] == "left of" else lateral > 0
        cost = cost + WRONG_SIDE * (wrong & alongside)
    return cost


def goal_point(t: Truth, task: dict, start: Point) -> Point:
    goal = task["goal"]
    if "object" in goal:
        o = t.world.object(goal["object"])
        return (o.x, o.y)
    ground = t.world.object(goal["near"])
    return relation_goal(t.scene, start, (ground.x, ground.y), "right of", settings("planner")["beside_gap"])


def task_sdc(task: dict, world: World) -> SDC:
    """The clause a task's command means, as the language peer fills it (docs/contracts.md)."""
    label = {o.id: o.label for o in world.objects}
    goal = task["goal"]
    landmark = label[goal["object"]] if "object" in goal else label[goal["near"]]
    relation = "to" if "object" in goal else "right of"
    ground = label.get(task["goal_ground"]) if task["goal_ground"] else None
    constraints = [PathConstraint(relation=c["relation"], landmark=label[c["landmark"]],
                                  side=c["relation"].split()[0]) for c in task["constraints"]]
    return SDC(verb="navigate", relation=relation, landmark=landmark, nav_relation=task["goal_relation"],
               nav_landmark=ground, constraints=constraints, mode=task["mode"])


@dataclass
class Demo:
    """One demonstrated path with what learning needs: φ per active term on the true scene."""

    world: str
    task: dict
    scene: Scene
    start: int
    goals: np.ndarray
    path: list[int]
    phi: dict[str, np.ndarray]      # term → (ny, nx, F)


def term_landmarks(task: dict, world: World) -> list[tuple[str, Optional[Point]]]:
    out: list[tuple[str, Optional[Point]]] = [(BASE, None)]
    if task["mode"]:
        out.append((f"mode:{task['mode']}", None))
    for c in task["constraints"]:
        o = world.object(c["landmark"])
        out.append((constraint_term(c["relation"], False), (o.x, o.y)))
    return out


def demonstrations(world: World, t: Optional[Truth] = None) -> list[Demo]:
    """Every task of a town, demonstrated from the robot's start."""
    t = t or truth(world)
    g = t.scene.grid
    start = tuple(world.robot[:2])
    radius = settings("planner")["goal_radius"]
    out = []
    for task in world.raw["tasks"]:
        goal = goal_point(t, task, start)
        goals = goal_cells(t.scene, goal, radius)
        source = int(g.flat(start))
        path = shortest_path(true_cost(t, task, start, goal), t.scene.blocked, g.cell, source, goals)
        phi = {term: cell_features(t.scene, start, goal, lm) for term, lm in term_landmarks(task, world)}
        out.append(Demo(world.name, task, t.scene, source, goals, path, phi))
    return out
