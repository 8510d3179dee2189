"""Hallway networks: corridors whose floors, pictures and furniture are what directions name.

People who give route directions in buildings count intersections, say "at the end of the
hall", and use what a corridor looks like as its name ("the blue-tiled hall", "turn left at
the fish picture", "the chair at the T"): the navigation landmarks of thesis §6.3 are then
the hallways themselves. This generator builds such buildings from a seed:

- junctions on an irregular grid (line spacings drawn per row and column, some junctions
  left out); corridors join neighbouring junctions: a few long straight halls kept whole, a
  random spanning tree so everything connects, and extra corridors making loops. What is
  left gives dead ends, corners, T-junctions and four-way intersections;
- a *segment* is the corridor between two consecutive decision points (intersection,
  corner, dead end); every segment is one region labelled by its floor, colour + material
  (`blue tile floor`, `brick floor`, `grass carpet`, ...); a straight hall keeps its floor
  across an intersection unless it changes there. Intersection squares are regions
  labelled `intersection`, corner squares `corner`;
- objects: pictures on corridor walls (`fish picture`, `eiffel tower picture`, ...; also on
  the wall that closes a dead end or a T), furniture at some intersections, corners and dead
  ends (`chair`, `sofa`, `easel`, ...), doors along the corridor walls (`door`);
- places: one at every junction and evenly along every corridor's centre line, about
  `place_spacing` apart; walls run along both sides of every corridor, so they block sight.

Place ids: `p{i}_{j}` is the junction of grid column i and row j; `p{i}_{j}e{k}` and
`p{i}_{j}n{k}` the k-th place along the corridor leaving it east and north.
"""

from __future__ import annotations

import math
from typing import Optional

import networkx as nx
import numpy as np

from ..config import load_config
from ..world import World, load_world

EAST, NORTH, WEST, SOUTH = (1, 0), (0, 1), (-1, 0), (0, -1)
AXES = (EAST, NORTH, WEST, SOUTH)
INTERSECTION, CORNER = "intersection", "corner"
WALL_OBJECT_INSET = 0.15   # m from the wall a picture or door is placed (objects may not sit in walls)
FURNITURE_OFFSET = 0.55    # m from a junction's centre, off the robot's lanes


def place_id(node: tuple[int, int], axis: Optional[tuple[int, int]] = None, k: int = 0) -> str:
    base = f"p{node[0]}_{node[1]}"
    return base if axis is None else f"{base}{'e' if axis == EAST else 'n'}{k}"


class Network:
    """The corridor graph over grid junctions, with metric line positions."""

    def __init__(self, rng, p: dict):
        self.rng, self.p = rng, p
        cols = int(rng.integers(p["grid"][0][0], p["grid"][0][1] + 1))
        rows = int(rng.integers(p["grid"][1][0], p["grid"][1][1] + 1))
        lo, hi = p["spacing"]
        self.xs = np.concatenate([[0], np.cumsum(rng.integers(lo, hi + 1, cols - 1))]).astype(float)
        self.ys = np.concatenate([[0], np.cumsum(rng.integers(lo, hi + 1, rows - 1))]).astype(float)
        grid = nx.grid_2d_graph(cols, rows)
        self._drop_junctions(grid)
        self.graph = self._corridors(grid, cols, rows)

    def _drop_junctions(self, grid: nx.Graph) -> None:
        """Leave out some junctions (irregular outlines), never disconnecting the grid."""
        for node in [tuple(n) for n in self.rng.permutation(sorted(grid.nodes))]:
            if grid.number_of_nodes() <= 4 or self.rng.random() >= self.p["drop_junctions"]:
                continue
            trial = grid.copy()
            trial.remove_node(node)
            if nx.is_connected(trial):
                grid.remove_node(node)

    def _corridors(self, grid: nx.Graph, cols: int, rows: int) -> nx.Graph:
        """Main straight halls, a random spanning tree joining everything, and extra corridors."""
        lo, hi = self.p["main_halls"]
        lines = [("row", j) for j in range(rows)] + [("col", i) for i in range(cols)]
        mains = {lines[k] for k in self.rng.permutation(len(lines))[:int(self.rng.integers(lo, hi + 1))]}
        for a, b in sorted(grid.edges):
            line = ("row", a[1]) if a[1] == b[1] else ("col", a[0])
            grid.edges[a, b]["weight"] = 0.0 if line in mains else float(self.rng.random()) + 1.0
        tree = nx.minimum_spanning_tree(grid, weight="weight")
        net = nx.Graph()
        net.add_nodes_from(grid.nodes)
        net.add_edges_from(tree.edges)
        for a, b in sorted(grid.edges):
            if not net.has_edge(a, b) and self.rng.random() < self.p["extra_corridors"]:
                net.add_edge(a, b)
        return net

    def position(self, node) -> tuple[float, float]:
        return float(self.xs[node[0]]), float(self.ys[node[1]])

    def open_sides(self, node) -> list[tuple[int, int]]:
        return [d for d in AXES if self.graph.has_edge(node, (node[0] + d[0], node[1] + d[1]))]

    def kind(self, node) -> str:
        """dead end | straight | corner | intersection."""
        sides = self.open_sides(node)
        if len(sides) == 1:
            return "dead end"
        if len(sides) == 2:
            return "straight" if sides[0][0] == -sides[1][0] and sides[0][1] == -sides[1][1] else CORNER
        return INTERSECTION

    def segments(self) -> list[list[tuple[int, int]]]:
        """Chains of junctions between decision points (every node but straight pass-throughs)."""
        seen, out = set(), []
        for start in sorted(self.graph.nodes):
            if self.kind(start) == "straight":
                continue
            for d in self.open_sides(start):
                chain = [start, (start[0] + d[0], start[1] + d[1])]
                while self.kind(chain[-1]) == "straight":
                    chain.append((chain[-1][0] + d[0], chain[-1][1] + d[1]))
                key = frozenset(frozenset(e) for e in zip(chain, chain[1:]))
                if key not in seen:
                    seen.add(key)
                    out.append(chain)
        return out


def generate(seed: int = 0, sensor_range: Optional[float] = None, params: Optional[dict] = None) -> World:
    """A validated hallways World, deterministic per seed."""
    p = params or load_config()["generators"]["hallways"]
    rng = np.random.default_rng(seed)
    net = Network(rng, p)
    half = float(p["corridor_width"]) / 2
    segments = net.segments()
    floors = _floors(rng, net, segments, list(p["floors"]), float(p["floor_change"]))
    regions = [_segment_region(net, chain, floors[k], half, f"hall{k + 1}") for k, chain in enumerate(segments)]
    squares = [n for n in sorted(net.graph.nodes) if net.kind(n) in (INTERSECTION, CORNER)]
    regions += [{"id": f"{net.kind(n)}{k + 1}", "label": net.kind(n), "polygon": _square(net.position(n), half)}
                for k, n in enumerate(squares)]
    nodes, edges = _places(net, float(p["place_spacing"]))
    start = sorted(nodes)[int(rng.integers(len(nodes)))]
    headings = [math.atan2(b[1] - a[1], b[0] - a[0]) for a, b in
                ((nodes[start], nodes[n]) for e in edges if start in e for n in e if n != start)]
    data = {
        "name": f"hallways-s{seed}",
        "robot": {"x": nodes[start][0], "y": nodes[start][1],
                  "theta": round(headings[int(rng.integers(len(headings)))], 6)},
        "sensor": {"range": float(sensor_range if sensor_range is not None else p["sensor_range"]),
                   "fov_deg": float(p["fov_deg"])},
        "walls": _walls(net, half),
        "objects": _objects(rng, net, half, p),
        "regions": regions,
        "places": {"nodes": {k: list(v) for k, v in nodes.items()}, "edges": [list(e) for e in edges]},
    }
    return load_world(data)


def _floors(rng, net: Network, segments: list, labels: list[str], change: float) -> list[str]:
    """A floor per segment: a straight hall (or one turning a corner) keeps its floor with
    probability 1 - `change`; a new floor differs from the other segments at both ends."""
    floors: list[Optional[str]] = [None] * len(segments)
    at: dict = {}
    for k, chain in enumerate(segments):
        for end, nxt in ((chain[0], chain[1]), (chain[-1], chain[-2])):
            at.setdefault(end, []).append((k, (nxt[0] - end[0], nxt[1] - end[1])))
    order = [int(k) for k in rng.permutation(len(segments))]
    for k in order:
        chain = segments[k]
        inherited = []
        for end, nxt in ((chain[0], chain[1]), (chain[-1], chain[-2])):
            d = (nxt[0] - end[0], nxt[1] - end[1])
            for other, od in at[end]:
                continues = od == (-d[0], -d[1]) or net.kind(end) == CORNER
                if other != k and continues and floors[other] is not None:
                    inherited.append(floors[other])
        if inherited and rng.random() >= change:
            floors[k] = inherited[0]
            continue
        near = {floors[o] for end in (chain[0], chain[-1]) for o, _ in at[end]}
        choices = [f for f in labels if f not in near] or labels
        floors[k] = choices[int(rng.integers(len(choices)))]
    return floors


def _square(centre, half) -> list[list[float]]:
    x, y = centre
    return [[x - half, y - half], [x + half, y - half], [x + half, y + half], [x - half, y + half]]


def _segment_region(net: Network, chain: list, label: str, half: float, ident: str) -> dict:
    """The rectangle between the squares of the decision points a segment joins; it runs to
    the far wall of a dead end."""
    (x0, y0), (x1, y1) = net.position(chain[0]), net.position(chain[-1])
    horizontal = y0 == y1
    lo_node, hi_node = (chain[0], chain[-1]) if (x0, y0) < (x1, y1) else (chain[-1], chain[0])
    (lx, ly), (hx, hy) = net.position(lo_node), net.position(hi_node)
    lo = -half if net.kind(lo_node) == "dead end" else half
    hi = half if net.kind(hi_node) == "dead end" else -half
    if horizontal:
        poly = [[lx + lo, ly - half], [hx + hi, ly - half], [hx + hi, ly + half], [lx + lo, ly + half]]
    else:
        poly = [[lx - half, ly + lo], [lx + half, ly + lo], [lx + half, hy + hi], [lx - half, hy + hi]]
    return {"id": ident, "label": label, "polygon": poly}


def _walls(net: Network, half: float) -> list[list[list[float]]]:
    """Both sides of every corridor and the closed sides of every junction square, merged
    into maximal straight runs."""
    horizontal: dict[float, list] = {}
    vertical: dict[float, list] = {}
    for node in net.graph.nodes:
        x, y = net.position(node)
        open_ = net.open_sides(node)
        for d in AXES:
            if d in open_:
                continue
            if d[1]:
                horizontal.setdefault(y + d[1] * half, []).append((x - half, x + half))
            else:
                vertical.setdefault(x + d[0] * half, []).append((y - half, y + half))
    for a, b in net.graph.edges:
        (xa, ya), (xb, yb) = sorted((net.position(a), net.position(b)))
        if ya == yb:
            for side in (-half, half):
                horizontal.setdefault(ya + side, []).append((xa + half, xb - half))
        else:
            for side in (-half, half):
                vertical.setdefault(xa + side, []).append((ya + half, yb - half))
    walls = []
    for line, spans in sorted(horizontal.items()):
        walls += [[[a, line], [b, line]] for a, b in _merged(spans)]
    for line, spans in sorted(vertical.items()):
        walls += [[[line, a], [line, b]] for a, b in _merged(spans)]
    return walls


def _merged(spans: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Touching or overlapping intervals joined."""
    out: list[list[float]] = []
    for a, b in sorted(spans):
        if out and a <= out[-1][1] + 1e-9:
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return [(a, b) for a, b in out]


def _places(net: Network, spacing: float) -> tuple[dict, list]:
    """A place at every junction and along every corridor about `spacing` apart."""
    nodes = {place_id(n): net.position(n) for n in sorted(net.graph.nodes)}
    edges = []
    for a, b in sorted(tuple(sorted(e)) for e in net.graph.edges):
        axis = EAST if a[1] == b[1] else NORTH
        (xa, ya), (xb, yb) = net.position(a), net.position(b)
        steps = max(1, round(math.dist((xa, ya), (xb, yb)) / spacing))
        chain = [place_id(a)]
        for k in range(1, steps):
            pid = place_id(a, axis, k)
            nodes[pid] = (round(xa + (xb - xa) * k / steps, 3), round(ya + (yb - ya) * k / steps, 3))
            chain.append(pid)
        chain.append(place_id(b))
        edges += [[u, v] for u, v in zip(chain, chain[1:])]
    return nodes, edges


def _objects(rng, net: Network, half: float, p: dict) -> list[dict]:
    """Furniture at junctions, pictures and doors along the corridor walls."""
    objects: list[dict] = []
    counts: dict[str, int] = {}

    def add(label, x, y):
        counts[label] = counts.get(label, 0) + 1
        objects.append({"id": f"{label.replace(' ', '_')}{counts[label]}", "label": label,
                        "x": round(float(x), 3), "y": round(float(y), 3)})

    furniture, pictures = list(p["furniture"]), [f"{s} picture" for s in p["pictures"]]
    inset = half - WALL_OBJECT_INSET
    for node in sorted(net.graph.nodes):
        kind, (x, y), open_ = net.kind(node), net.position(node), net.open_sides(node)
        closed = [d for d in AXES if d not in open_]
        if kind != "straight" and rng.random() < p["furnished_junctions"]:
            if kind == "dead end":
                d = closed[int(rng.integers(len(closed)))]
                off = (d[0] * FURNITURE_OFFSET, d[1] * FURNITURE_OFFSET)
            else:
                off = (FURNITURE_OFFSET * (1 if rng.random() < 0.5 else -1),
                       FURNITURE_OFFSET * (1 if rng.random() < 0.5 else -1))
            add(furniture[int(rng.integers(len(furniture)))], x + off[0], y + off[1])
        if kind in ("dead end", INTERSECTION) and closed and rng.random() < p["end_pictures"]:
            d = closed[int(rng.integers(len(closed)))]  # the wall that faces someone arriving
            add(pictures[int(rng.integers(len(pictures)))], x + d[0] * inset, y + d[1] * inset)
    lo_doors, hi_doors = p["doors"]
    for a, b in sorted(tuple(sorted(e)) for e in net.graph.edges):
        (xa, ya), (xb, yb) = net.position(a), net.position(b)
        length = math.dist((xa, ya), (xb, yb)) - 2 * half
        taken: list[float] = []
        wanted = ["door"] * int(rng.integers(lo_doors, hi_doors + 1))
        if rng.random() < p["corridor_pictures"]:
            wanted.append(pictures[int(rng.integers(len(pictures)))])
        for label in wanted:
            for _ in range(20):
                t = float(rng.uniform(0.5, length - 0.5)) if length > 1.0 else length / 2
                if all(abs(t - s) >= 1.0 for s in taken):
                    break
            else:
                continue
            taken.append(t)
            side = inset if rng.random() < 0.5 else -inset
            if ya == yb:
                add(label, xa + half + t, ya + side)
            else:
                add(label, xa + side, ya + half + t)
    return objects
