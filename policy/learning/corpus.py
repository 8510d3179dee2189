"""Demonstration corpora (docs/contracts.md, world and corpus files): directions with their paths.

A corpus names its world (relative to the corpus file) and lists directions, each with a
start (pose or place), the demonstrated place path, optionally the path index range of
each SDC (`segments`, inclusive), the landmark object and the final heading of each SDC, and a
goal (else the path's end) with, optionally, the heading to end facing. Bad input raises CorpusError naming the file and the field.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import yaml

from bridge.sim.world import WorldError, load_world

Pose = tuple[float, float, float]


class CorpusError(ValueError):
    pass


@dataclass
class Direction:
    id: str
    text: str
    start: Pose
    path: list[str]
    segments: Optional[list[tuple[int, int]]]
    landmarks: Optional[list[Optional[str]]]
    goal: tuple[float, float]
    headings: Optional[list[Optional[float]]] = None   # map-frame heading when each SDC ends
    goal_heading: Optional[float] = None               # where the robot must face at the end


@dataclass
class Corpus:
    path: Path
    world: object
    directions: list[Direction]


def _fail(source, where, reason):
    raise CorpusError(f"{source}: {where}: {reason}")


def load_corpus(path: str | Path) -> Corpus:
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise CorpusError(f"{path}: cannot read the corpus ({exc.strerror})") from None
    except yaml.YAMLError as exc:
        raise CorpusError(f"{path}: is not valid YAML ({exc})") from None
    if not isinstance(data, dict) or "world" not in data or not isinstance(data.get("directions"), list):
        raise CorpusError(f"{path}: a corpus needs `world` and a `directions` list")
    world_path = Path(data["world"])
    world_path = world_path if world_path.is_absolute() else path.parent / world_path
    try:
        world = load_world(world_path)
    except WorldError as exc:
        raise CorpusError(f"{path}: world: {exc}") from None
    return Corpus(path, world, [_direction(d, i, world, path) for i, d in enumerate(data["directions"])])


def _direction(raw, i, world, source) -> Direction:
    where = f"directions[{i}]"
    if not isinstance(raw, dict):
        _fail(source, where, "must be a mapping")
    nodes = world.places.nodes
    text = raw.get("text")
    if not isinstance(text, str) or not text.strip():
        _fail(source, f"{where}.text", "must be a non-empty direction")
    route = raw.get("path")
    if not isinstance(route, list) or not route:
        _fail(source, f"{where}.path", "must be a non-empty list of place ids")
    route = [str(p) for p in route]
    for j, p in enumerate(route):
        if p not in nodes:
            _fail(source, f"{where}.path[{j}]", f"unknown place {p!r} in world {world.name!r}")
        if j and p != route[j - 1] and p not in world.places.neighbors[route[j - 1]]:
            _fail(source, f"{where}.path[{j}]", f"no edge from {route[j - 1]!r} to {p!r}")
    start = raw.get("start")
    if start is None:
        x, y = nodes[route[0]]
        start = (x, y, _heading(nodes, route, world.robot[2]))
    elif isinstance(start, str):
        if start not in nodes:
            _fail(source, f"{where}.start", f"unknown place {start!r}")
        x, y = nodes[start]
        start = (x, y, _heading(nodes, route, world.robot[2]))
    elif isinstance(start, dict) and all(isinstance(start.get(k), (int, float)) for k in ("x", "y", "theta")):
        start = (float(start["x"]), float(start["y"]), float(start["theta"]))
    else:
        _fail(source, f"{where}.start", "must be {x, y, theta} or a place id")
    segments = raw.get("segments")
    if segments is not None:
        if not isinstance(segments, list) or not all(isinstance(s, list) and len(s) == 2 for s in segments):
            _fail(source, f"{where}.segments", "must be a list of [first, last] path indices")
        segments = [(int(a), int(b)) for a, b in segments]
        for j, (a, b) in enumerate(segments):
            if not 0 <= a <= b < len(route):
                _fail(source, f"{where}.segments[{j}]", f"[{a}, {b}] is outside the path's {len(route)} places")
    landmarks = raw.get("landmarks")
    if landmarks is not None:
        ids = {o.id for o in world.objects} | {r.id for r in world.regions}
        for j, lm in enumerate(landmarks):
            if lm is not None and lm not in ids:
                _fail(source, f"{where}.landmarks[{j}]", f"unknown object or region {lm!r}")
    headings = raw.get("headings")
    if headings is not None:
        if not isinstance(headings, list) or not all(h is None or _number(h) for h in headings):
            _fail(source, f"{where}.headings", "must be a list of radians or null, one per SDC")
        headings = [None if h is None else float(h) for h in headings]
    goal = raw.get("goal")
    goal_heading = None
    if isinstance(goal, dict):
        if not all(_number(goal.get(k)) for k in ("x", "y")):
            _fail(source, f"{where}.goal", "must be {x, y, heading?} in metres and radians")
        if goal.get("heading") is not None:
            if not _number(goal["heading"]):
                _fail(source, f"{where}.goal.heading", f"must be radians, got {goal['heading']!r}")
            goal_heading = float(goal["heading"])
        goal = (float(goal["x"]), float(goal["y"]))
    else:
        goal = tuple(nodes[route[-1]])
    return Direction(str(raw.get("id", i)), text, start, route, segments, landmarks, goal, headings, goal_heading)


def _number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _heading(nodes, route, default: float) -> float:
    if len(route) < 2:
        return float(default)
    (x0, y0), (x1, y1) = nodes[route[0]], nodes[route[1]]
    return math.atan2(y1 - y0, x1 - x0)


def sdc_segments(direction: Direction, n_sdcs: int) -> list[list[str]]:
    """The demonstrated places of each SDC: `segments` when given, else an even split of the path."""
    route = direction.path
    if direction.segments is not None:
        if len(direction.segments) != n_sdcs:
            raise CorpusError(f"direction {direction.id!r}: {len(direction.segments)} segments for {n_sdcs} SDCs")
        return [route[a:b + 1] for a, b in direction.segments]
    cuts = [round(i * (len(route) - 1) / n_sdcs) for i in range(n_sdcs + 1)]
    return [route[cuts[i]:cuts[i + 1] + 1] for i in range(n_sdcs)]


def landmark_label(direction: Direction, index: int, world, phrase: Optional[str]) -> Optional[str]:
    """The label of SDC `index`'s demonstrated landmark: the annotated object's, else an object whose
    label the SDC's landmark phrase names, else none."""
    if direction.landmarks is not None and index < len(direction.landmarks):
        ident = direction.landmarks[index]
        if ident is None:
            return None
        return next(x.label for x in [*world.objects, *world.regions] if x.id == ident)
    if phrase:
        words = phrase.lower()
        labels = sorted({x.label for x in [*world.objects, *world.regions]}, key=len, reverse=True)
        return next((lab for lab in labels if lab.lower() in words), None)
    return None
