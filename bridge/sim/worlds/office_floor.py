"""Office floors: corridors, intersections, rooms behind doors, and the landmark vocabulary.

The thesis evaluates direction following on one office floor (MIT's Stata Center, §4.5.1:
corridors and rooms with 211 annotated objects) and on directions whose navigation
landmarks single out one of many doors (§6.3, Appendix A). That map is not available, so
this module builds such floors: a 1 m cell grid crossed by corridors (horizontal ones
span the floor; vertical ones cross some of the bands between them, making four-way and
T intersections), blocks of rooms along them, one door per room, and the objects the
thesis' directions name (couch, copier, fridge, trash can, water fountain, whiteboard,
elevator, stairs, ...) where one would find them. Cell centres are whole metres, walls run
on half-metre lines, so the 1 m place lattice passes every door.
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np

from ..config import load_config
from .office_kitchen import room_widths
from ..world import World, load_world

HALL = "hall"
SIDES = {(0, -1): "south", (0, 1): "north", (-1, 0): "west", (1, 0): "east"}


def corridor_starts(rng, count: int, total: int, width: int, min_block: int) -> list[int]:
    """Where `count` corridors of `width` start along an axis of `total` cells, blocks between ≥ min_block."""
    while count > 0 and total - count * width - (count + 1) * min_block < 0:
        count -= 1
    spare = total - count * width - (count + 1) * min_block
    gaps = [min_block + int(g) for g in rng.multinomial(spare, [1 / (count + 1)] * (count + 1))]
    starts, pos = [], gaps[0]
    for g in gaps[1:]:
        starts.append(pos)
        pos += width + g
    return starts


class FloorPlan:
    """The cell grid of one floor: which space each cell belongs to, and the doors."""

    def __init__(self, rng, p: dict):
        self.rng, self.p = rng, p
        self.width = int(rng.integers(p["size"][0][0], p["size"][0][1] + 1))
        self.height = int(rng.integers(p["size"][1][0], p["size"][1][1] + 1))
        cw = int(p["corridor_width"])
        self.cw = cw
        n_h = int(rng.integers(p["horizontal_corridors"][0], p["horizontal_corridors"][1] + 1))
        n_v = int(rng.integers(p["vertical_corridors"][0], p["vertical_corridors"][1] + 1))
        self.h_starts = corridor_starts(rng, n_h, self.height, cw, p["min_block"])
        self.v_starts = corridor_starts(rng, n_v, self.width, cw, p["min_block"])
        edges = [0] + [y for h in self.h_starts for y in (h, h + cw)] + [self.height]
        self.bands = [(edges[i], edges[i + 1]) for i in range(0, len(edges), 2)]
        self.space: dict[tuple[int, int], str] = {}
        self.rooms: list[dict] = []
        self.doors: list[tuple[tuple[int, int], tuple[int, int]]] = []
        self.halls: list[tuple[int, int, int, int]] = []  # x0, y0, x1, y1 (cells, exclusive ends)
        self.crossings: list[tuple[float, float]] = []
        self._corridors()
        self._rooms()

    def _corridors(self) -> None:
        cw, rng = self.cw, self.rng
        for h in self.h_starts:
            self.halls.append((0, h, self.width, h + cw))
        crossing = {v: [b for b in self.bands if rng.random() < 0.7] for v in self.v_starts}
        for band in self.bands[1:-1]:  # between two corridors: some vertical corridor joins them
            if self.v_starts and not any(band in c for c in crossing.values()):
                crossing[self.v_starts[int(rng.integers(len(self.v_starts)))]].append(band)
        for v in self.v_starts:
            crossed = crossing[v] or [self.bands[int(rng.integers(len(self.bands)))]]
            for ya, yb in sorted(crossed):
                self.halls.append((v, ya, v + cw, yb))
                for h in self.h_starts:
                    if h + cw == ya or h == yb:  # this piece meets that corridor: an intersection
                        self.crossings.append((v + (cw - 1) / 2, h + (cw - 1) / 2))
        for x0, y0, x1, y1 in self.halls:
            for i in range(x0, x1):
                for j in range(y0, y1):
                    self.space[(i, j)] = HALL

    def _rooms(self) -> None:
        p, rng = self.p, self.rng
        for ya, yb in self.bands:
            cuts = [0] + [x for v in self.v_starts for x in (v, v + self.cw) if self.space.get((v, ya)) == HALL] \
                + [self.width]
            for k in range(0, len(cuts), 2):
                xa, xb = cuts[k], cuts[k + 1]
                if xb - xa < 1:
                    continue
                below, above = ya > 0, yb < self.height
                depth = yb - ya
                rows = [(ya, ya + depth // 2), (ya + depth // 2, yb)] \
                    if below and above and depth >= p["split_depth"] else [(ya, yb)]
                for ra, rb in rows:
                    xa_room = xa
                    for w in room_widths(rng, xb - xa, *p["room_width"]):
                        self._room(xa_room, xa_room + w, ra, rb)
                        xa_room += w

    def _room(self, ca: int, cb: int, ra: int, rb: int) -> None:
        rid = f"room{len(self.rooms) + 1}"
        for i in range(ca, cb):
            for j in range(ra, rb):
                self.space[(i, j)] = rid
        doors = []
        for i in range(ca + 1, cb - 1):
            doors += [((i, ra), (i, ra - 1)), ((i, rb - 1), (i, rb))]
        for j in range(ra + 1, rb - 1):
            doors += [((ca, j), (ca - 1, j)), ((cb - 1, j), (cb, j))]
        doors = [d for d in doors if self.space.get(d[1]) == HALL]
        if not doors:
            for i in range(ca, cb):  # a room in a narrow corner: any side that meets a corridor
                doors += [d for d in (((i, ra), (i, ra - 1)), ((i, rb - 1), (i, rb))) if self.space.get(d[1]) == HALL]
        door = doors[int(self.rng.integers(len(doors)))] if doors else None
        if door:
            self.doors.append(door)
        self.rooms.append({"id": rid, "cells": (ca, ra, cb, rb), "door": door})

    # -- geometry for the world file
    def walls(self) -> list[list[list[float]]]:
        """Unit boundaries between different spaces (and the outside), merged into long segments."""
        door_pairs = {frozenset(d) for d in self.doors}
        horizontal, vertical = {}, {}
        for (i, j), s in self.space.items():
            for (di, dj) in SIDES:
                n = (i + di, j + dj)
                other = self.space.get(n)
                if other == s or frozenset(((i, j), n)) in door_pairs:
                    continue
                if other is not None and n < (i, j):
                    continue  # each inner boundary once
                if dj:
                    horizontal.setdefault(j + dj / 2, set()).add(i)
                else:
                    vertical.setdefault(i + di / 2, set()).add(j)
        segments = []
        for line, cells in horizontal.items():
            segments += [[[a - 0.5, line], [b + 0.5, line]] for a, b in _runs(cells)]
        for line, cells in vertical.items():
            segments += [[[line, a - 0.5], [line, b + 0.5]] for a, b in _runs(cells)]
        return sorted(segments)

    def wall_sides(self, cell) -> list[tuple[int, int]]:
        """Directions from `cell` in which a wall (not a door) bounds it."""
        door_pairs = {frozenset(d) for d in self.doors}
        s = self.space[cell]
        return [d for d in SIDES if self.space.get((cell[0] + d[0], cell[1] + d[1])) != s
                and frozenset((cell, (cell[0] + d[0], cell[1] + d[1]))) not in door_pairs]


def _runs(cells: set[int]) -> list[tuple[int, int]]:
    """Maximal runs of consecutive integers."""
    out, ordered = [], sorted(cells)
    start = prev = ordered[0]
    for c in ordered[1:]:
        if c != prev + 1:
            out.append((start, prev))
            start = c
        prev = c
    out.append((start, prev))
    return out


def _rect(x0, y0, x1, y1) -> list[list[float]]:
    return [[x0 - 0.5, y0 - 0.5], [x1 - 0.5, y0 - 0.5], [x1 - 0.5, y1 - 0.5], [x0 - 0.5, y1 - 0.5]]


def generate(seed: int = 0, sensor_range: Optional[float] = None, params: Optional[dict] = None) -> World:
    """A validated office-floor World, deterministic per seed."""
    p = params or load_config()["generators"]["office-floor"]
    rng = np.random.default_rng(seed)
    plan = FloorPlan(rng, p)
    labels = _room_labels(rng, len(plan.rooms), p["rooms"])
    regions = [{"id": r["id"], "label": lab, "polygon": _rect(*r["cells"])} for r, lab in zip(plan.rooms, labels)]
    regions += [{"id": f"hall{k + 1}", "label": "hallway", "polygon": _rect(*h)} for k, h in enumerate(plan.halls)]
    objects = _objects(rng, plan, labels, p)
    hall_cells = sorted(c for c, s in plan.space.items() if s == HALL)
    start = hall_cells[int(rng.integers(len(hall_cells)))]
    headings = [math.atan2(d[1], d[0]) for d in SIDES if plan.space.get((start[0] + d[0], start[1] + d[1])) == HALL]
    data = {
        "name": f"office-floor-s{seed}",
        "robot": {"x": float(start[0]), "y": float(start[1]), "theta": round(headings[int(rng.integers(len(headings)))], 6)},
        "sensor": {"range": float(sensor_range if sensor_range is not None else p["sensor_range"]),
                   "fov_deg": float(p["fov_deg"])},
        "walls": plan.walls(),
        "objects": objects,
        "regions": regions,
        "places": {"grid": 1.0},
    }
    return load_world(data)


def _room_labels(rng, count: int, kinds: dict) -> list[str]:
    labels = []
    for kind, (lo, hi) in kinds.items():
        labels += [kind] * int(rng.integers(lo, hi + 1))
    labels = labels[:count] + ["office"] * max(0, count - len(labels))
    order = rng.permutation(count)
    return [labels[k] for k in order]


def _objects(rng, plan: FloorPlan, labels: list[str], p: dict) -> list[dict]:
    """Doors, intersections, corridor landmarks along walls, windows, and furniture in rooms."""
    objects: list[dict] = []
    taken: list[tuple[float, float]] = []
    counts: dict[str, int] = {}

    def add(label, x, y):
        counts[label] = counts.get(label, 0) + 1
        objects.append({"id": f"{label.replace(' ', '_')}{counts[label]}", "label": label,
                        "x": round(float(x), 3), "y": round(float(y), 3)})
        taken.append((x, y))

    for a, b in plan.doors:
        add("door", (a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
    for x, y in plan.crossings:
        add("intersection", x, y)
    door_cells = {c for d in plan.doors for c in d}

    def along_wall(cells, outside_only=False):
        """A spot 0.3 m into a cell from one of its walls, away from doors and other objects."""
        order = rng.permutation(len(cells))
        for k in order:
            c = cells[k]
            if c in door_cells:
                continue
            sides = [d for d in plan.wall_sides(c) if not outside_only or (c[0] + d[0], c[1] + d[1]) not in plan.space]
            if not sides:
                continue
            d = sides[int(rng.integers(len(sides)))]
            spot = (c[0] + 0.3 * d[0], c[1] + 0.3 * d[1])
            if all(math.dist(spot, q) >= 1.0 for q in taken):
                return spot
        return None

    hall_cells = sorted(c for c, s in plan.space.items() if s == HALL)
    for label, (lo, hi) in p["corridor_objects"].items():
        for _ in range(int(rng.integers(lo, hi + 1))):
            spot = along_wall(hall_cells)
            if spot:
                add(label, *spot)
    for _ in range(int(rng.integers(p["windows"][0], p["windows"][1] + 1))):
        spot = along_wall(sorted(plan.space), outside_only=True)
        if spot:
            add("window", *spot)
    for room, label in zip(plan.rooms, labels):
        ca, ra, cb, rb = room["cells"]
        cells = [(i, j) for i in range(ca, cb) for j in range(ra, rb) if (i, j) not in door_cells]
        for item in p["furniture"].get(label, []):
            for k in rng.permutation(len(cells)):
                spot = (cells[k][0] + rng.uniform(-0.25, 0.25), cells[k][1] + rng.uniform(-0.25, 0.25))
                if all(math.dist(spot, q) >= 1.0 for q in taken):
                    add(item, *spot)
                    break
    return objects
