"""World files (docs/contracts.md): the truth a simulated robot reveals as it travels.

A world is walls (polylines that block sight and motion), objects with optional
footprints, labeled regions, a place graph (explicit, or a `grid` lattice over free
space), the robot's start pose and its sensor. The thesis evaluates its policies on a
full semantic map "revealed" to a simulated robot under range and line-of-sight
constraints (§4.5.1, §6.3); `load_world` turns such a file into a validated `World`
and refuses a bad one with an error naming the problem.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

import numpy as np
import yaml

from ..config import merged
from . import geometry as geo
from .config import load_config

OBJECT_WALL_CLEARANCE = 0.05  # an object centre nearer than this to a wall is inside it


class WorldError(ValueError):
    """A world file that cannot be simulated; the message names where and why."""

    def __init__(self, where: str, reason: str, source: str = ""):
        self.where, self.reason = where, reason
        prefix = f"{source}: " if source else ""
        super().__init__(f"{prefix}{where}: {reason}" if where else f"{prefix}{reason}")


@dataclass(frozen=True)
class WorldObject:
    id: str
    label: str
    x: float
    y: float
    footprint: Optional[tuple[geo.Point, ...]] = None


@dataclass(frozen=True)
class Region:
    id: str
    label: str
    polygon: tuple[geo.Point, ...]

    def contains(self, x: float, y: float) -> bool:
        xs, ys = zip(*self.polygon)
        if not (min(xs) - 1e-9 <= x <= max(xs) + 1e-9 and min(ys) - 1e-9 <= y <= max(ys) + 1e-9):
            return False
        return geo.point_in_polygon(x, y, self.polygon)

    @property
    def centroid(self) -> geo.Point:
        return geo.polygon_centroid(self.polygon)


@dataclass(frozen=True)
class SensorSpec:
    range: float
    fov: float          # radians, full angle
    place_range: float  # free-space sensing (all around)


@dataclass(frozen=True)
class Goal:
    """Where a direction in this world should end, when a generator knows it."""

    x: float
    y: float
    object: Optional[str] = None
    region: Optional[str] = None


@dataclass
class WorldPlaces:
    """The world's true place graph (world frame): what the simulated robot moves on and reveals."""

    nodes: dict[str, geo.Point]
    edges: list[tuple[str, str]]
    neighbors: dict[str, set[str]] = field(default_factory=dict)

    def __post_init__(self):
        self.neighbors = {n: set() for n in self.nodes}
        for a, b in self.edges:
            self.neighbors[a].add(b)
            self.neighbors[b].add(a)

    def nearest(self, x: float, y: float) -> str:
        return min(self.nodes, key=lambda n: math.hypot(self.nodes[n][0] - x, self.nodes[n][1] - y))


@dataclass
class World:
    name: str
    robot: geo.Pose
    sensor: SensorSpec
    noise: dict
    walls: list[list[geo.Point]]
    objects: list[WorldObject]
    regions: list[Region]
    places: WorldPlaces
    goal: Optional[Goal] = None
    command: Optional[str] = None
    raw: dict = field(default_factory=dict, repr=False)

    def __post_init__(self):
        self.segments = geo.polyline_segments(self.walls)

    def region_at(self, x: float, y: float) -> Optional[Region]:
        """The first region containing the point (regions are listed innermost first)."""
        return next((r for r in self.regions if r.contains(x, y)), None)

    def object(self, object_id: str) -> WorldObject:
        return next(o for o in self.objects if o.id == object_id)

    @property
    def start_place(self) -> str:
        return self.places.nearest(self.robot[0], self.robot[1])

    def bounds(self) -> tuple[float, float, float, float]:
        """xmin, ymin, xmax, ymax over walls, regions, objects and places."""
        pts = [p for w in self.walls for p in w] + [p for r in self.regions for p in r.polygon]
        pts += [(o.x, o.y) for o in self.objects] + list(self.places.nodes.values()) + [self.robot[:2]]
        xs, ys = zip(*pts)
        return min(xs), min(ys), max(xs), max(ys)


# ---------------------------------------------------------------- loading

def load_world(path_or_dict: str | Path | dict, config: Optional[dict] = None) -> World:
    """Read and validate a world file (or an already-parsed mapping)."""
    source = ""
    if isinstance(path_or_dict, dict):
        data = path_or_dict
    else:
        source = str(path_or_dict)
        try:
            with open(path_or_dict, encoding="utf-8") as f:
                data = yaml.safe_load(f)
        except OSError as exc:
            raise WorldError("", f"cannot read the world file ({exc.strerror})", source) from None
        except yaml.YAMLError as exc:
            raise WorldError("", f"is not valid YAML ({exc})", source) from None
    try:
        return _build(data, config or load_config())
    except WorldError as exc:
        raise WorldError(exc.where, exc.reason, source) from None


def _fail(where: str, reason: str):
    raise WorldError(where, reason)


def _check_finite(value: Any, where: str) -> None:
    """Every number in a world must be finite: NaN and infinities are named where they sit."""
    if isinstance(value, bool):
        return
    if isinstance(value, float) and not math.isfinite(value):
        _fail(where, f"must be a finite number, got {value!r}")
    if isinstance(value, dict):
        for k, v in value.items():
            _check_finite(v, f"{where}.{k}" if where else str(k))
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            _check_finite(v, f"{where}[{i}]")


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(where, f"must be a number, got {value!r}")
    return float(value)


def _point(value: Any, where: str) -> geo.Point:
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        _fail(where, f"must be a point [x, y], got {value!r}")
    return (_number(value[0], f"{where}[0]"), _number(value[1], f"{where}[1]"))


def _points(value: Any, where: str) -> list[geo.Point]:
    if not isinstance(value, list):
        _fail(where, f"must be a list of points, got {type(value).__name__}")
    return [_point(p, f"{where}[{i}]") for i, p in enumerate(value)]


def _text(value: Any, where: str) -> str:
    if not isinstance(value, str) or not value.strip():
        _fail(where, f"must be a non-empty string, got {value!r}")
    return value


def _polygon(value: Any, where: str) -> tuple[geo.Point, ...]:
    """A closed simple polygon; a repeated first vertex at the end is accepted."""
    pts = _points(value, where)
    if len(pts) >= 2 and pts[0] == pts[-1]:
        pts = pts[:-1]
    distinct = {p for p in pts}
    if len(distinct) < 3 or abs(geo.polygon_area(pts)) < 1e-9:
        _fail(where, f"is an open polygon: {len(distinct)} distinct vertices enclosing no area "
                     "(a polygon needs at least 3 vertices that are not all on one line)")
    crossing = geo.self_crossing(pts)
    if crossing:
        _fail(where, f"is not a closed simple polygon: edges {crossing[0]} and {crossing[1]} cross")
    return tuple(pts)


def _unique(ids: list[str], where: str) -> None:
    seen = set()
    for i, x in enumerate(ids):
        if x in seen:
            _fail(f"{where}[{i}].id", f"duplicate id {x!r}")
        seen.add(x)


def _build(data: Any, config: dict) -> World:
    if not isinstance(data, dict):
        _fail("", f"a world must be a mapping, got {type(data).__name__}")
    _check_finite(data, "")
    name = _text(data.get("name", "world"), "name")

    robot = data.get("robot")
    if not isinstance(robot, dict):
        _fail("robot", "is required: {x, y, theta}")
    pose = (_number(robot.get("x"), "robot.x"), _number(robot.get("y"), "robot.y"),
            _number(robot.get("theta", 0.0), "robot.theta"))

    sensor_raw = data.get("sensor") or {}
    if not isinstance(sensor_raw, dict):
        _fail("sensor", "must be a mapping {range, fov_deg, noise}")
    defaults = config["sensor"]
    rng = _number(sensor_raw.get("range", defaults["range"]), "sensor.range")
    fov_deg = _number(sensor_raw.get("fov_deg", defaults["fov_deg"]), "sensor.fov_deg")
    place_range = sensor_raw.get("place_range", defaults.get("place_range"))
    place_range = rng if place_range is None else _number(place_range, "sensor.place_range")
    if rng <= 0 or place_range <= 0:
        _fail("sensor.range", "sensing ranges must be positive")
    if not 0 < fov_deg <= 360:
        _fail("sensor.fov_deg", f"must be in (0, 360], got {fov_deg}")
    noise = merged(config["noise"], sensor_raw.get("noise"))
    sensor = SensorSpec(rng, math.radians(fov_deg), place_range)

    walls = []
    for i, w in enumerate(data.get("walls") or []):
        pts = _points(w, f"walls[{i}]")
        if len(pts) < 2:
            _fail(f"walls[{i}]", "a wall polyline needs at least 2 points")
        walls.append(pts)
    segments = geo.polyline_segments(walls)

    objects = []
    for i, o in enumerate(data.get("objects") or []):
        where = f"objects[{i}]"
        if not isinstance(o, dict):
            _fail(where, "must be a mapping {id, label, x, y, footprint?}")
        fp = o.get("footprint")
        obj = WorldObject(_text(o.get("id"), f"{where}.id"), _text(o.get("label"), f"{where}.label"),
                          _number(o.get("x"), f"{where}.x"), _number(o.get("y"), f"{where}.y"),
                          None if fp is None else _polygon(fp, f"{where}.footprint"))
        _check_not_in_wall(obj, segments, where)
        objects.append(obj)
    _unique([o.id for o in objects], "objects")

    regions = []
    for i, r in enumerate(data.get("regions") or []):
        where = f"regions[{i}]"
        if not isinstance(r, dict):
            _fail(where, "must be a mapping {id, label, polygon}")
        regions.append(Region(_text(r.get("id"), f"{where}.id"), _text(r.get("label"), f"{where}.label"),
                              _polygon(r.get("polygon"), f"{where}.polygon")))
    _unique([r.id for r in regions], "regions")

    places_raw = data.get("places")
    if not isinstance(places_raw, dict):
        _fail("places", "is required: {nodes: {id: [x, y]}, edges: [[a, b]]} or {grid: spacing}")
    if "grid" in places_raw:
        places = _grid_places(places_raw, pose, segments, regions, objects, walls, config["places"])
    else:
        places = _explicit_places(places_raw, segments, config["places"])

    goal = _goal(data.get("goal"), objects, regions)
    command = data.get("command")
    if command is not None:
        command = _text(command, "command")
    return World(name, pose, sensor, noise, walls, objects, regions, places, goal, command, raw=data)


def _check_not_in_wall(obj: WorldObject, segments: np.ndarray, where: str) -> None:
    dist = geo.point_segment_distance((obj.x, obj.y), segments)
    if len(dist) and dist.min() < OBJECT_WALL_CLEARANCE:
        _fail(where, f"object {obj.id!r} at ({obj.x:g}, {obj.y:g}) is inside wall segment {int(dist.argmin())}")
    if obj.footprint:
        for k, edge in enumerate(geo.polygon_edges(obj.footprint)):
            hit = geo.segments_cross((edge[0], edge[1]), (edge[2], edge[3]), segments)
            if hit.any():
                _fail(f"{where}.footprint", f"object {obj.id!r} footprint edge {k} runs into wall segment "
                                            f"{int(np.argmax(hit))}")


def _explicit_places(raw: dict, segments: np.ndarray, params: dict) -> WorldPlaces:
    nodes_raw = raw.get("nodes")
    if not isinstance(nodes_raw, dict) or not nodes_raw:
        _fail("places.nodes", "must be a non-empty mapping {id: [x, y]}")
    nodes = {str(k): _point(v, f"places.nodes.{k}") for k, v in nodes_raw.items()}
    edges = []
    for i, e in enumerate(raw.get("edges") or []):
        if not isinstance(e, (list, tuple)) or len(e) != 2:
            _fail(f"places.edges[{i}]", f"must be a pair [a, b], got {e!r}")
        a, b = str(e[0]), str(e[1])
        for end in (a, b):
            if end not in nodes:
                _fail(f"places.edges[{i}]", f"unknown place {end!r}")
        if a == b:
            _fail(f"places.edges[{i}]", f"an edge must join two places, got {a!r} twice")
        if geo.segments_cross(nodes[a], nodes[b], segments).any():
            _fail(f"places.edges[{i}]", f"edge {a}-{b} passes through a wall")
        edges.append((a, b))
    return WorldPlaces(nodes, edges)


def _grid_places(raw: dict, start: geo.Pose, segments: np.ndarray, regions: list[Region],
                 objects: list[WorldObject], walls: list, params: dict) -> WorldPlaces:
    """A lattice over free space anchored at the start, connected part reachable from it.

    Free means: inside some region (when the world has regions, else inside the walls'
    bounding box), at least `clearance` from walls and footprints. Edges join lattice
    neighbours whose straight connection keeps `edge_clearance` from every wall.
    """
    spacing = _number(raw["grid"], "places.grid")
    if spacing <= 0:
        _fail("places.grid", f"the lattice spacing must be positive, got {spacing}")
    clearance = float(raw.get("clearance", params["clearance"]))
    edge_clearance = float(raw.get("edge_clearance", params["edge_clearance"]))
    neighbors = int(raw.get("neighbors", params["neighbors"]))
    outline = [p for r in regions for p in r.polygon] or [p for w in walls for p in w]
    if not outline:
        _fail("places.grid", "a grid needs walls or regions to bound it")
    xs, ys = zip(*outline)
    i_range = range(math.floor((min(xs) - start[0]) / spacing), math.ceil((max(xs) - start[0]) / spacing) + 1)
    j_range = range(math.floor((min(ys) - start[1]) / spacing), math.ceil((max(ys) - start[1]) / spacing) + 1)
    obstacles = np.concatenate([segments] + [geo.polygon_edges(o.footprint) for o in objects if o.footprint]) \
        if any(o.footprint for o in objects) else segments

    def free(x, y):
        if regions and not any(r.contains(x, y) for r in regions):
            return False
        if not regions and not (min(xs) < x < max(xs) and min(ys) < y < max(ys)):
            return False
        if len(obstacles) and geo.point_segment_distance((x, y), obstacles).min() < clearance:
            return False
        return not any(o.footprint and geo.point_in_polygon(x, y, o.footprint) for o in objects)

    cells = {}
    for i in i_range:
        for j in j_range:
            x, y = start[0] + i * spacing, start[1] + j * spacing
            if free(x, y):
                cells[(i, j)] = (round(x, 6), round(y, 6))
    steps = [(1, 0), (0, 1)] + ([(1, 1), (1, -1)] if neighbors == 8 else [])
    adjacency: dict = {c: [] for c in cells}
    for (i, j), p in cells.items():
        for di, dj in steps:
            q = cells.get((i + di, j + dj))
            if q is not None and geo.segment_clearance(p, q, obstacles) >= edge_clearance:
                adjacency[(i, j)].append((i + di, j + dj))
                adjacency[(i + di, j + dj)].append((i, j))
    if (0, 0) not in cells:
        _fail("robot", f"the start ({start[0]:g}, {start[1]:g}) is not free space for the place lattice")
    reach, frontier = {(0, 0)}, [(0, 0)]
    while frontier:
        c = frontier.pop()
        for n in adjacency[c]:
            if n not in reach:
                reach.add(n)
                frontier.append(n)

    def name(c):
        return f"g{c[0]}_{c[1]}"

    nodes = {name(c): cells[c] for c in sorted(reach)}
    edges = sorted({tuple(sorted((name(c), name(n)))) for c in reach for n in adjacency[c]})
    return WorldPlaces(nodes, [tuple(e) for e in edges])


def _goal(raw: Any, objects: list[WorldObject], regions: list[Region]) -> Optional[Goal]:
    if raw is None:
        return None
    if not isinstance(raw, dict):
        _fail("goal", "must be a mapping {object|region, x?, y?}")
    obj, reg = raw.get("object"), raw.get("region")
    if obj is not None:
        match = [o for o in objects if o.id == obj]
        if not match:
            _fail("goal.object", f"unknown object {obj!r}")
        x, y = match[0].x, match[0].y
    elif reg is not None:
        match = [r for r in regions if r.id == reg]
        if not match:
            _fail("goal.region", f"unknown region {reg!r}")
        x, y = match[0].centroid
    else:
        x, y = None, None
    x = _number(raw.get("x", x), "goal.x")
    y = _number(raw.get("y", y), "goal.y")
    return Goal(x, y, obj, reg)


class _PlainDumper(yaml.SafeDumper):
    """YAML without anchors, so that a shared vertex list reads as plain numbers."""

    def ignore_aliases(self, data):
        return True


def dump_world(data: dict, path: str | Path) -> None:
    """Write a world mapping as YAML (after validating it)."""
    load_world(data)
    with open(path, "w", encoding="utf-8") as f:
        yaml.dump(data, f, Dumper=_PlainDumper, sort_keys=False, default_flow_style=None, width=100)
