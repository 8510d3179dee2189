"""Directions with shortest-path demonstrations over a generated office floor (docs/contracts.md).

The thesis trains and tests its policy on corpora of multi-SDC directions through an
office floor, each with its ground-truth path (§4.5.1, Appendix A.1), and on directions
whose navigation landmark picks one of many doors ("go to the door after the water
fountain", §6.3, Appendix A.2). Each clause here is built from where the previous one
ended: its demonstration is the shortest place-graph path that satisfies it, its verb
agrees with the turn the path makes ("turn left to the sofa" starts with a left turn), and
its landmark is unambiguous from there (the nearest of its label by a clear margin, or
singled out by a navigation landmark). Landmark words vary as people's do
(couch/sofa/seats, copier/photocopier, fridge/refrigerator, trash/trashcan).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import networkx as nx
import numpy as np
import yaml

from ..config import load_config
from ..geometry import wrap_angle
from ..world import World

NOT_GOALS = {"door", "window"}  # reached through navigation landmarks or never a goal here
UNNAMED = {"door", "intersection", "window"}  # never used as a navigation landmark


@dataclass
class Clause:
    text: str
    route: list[str]          # places from where the clause starts to where it ends
    landmark: Optional[str]   # object or region id the clause refers to


def heading_of(world: World, a: str, b: str) -> float:
    (x0, y0), (x1, y1) = world.places.nodes[a], world.places.nodes[b]
    return math.atan2(y1 - y0, x1 - x0)


class Composer:
    """Builds directions one clause at a time from a (place, heading) state."""

    def __init__(self, world: World, rng, params: dict):
        self.world, self.rng, self.p = world, rng, params
        nodes = world.places.nodes
        self.graph = nx.Graph()
        self.graph.add_nodes_from(nodes)
        for a, b in world.places.edges:
            self.graph.add_edge(a, b, weight=math.dist(nodes[a], nodes[b]))
        self.at = {(round(x, 3), round(y, 3)): pid for pid, (x, y) in nodes.items()}
        self.place_of = {o.id: world.places.nearest(o.x, o.y) for o in world.objects}
        self.door_sides = {o.id: [pid for pid, q in nodes.items() if math.dist(q, (o.x, o.y)) < 0.6]
                           for o in world.objects if o.label == "door"}
        self.by_label: dict[str, list] = {}
        for o in world.objects:
            self.by_label.setdefault(o.label, []).append(o)
        self.region_places = {r.id: [pid for pid, (x, y) in nodes.items() if world.region_at(x, y) is r]
                              for r in world.regions}
        self.rooms_by_label: dict[str, list] = {}
        for r in world.regions:
            if r.label != "hallway" and self.region_places[r.id]:
                self.rooms_by_label.setdefault(r.label, []).append(r)

    # -- helpers
    def pick(self, options):
        return options[int(self.rng.integers(len(options)))]

    def word(self, label: str) -> str:
        return self.pick(self.p["synonyms"].get(label, [label]))

    def step(self, place: str, heading: float) -> Optional[str]:
        """The lattice neighbour one step along an axis heading, if the graph joins them."""
        x, y = self.world.places.nodes[place]
        n = self.at.get((round(x + round(math.cos(heading)), 3), round(y + round(math.sin(heading)), 3)))
        return n if n is not None and self.graph.has_edge(place, n) else None

    def turn_of(self, route: list[str], heading: float) -> Optional[str]:
        """straight / left / right / None: how the route's first two metres leave `heading`."""
        if len(route) < 2:
            return None
        ahead = route[min(2, len(route) - 1)]
        rel = math.degrees(wrap_angle(heading_of(self.world, route[0], ahead) - heading))
        if abs(rel) <= 30:
            return "straight"
        if 60 <= rel <= 120:
            return "left"
        if -120 <= rel <= -60:
            return "right"
        return None

    def clear_nearest(self, candidates, dist: dict, place_of) -> Optional[object]:
        """The candidate nearest by path, when the next one is `clear_ratio` times farther."""
        ranked = sorted((dist.get(place_of(c), math.inf), k) for k, c in enumerate(candidates))
        if not ranked or ranked[0][0] == math.inf:
            return None
        if len(ranked) > 1 and ranked[1][0] < self.p["clear_ratio"] * max(ranked[0][0], 1.0):
            return None
        return candidates[ranked[0][1]]

    def length_ok(self, route: list[str]) -> bool:
        lo, hi = self.p["route_length"]
        return lo <= nx.path_weight(self.graph, route, "weight") <= hi

    # -- clause builders: each returns a Clause or None when it does not fit here
    def to(self, place, heading, dist, paths) -> Optional[Clause]:
        labels = sorted(set(self.by_label) - NOT_GOALS)
        target = self.clear_nearest(self.by_label[self.pick(labels)], dist, lambda o: self.place_of[o.id])
        if target is None:
            return None
        route = paths[self.place_of[target.id]]
        if not self.length_ok(route):
            return None
        turn = self.turn_of(route, heading)
        verbs = self.p["verbs"]["to"] + (self.p["verbs"][turn] if turn else [])
        return Clause(f"{self.pick(verbs)} the {self.word(target.label)}", route, target.id)

    def past(self, place, heading, dist, paths) -> Optional[Clause]:
        labels = sorted(set(self.by_label) - NOT_GOALS - {"intersection"})
        target = self.clear_nearest(self.by_label[self.pick(labels)], dist, lambda o: self.place_of[o.id])
        if target is None:
            return None
        route = list(paths[self.place_of[target.id]])
        if len(route) < 3:
            return None
        onward = heading_of(self.world, route[-2], route[-1])
        if abs(math.cos(onward)) > 1e-6 and abs(math.sin(onward)) > 1e-6:
            return None  # arriving diagonally: "past" has no clear onward direction
        lo, hi = self.p["beyond"]
        for _ in range(int(self.rng.integers(lo, hi + 1))):
            n = self.step(route[-1], onward)
            if n is None or n in route:
                break
            route.append(n)
        if len(route) - len(paths[self.place_of[target.id]]) < lo or not self.length_ok(route):
            return None
        x, y = self.world.places.nodes[self.place_of[target.id]]
        obj = self.world.object(target.id)
        if math.dist((x, y), (obj.x, obj.y)) > self.p["pass_distance"]:
            return None
        verbs = [v for v in self.p["verbs"]["past"] if "straight" not in v or self.turn_of(route, heading) == "straight"]
        return Clause(f"{self.pick(verbs)} the {self.word(target.label)}", route, target.id)

    def turn(self, place, heading, dist, paths) -> Optional[Clause]:
        side = self.pick(["left", "right"])
        direction = heading + (math.pi / 2 if side == "left" else -math.pi / 2)
        lo, hi = self.p["turn_steps"]
        route = [place]
        for _ in range(int(self.rng.integers(lo, hi + 1))):
            n = self.step(route[-1], direction)
            if n is None:
                break
            route.append(n)
        if len(route) - 1 < lo:
            return None
        return Clause(f"turn {side}", route, None)

    def through(self, place, heading, dist, paths) -> Optional[Clause]:
        doors = [d for d in self.by_label.get("door", []) if len(self.door_sides[d.id]) == 2]
        near_side = {d.id: min(self.door_sides[d.id], key=lambda s: dist.get(s, math.inf)) for d in doors}
        door = self.clear_nearest(doors, dist, lambda d: near_side[d.id])
        phrase = "the door"
        if door is None:  # many doors about: name the one near a landmark (Appendix A.2)
            door, phrase = self._door_near_landmark(doors, dist, near_side)
            if door is None:
                return None
        near = near_side[door.id]
        far = next(s for s in self.door_sides[door.id] if s != near)
        route = paths[near] + [far]
        onward = self.step(far, heading_of(self.world, near, far))
        route += [onward] if onward else []
        if len(route) < 3 or not self.length_ok(route) or len(set(route)) != len(route):
            return None
        return Clause(f"{self.pick(self.p['verbs']['through'])} {phrase}", route, door.id)

    def _door_near_landmark(self, doors, dist, near_side):
        for door in self.rng.permutation(len(doors)):
            door = doors[int(door)]
            if dist.get(near_side[door.id], math.inf) == math.inf:
                continue
            for label, objs in sorted(self.by_label.items()):
                if label in UNNAMED or len(objs) != 1:
                    continue
                mark = objs[0]
                if math.dist((mark.x, mark.y), (door.x, door.y)) > self.p["near_radius"]:
                    continue
                nearest = min(doors, key=lambda d: math.dist((d.x, d.y), (mark.x, mark.y)))
                if nearest is door:
                    return door, f"the door near the {self.word(label)}"
        return None, ""

    def region(self, place, heading, dist, paths) -> Optional[Clause]:
        label = self.pick(sorted(self.rooms_by_label))
        region = self.clear_nearest(self.rooms_by_label[label], dist,
                                    lambda r: min(self.region_places[r.id], key=lambda q: dist.get(q, math.inf)))
        if region is None or self.world.region_at(*self.world.places.nodes[place]) is region:
            return None
        goal = min(self.region_places[region.id], key=lambda q: dist.get(q, math.inf))
        route = paths[goal]
        if not self.length_ok(route):
            return None
        return Clause(f"{self.pick(self.p['verbs']['region'])} the {self.word(label)}", route, region.id)

    def after(self, place, heading, dist, paths) -> Optional[Clause]:
        """"go to the door after the X": past a landmark to the first door beyond it (§6.3, Fig 6.3)."""
        marks = [objs[0] for label, objs in sorted(self.by_label.items()) if label not in UNNAMED and len(objs) == 1]
        if not marks:
            return None
        mark = self.pick(marks)
        first = paths.get(self.place_of[mark.id])
        if first is None or len(first) < 2:
            return None
        onward = heading_of(self.world, first[-2], first[-1])
        d2, p2 = nx.single_source_dijkstra(self.graph, first[-1], weight="weight")
        ahead = []
        for door in self.by_label.get("door", []):
            side = min(self.door_sides[door.id], key=lambda s: d2.get(s, math.inf))
            route = p2.get(side)
            if route and len(route) >= 2 and abs(math.degrees(wrap_angle(heading_of(self.world, route[0], route[1]) - onward))) <= 45 \
                    and not set(route[1:]) & set(first):
                ahead.append((d2[side], door.id, route))
        ahead.sort()
        if not ahead or (len(ahead) > 1 and ahead[1][0] < self.p["clear_ratio"] * max(ahead[0][0], 1.0)):
            return None
        route = first + ahead[0][2][1:]
        if not self.length_ok(route):
            return None
        verb = self.pick(self.p["verbs"]["to"])
        that = self.pick(["", "that is "])
        return Clause(f"{verb} the door {that}after the {self.word(mark.label)}", route, ahead[0][1])

    # -- directions
    def direction(self, ident: str) -> Optional[dict]:
        """One direction of 1-5 clauses from a random start, or None when this start does not work."""
        nodes = self.world.places.nodes
        start = self.pick(sorted(nodes))
        headings = [h for h in (0.0, math.pi / 2, math.pi, -math.pi / 2) if self.step(start, h)]
        if not headings:
            return None
        heading = self.pick(headings)
        count = int(self.rng.choice(np.arange(1, 6), p=self.p["sdcs"]))
        kinds = list(self.p["clause_weights"])
        weights = np.array([self.p["clause_weights"][k] for k in kinds], dtype=float)
        clauses, place, h = [], start, heading
        for _ in range(count):
            dist, paths = nx.single_source_dijkstra(self.graph, place, weight="weight")
            clause = None
            for _ in range(int(self.p["max_tries"])):
                kind = kinds[int(self.rng.choice(len(kinds), p=weights / weights.sum()))]
                clause = getattr(self, kind)(place, h, dist, paths)
                if clause and not (clause.landmark and clause.landmark in {c.landmark for c in clauses}):
                    break
                clause = None
            if clause is None:
                return None
            clauses.append(clause)
            place, h = clause.route[-1], heading_of(self.world, clause.route[-2], clause.route[-1])
        path, segments = [start], []
        for c in clauses:
            segments.append([len(path) - 1, len(path) - 1 + len(c.route) - 1])
            path += c.route[1:]
        x, y = nodes[start]
        return {"id": ident, "text": ", ".join(c.text for c in clauses) + ".",
                "start": {"x": x, "y": y, "theta": round(heading, 6)},
                "path": path, "segments": segments, "landmarks": [c.landmark for c in clauses]}


def compose(world: World, count: int, seed: int = 0, params: Optional[dict] = None) -> list[dict]:
    """`count` directions over `world`, deterministic per seed."""
    p = params or load_config()["generators"]["floor-directions"]
    composer = Composer(world, np.random.default_rng(seed), p)
    out: list[dict] = []
    for _ in range(count * int(p["max_tries"])):
        if len(out) == count:
            break
        d = composer.direction(f"{world.name}-d{len(out) + 1}")
        if d is not None and d["text"] not in {o["text"] for o in out}:
            out.append(d)
    if len(out) < count:
        raise ValueError(f"world {world.name!r}: composed only {len(out)} of {count} directions")
    return out


def write_corpus(world: World, world_file: str | Path, directions: list[dict], path: str | Path) -> None:
    """A corpus file (docs/contracts.md) naming its world relative to itself."""
    path = Path(path)
    world_ref = Path(world_file).resolve()
    try:
        world_ref = world_ref.relative_to(path.resolve().parent)
    except ValueError:
        pass
    with open(path, "w", encoding="utf-8") as f:
        yaml.safe_dump({"world": str(world_ref), "directions": directions}, f, sort_keys=False,
                       default_flow_style=None, width=120)
