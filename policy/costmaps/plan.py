"""Planning a constrained clause in a world the robot has not seen (thesis §8.1, Fig. 8.7).

The goal and the constraint landmarks come from the mapper's distribution: every particle
grounds them to its own nodes (observed or hypothesized from the direction), so a barrel
"behind the building" that nobody has seen is a weighted set of hypotheses, not one guess.
Per distinct hypothesis the clause's cost map (Σ terms of w_σᵀφ) is computed on the robot's
estimate of the world (known places are free; near a visited place but with no place, blocked;
the rest unknown and planned through optimistically); the expected cost map is their weighted
sum. The destination is the hypothesis with the least expected cost of going there first and
then on to wherever the goal turns out to be. The robot executes the plan's first metres over
known places and replans after the move's observations; once the goal it heads for is
observed, that plan is the one it keeps (it commits), and it stops beside it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np
from matplotlib.path import Path as MplPath
from scipy import ndimage
from scipy.spatial import cKDTree

from bridge.messages import Action, CostMap, MapDistribution, MapNode, Particle, SDC

from ..actions import PlaceGraph
from .features import Grid, Point, Scene, cell_features, settings
from .goals import DIRECTIONS, beyond_point, goal_cells, relation_goal
from .learning import combined_cost
from .model import BASE, CostModel, terms_of
from .planner import trees

GOAL_KEY_M = 0.5   # hypotheses whose goal and landmarks agree to this are one hypothesis
PROGRESS_M = 0.5      # coming this much nearer a hypothesis is progress ...
STALLS = 3            # ... and this many decisions without any give it up as searched
SEARCH_EDGE_M = 2.0   # a frontier place this near unseen space is on the edge of what is known
OUTWARD = 0.5         # exploring, a metre farther from the clause's start is worth this much nearer


@dataclass
class Hypothesis:
    """One reading of the clause in some particles: where it ends, what its terms refer to."""

    weight: float
    goal: Point
    observed: bool
    landmarks: dict[str, Optional[Point]]       # term → its grounded landmark
    scene_landmarks: dict[str, list[Point]]


@dataclass
class ClauseState:
    """What a clause's planning keeps between decisions; `start` (map frame) is where the robot
    stood at the clause's first decision: "left of X" is relative to the line from it to the goal."""

    start: Optional[Point] = None
    plans: int = 0
    replans: int = 0            # decisions whose destination moved by more than a cell
    committed: bool = False
    last_goal: Optional[Point] = None
    searched: list[Point] = field(default_factory=list)  # hypotheses reached and found empty
    approach: dict = field(default_factory=dict)   # hypothesis → (nearest the robot came, decisions since)
    costmap: Optional[CostMap] = None
    frames: list[CostMap] = field(default_factory=list)   # every decision's cost map (Fig. 8.7)


def _same_label(a: str, b: str) -> bool:
    a, b = a.lower().strip(), b.lower().strip()
    return a == b or a.rstrip("s") == b.rstrip("s")


def _ground_node(particle: Particle, figure_label: str, relation: Optional[str], ground_label: Optional[str],
                 start: Point, searched: list[Point], gap: "Gaps") -> Optional[MapNode]:
    """The particle's node for "the <figure> <relation> the <ground>": an observed figure that fits
    the relation to an observed ground, else an observed figure that may hide its ground from view
    (`_hiding`), else the hypothesis the mapper linked to a ground by it, else the best-fitting
    figure; hypotheses already searched in vain are left out."""
    p = settings("planner")
    figures = [n for n in particle.nodes if _same_label(n.label, figure_label) and
               (n.status == "observed" or all(math.dist(n.mean, q) > p["searched_radius"] for q in searched))]
    if not figures:
        return None
    if not (relation and ground_label):
        return min(figures, key=lambda n: (n.status != "observed", math.dist(n.mean, start)))
    grounds = [n for n in particle.nodes if _same_label(n.label, ground_label)]

    def misfit(f: MapNode, pool) -> float:
        return min((gap(f, g) if relation not in DIRECTIONS else _misfit(f.mean, g.mean, relation, start)
                    for g in pool), default=math.inf)

    seen_grounds = [g for g in grounds if g.status == "observed"]
    fitting = [f for f in figures if f.status == "observed" and misfit(f, seen_grounds) <= p["fit"]]
    if fitting:
        return min(fitting, key=lambda f: misfit(f, seen_grounds))
    hiding = _hiding(figures, grounds, relation, gap, start)
    if hiding is not None:
        return hiding
    # an observed figure that fits no observed ground is not the one meant, whatever it was linked to
    open_figures = [f for f in figures if f.status != "observed" or not seen_grounds]
    by_id = {n.id: n for n in particle.nodes}
    linked = [by_id[f] for f, g, r in particle.edges if f in by_id and g in by_id and by_id[f] in open_figures
              and _same_label(by_id[g].label, ground_label) and r == relation]
    if linked:
        return linked[0]
    hypothesized = [f for f in open_figures if f.status != "observed"]
    return min(hypothesized, key=lambda f: misfit(f, grounds)) if grounds and hypothesized else None


class Gaps:
    """Metres between two landmarks' bodies on the robot's estimate: "the building near the barrel"
    is near its walls, not its centre. A landmark of a class in `bodies` has for body the blocked
    region nearest its position within `body_radius` (a building's walls, a car's footprint); any
    other is a point."""

    def __init__(self, scene: Scene):
        self.scene = scene
        self.labels, _ = ndimage.label(scene.blocked)
        d, nearest = ndimage.distance_transform_edt(~scene.blocked, return_indices=True)
        self.distance, self.nearest = d * scene.grid.cell, nearest
        self.cells: dict[int, np.ndarray] = {}

    def body(self, node: MapNode) -> int:
        """The label of the node's body, 0 for none."""
        p = settings("planner")
        r, c = self.scene.grid.index(node.mean)
        if not any(_same_label(node.label, b) for b in p["bodies"]) or self.distance[r, c] > p["body_radius"]:
            return 0
        return int(self.labels[self.nearest[0, r, c], self.nearest[1, r, c]])

    def to_body(self, point: Point, label: int) -> float:
        if label not in self.cells:
            self.cells[label] = self.scene.grid.point(np.flatnonzero(self.labels.ravel() == label))
        return float(np.linalg.norm(self.cells[label] - np.asarray(point), axis=1).min())

    def __call__(self, figure: MapNode, ground: MapNode) -> float:
        body = self.body(figure)
        if body:
            return self.to_body(ground.mean, body)
        body = self.body(ground)
        return self.to_body(figure.mean, body) if body else math.dist(figure.mean, ground.mean)


def _hiding(figures: list[MapNode], grounds: list[MapNode], relation: str, gap: "Gaps",
            start: Point) -> Optional[MapNode]:
    """For "the <figure> near the <ground>" when no seen pair fits: a seen figure that blocks sight
    (a building's walls) may hide its ground behind it, so the seen one nearest where the mapper
    believes the ground is (its unseen hypotheses), else the one nearest the start; None for a
    directional relation or a figure that hides nothing."""
    occluders = settings("planner")["occluders"]
    seen = [f for f in figures if f.status == "observed" and any(_same_label(f.label, c) for c in occluders)]
    unseen = [g for g in grounds if g.status != "observed"]
    if relation in DIRECTIONS or not seen:
        return None
    if not unseen:
        return min(seen, key=lambda f: math.dist(f.mean, start))
    return min(seen, key=lambda f: min(gap(f, g) for g in unseen))


def _misfit(figure: Point, ground: Point, relation: str, start: Point) -> float:
    """How badly `figure` fits "<relation> the ground" as seen from `start` (metres-like)."""
    ray = np.subtract(ground, start)
    ray = ray / max(float(np.hypot(*ray)), 1e-9)
    rel = np.subtract(figure, ground)
    along, lateral = float(rel @ ray), float(ray[0] * rel[1] - ray[1] * rel[0])
    if relation == "behind":
        return abs(lateral) + max(0.0, -along) * 3
    if relation in ("left of", "right of"):
        sign = 1.0 if relation == "left of" else -1.0
        return abs(along) + max(0.0, -sign * lateral) * 3
    return float(np.hypot(*rel))


def _nearest_to_route(particle: Particle, label: str, start: Point, goal: Point) -> Optional[Point]:
    """The particle's node of `label` nearest the straight route from start to goal."""
    nodes = [n for n in particle.nodes if _same_label(n.label, label)]
    if not nodes:
        return None
    a, b = np.asarray(start), np.asarray(goal)
    ab = b - a
    t = lambda p: np.clip(((np.asarray(p) - a) @ ab) / max(float(ab @ ab), 1e-9), 0.0, 1.0)
    return tuple(min((n.mean for n in nodes), key=lambda p: float(np.hypot(*(a + t(p) * ab - np.asarray(p))))))


def known_free(distribution: MapDistribution, grid: Grid) -> np.ndarray:
    """(ny, nx) bool: cells on the known place graph: within `edge_radius` of a known place or of an
    edge between two (edges keep clear of walls and footprints, so a car between places stays out)."""
    places = distribution.places
    xy = {n.id: (n.x, n.y) for n in places.nodes}
    segments = [(xy[a], xy[b]) for a, b in places.edges if a in xy and b in xy]
    samples = [np.asarray(list(xy.values()), dtype=float).reshape(-1, 2)]
    if segments:
        ends = np.asarray(segments, dtype=float)                    # (E, 2, 2)
        t = np.linspace(0.0, 1.0, 9)[None, :, None]
        samples.append((ends[:, :1] + t * (ends[:, 1:] - ends[:, :1])).reshape(-1, 2))
    on = np.zeros((grid.ny, grid.nx), dtype=bool)
    rc = grid.index(np.vstack(samples))
    on[rc[:, 0], rc[:, 1]] = True
    return ndimage.distance_transform_edt(~on) * grid.cell <= settings("planner")["edge_radius"]


def estimate_scene(distribution: MapDistribution, points: np.ndarray) -> Scene:
    """The world as the robot knows it, on a grid covering its places and every hypothesis; an
    observed landmark of a `solid` class blocks the cells around it even before the places
    around it show its footprint (a plan through a car's centre keeps to neither of its sides)."""
    g, p = settings("grid"), settings("planner")
    terrains = settings("features")["terrains"]
    nodes = distribution.places.nodes
    xy = np.array([[n.x, n.y] for n in nodes], dtype=float).reshape(-1, 2)
    visited = np.array([[n.x, n.y] for n in nodes if not n.frontier], dtype=float).reshape(-1, 2)
    grid = Grid.covering(np.vstack([xy, points]), g["cell"], g["margin"])
    centres = grid.centres().reshape(-1, 2)
    d_visit = cKDTree(visited).query(centres)[0] if len(visited) else np.full(len(centres), np.inf)
    free = known_free(distribution, grid).ravel()
    blocked = ~free & (d_visit <= p["seen_radius"])
    terrain = np.full(len(centres), -1)
    for node in (distribution.particles[0].nodes if distribution.particles else []):
        if node.kind == "region" and node.extent and len(node.extent) >= 3 and node.label in terrains:
            terrain[MplPath(node.extent).contains_points(centres)] = terrains.index(node.label)
        if node.status == "observed" and node.label in p["solid"]:     # a car seen before its sides are
            blocked |= np.linalg.norm(centres - node.mean, axis=1) <= p["solid_radius"]
    shape = (grid.ny, grid.nx)
    return Scene(grid, blocked.reshape(shape), (~free & ~blocked).reshape(shape), terrain.reshape(shape), {})


def unseen_extent(label: Optional[str]) -> float:
    """How far a landmark's body reaches where the robot has not seen it: half a building
    (`body_radius`) for a class that hides what is behind it (`occluders`), else nothing."""
    p = settings("planner")
    return float(p["body_radius"]) if label and any(_same_label(label, c) for c in p["occluders"]) else 0.0


def _predictions(particle: Particle, sdc: SDC, scene: Scene, start: Point, searched) -> list[Point]:
    """Where "the <figure> <relation> the <ground>" would be, from each of the particle's grounds,
    leaving out places already searched."""
    if not (sdc.nav_relation and sdc.nav_landmark):
        return []
    gap = settings("planner")["beside_gap"]
    radius = settings("planner")["searched_radius"]
    extent = unseen_extent(sdc.nav_landmark)
    out = []
    for g in particle.nodes:
        if _same_label(g.label, sdc.nav_landmark):
            point = (beyond_point(scene, start, g.mean, sdc.nav_relation, gap, extent)
                     if sdc.nav_relation in DIRECTIONS else tuple(g.mean))
            if all(math.dist(point, q) > radius for q in searched):
                out.append(point)
    return out


def hypotheses(sdc: SDC, distribution: MapDistribution, scene: Scene, start: Point,
               searched: list[Point] = ()) -> list[Hypothesis]:
    """The clause's distinct readings over the particles, heaviest first, weights summing to 1."""
    p = settings("planner")
    classes = settings("features")["landmark_classes"]
    terms = terms_of(sdc)
    merged: dict[tuple, Hypothesis] = {}
    gap = Gaps(scene)
    for particle in distribution.particles:
        if particle.weight <= 0 or not sdc.landmark:
            continue
        node = _ground_node(particle, sdc.landmark, sdc.nav_relation, sdc.nav_landmark, start, list(searched), gap)
        # a figure hypothesized "behind the building" is placed past the building's unseen depth
        # by the planner's own prediction, not where the mapper sampled it (often inside the walls)
        past_unseen = sdc.nav_relation in DIRECTIONS and unseen_extent(sdc.nav_landmark) > 0
        predicted = (_predictions(particle, sdc, scene, start, searched)
                     if node is None or (node.status != "observed" and past_unseen) else [])
        if predicted or node is None:   # thesis Fig. 8.5: where the figure would be from each ground
            readings = [(particle.weight / len(predicted), point, False) for point in predicted]
        else:
            readings = [(particle.weight, node.mean, node.status == "observed")]
        seen = {c: [tuple(n.mean) for n in particle.nodes if n.kind == "object" and _same_label(n.label, c)]
                for c in classes}
        for weight, where, observed in readings:
            goal = relation_goal(scene, start, where, sdc.relation, p["beside_gap"], unseen_extent(sdc.landmark))
            landmarks = {t: (None if lm is None else _nearest_to_route(particle, lm, start, goal)) for t, lm in terms}
            key = (round(goal[0] / GOAL_KEY_M), round(goal[1] / GOAL_KEY_M),
                   *(None if v is None else (round(v[0] / GOAL_KEY_M), round(v[1] / GOAL_KEY_M))
                     for v in landmarks.values()))
            if key in merged:
                merged[key].weight += weight
            else:
                merged[key] = Hypothesis(weight, goal, observed, landmarks, seen)
    out = sorted(merged.values(), key=lambda h: -h.weight)[:int(p["particles"])]
    total = sum(h.weight for h in out)
    for h in out:
        h.weight /= total
    return out


def frontier_hypotheses(distribution: MapDistribution, scene: Scene, searched, start: Point) -> list[Hypothesis]:
    """When no particle can say where the goal is: frontier places on the edge of what is known
    (with unseen cells within `SEARCH_EDGE_M` of them) not yet searched, equally likely; the
    nearest first, a place farther from the clause's start counting as nearer by `OUTWARD` of
    that. Every seen place the robot has not stood on is a frontier place; only those on the
    edge show anything new when reached, and the robot explores outwards into the town until it
    sees what the clause names, not back over the ground behind its start."""
    p = settings("planner")
    robot = (distribution.robot.x, distribution.robot.y)
    open_ = [(n.x, n.y) for n in distribution.places.nodes
             if n.frontier and all(math.dist((n.x, n.y), q) > p["searched_radius"] for q in searched)]
    if not open_:
        return []
    near_unknown = ndimage.distance_transform_edt(~scene.unknown) * scene.grid.cell <= SEARCH_EDGE_M
    rc = scene.grid.index(open_)
    edge = [q for q, (r, c) in zip(open_, rc) if near_unknown[r, c]] or open_
    points = sorted(edge, key=lambda q: math.dist(q, robot) - OUTWARD * math.dist(q, start))[:int(p["particles"])]
    return [Hypothesis(1.0 / len(points), q, False, {BASE: None}, {}) for q in points]


def expected_cost(model: CostModel, scene: Scene, start: Point, hyps: list[Hypothesis]) -> np.ndarray:
    """Σ_k w_k · (Σ_σ w_σᵀφ_σ under hypothesis k), plus the price of unknown space."""
    p = settings("planner")
    total = np.zeros(scene.blocked.shape)
    for h in hyps:
        s = Scene(scene.grid, scene.blocked, scene.unknown, scene.terrain, h.scene_landmarks)
        phi = {t: cell_features(s, start, h.goal, lm) for t, lm in h.landmarks.items()}
        total += h.weight * combined_cost(model.weights, phi, p["min_cost"])
    return total + p["unknown_cost"] * scene.unknown


def choose(cost: np.ndarray, scene: Scene, robot: Point, hyps: list[Hypothesis],
           previous: Optional[Point] = None) -> tuple[int, list[int]]:
    """The hypothesis to head for and the cell path there: least cost of reaching it first and
    then the goal wherever it is (the other hypotheses, weighted). The destination of the last
    plan keeps a `keep` discount, so resampled particles of equal weight do not make it dither."""
    keep = settings("planner")["keep"]
    g = scene.grid
    radius = settings("planner")["goal_radius"]
    ends = [goal_cells(scene, h.goal, radius, h.observed) for h in hyps]
    anchors = [int(e[np.argmin(np.linalg.norm(g.point(e) - h.goal, axis=1))]) if e.size else -1
               for e, h in zip(ends, hyps)]
    blocked = scene.blocked.copy()
    source = int(g.flat(robot))
    blocked.ravel()[source] = False
    sources = [source] + [a for a in anchors if a >= 0]
    forest = trees(cost, blocked, g.cell, sources)
    from_robot, from_goal = forest[0], dict(zip([a for a in anchors if a >= 0], forest[1:]))
    best, best_cost, best_cell = 0, math.inf, -1
    for k, (e, a) in enumerate(zip(ends, anchors)):
        if a < 0 or not np.isfinite(from_robot.dist[e]).any():
            continue
        cell = int(e[np.argmin(from_robot.dist[e])])
        onward = sum(h.weight * from_goal[anchors[j]].dist[cell] for j, h in enumerate(hyps)
                     if anchors[j] >= 0 and j != k)
        total = from_robot.dist[cell] + onward
        if previous is not None and math.dist(previous, hyps[k].goal) <= radius:
            total *= 1.0 - keep
        if total < best_cost:
            best, best_cost, best_cell = k, total, cell
    return best, (from_robot.path_to(best_cell) if best_cell >= 0 else [])


DETOUR = 1.5   # a route over places may be this much longer than the plan it follows, plus a lattice step


def place_path(cells: list[int], scene: Scene, distribution: MapDistribution, step_length: float) -> list[str]:
    """The plan's first `step_length` metres as known places (the robot moves on places only):
    the farthest place the plan passes over before it leaves the known place graph, reached along
    the place graph. Going over the graph, not from each cell's nearest place to the next, keeps
    the robot moving where odometry drift has put neighbouring places out of step with the grid."""
    places = distribution.places
    graph = PlaceGraph(places)
    tree = cKDTree(graph.xy)
    pts = scene.grid.point(cells)
    radius = settings("planner")["edge_radius"] * 2
    dist, _ = graph.tree(places.visited)
    spacing = float(np.median(graph.matrix.data)) if graph.matrix.nnz else 0.0
    target, travelled = places.visited, 0.0
    for a, b in zip(pts[:-1], pts[1:]):
        d, i = tree.query(b)
        if d > radius:
            break
        travelled += float(np.hypot(*(b - a)))
        if np.isfinite(dist[i]) and dist[i] <= DETOUR * travelled + spacing:
            target = graph.ids[i]
        if travelled >= step_length:
            break
    return graph.path(places.visited, target) or [places.visited]


def _join(graph: PlaceGraph, a: str, b: str) -> list[str]:
    """The places after `a` up to `b` along the place graph's shortest path ([b] when adjacent)."""
    dist, pred = graph.tree(a)
    j = graph.index[b]
    if not np.isfinite(dist[j]):
        return []
    out = [b]
    while pred[graph.index[out[-1]]] >= 0 and graph.ids[pred[graph.index[out[-1]]]] != a:
        out.append(graph.ids[pred[graph.index[out[-1]]]])
    return out[::-1]


def _nearest_frontier(cells: list[int], scene: Scene, distribution: MapDistribution) -> Optional[list[str]]:
    """When the plan leaves known space at once: the frontier place nearest the plan's next metres."""
    graph = PlaceGraph(distribution.places)
    frontier = np.flatnonzero(graph.frontier)
    if not frontier.size:
        return None
    if not cells:
        return None
    ahead = scene.grid.point(cells[: max(2, int(3.0 / scene.grid.cell))])
    d = np.linalg.norm(graph.xy[frontier][:, None, :] - ahead[None, :, :], axis=-1).min(axis=1)
    target = graph.ids[frontier[int(np.argmin(d))]]
    route = [distribution.places.visited] + _join(graph, distribution.places.visited, target)
    return route if len(route) > 1 else None


def _at_goal(scene: Scene, robot: Point, goal: Point, cells: np.ndarray) -> bool:
    """Beside the goal: within `arrive` of its cells, or within `arrive_place` of the cell of them
    nearest the goal (the robot stands on places, which need not come closer). The first place
    that near ends the clause: one more step to a place a little nearer may cross the side of
    a landmark the clause must keep to."""
    p = settings("planner")
    if cells.size and float(np.linalg.norm(scene.grid.point(cells) - robot, axis=1).min()) <= p["arrive"]:
        return True
    return math.dist(robot, cells_nearest(scene, cells, goal)) <= p["arrive_place"]


def _stalled(state: ClauseState, goal: Point, distance: float) -> bool:
    """Whether heading for a hypothesis has brought the robot no nearer (by `PROGRESS_M`) in
    `STALLS` decisions: a hypothesis inside a wall, or by places odometry has put out of reach,
    is searched as far as it can be, not chased until the run gives up."""
    key = (round(goal[0] / GOAL_KEY_M), round(goal[1] / GOAL_KEY_M))
    best, stalls = state.approach.get(key, (math.inf, 0))
    best, stalls = (distance, 0) if distance < best - PROGRESS_M else (best, stalls + 1)
    state.approach[key] = (best, stalls)
    return stalls >= STALLS


def cells_nearest(scene: Scene, cells: np.ndarray, goal: Point) -> Point:
    if not cells.size:
        return goal
    pts = scene.grid.point(cells)
    return tuple(pts[int(np.argmin(np.linalg.norm(pts - goal, axis=1)))])


def plan_action(sdc: SDC, sdc_index: int, command_id: Optional[str], distribution: MapDistribution,
                state: ClauseState, model: CostModel) -> Action:
    """One decision of a constrained clause: stop beside the observed goal, or move along the plan."""
    p = settings("planner")
    robot = (distribution.robot.x, distribution.robot.y)
    if state.start is None:
        state.start = robot
    points = [robot] + [tuple(n.mean) for part in distribution.particles for n in part.nodes]
    scene = estimate_scene(distribution, np.asarray(points, dtype=float))
    for _ in range(int(p["searches"])):
        hyps = hypotheses(sdc, distribution, scene, state.start, state.searched) or \
            frontier_hypotheses(distribution, scene, state.searched, state.start)
        if not hyps:
            raise ValueError(f"no particle holds a {sdc.landmark!r} and no frontier is left to look at")
        cost = expected_cost(model, scene, state.start, hyps)
        k, cells = choose(cost, scene, robot, hyps, state.last_goal)
        goal = hyps[k]
        near_goal = goal_cells(scene, goal.goal, p["goal_radius"], goal.observed)
        at_goal = _at_goal(scene, robot, goal.goal, near_goal)
        stalled = not goal.observed and _stalled(state, goal.goal,
                                                 math.dist(robot, cells_nearest(scene, near_goal, goal.goal)))
        if goal.observed or not (at_goal or stalled or len(cells) <= 1):
            break
        state.searched.append(goal.goal)       # stood where it would be (or as near as it gets): not there
    state.plans += 1
    if state.last_goal is not None and math.dist(state.last_goal, goal.goal) > scene.grid.cell:
        state.replans += 1
    state.last_goal, state.committed = goal.goal, goal.observed
    state.costmap = CostMap.of_grid(command_id, sdc_index, [t for t, _ in terms_of(sdc)], scene.grid.x0,
                                    scene.grid.y0, scene.grid.cell, np.where(scene.blocked, -1.0, cost),
                                    [tuple(map(float, q)) for q in scene.grid.point(cells)], goal.goal)
    state.frames.append(state.costmap)
    if state.committed and (at_goal or len(cells) <= 1):
        return Action(command_id=command_id, sdc_index=sdc_index, kind="stop", landmark=sdc.landmark,
                      cost=0.0)
    route = place_path(cells, scene, distribution, p["step_length"])
    if len(route) < 2:
        route = _nearest_frontier(cells, scene, distribution)
        if route is None:
            return Action(command_id=command_id, sdc_index=sdc_index, kind="stop", landmark=sdc.landmark)
    return Action(command_id=command_id, sdc_index=sdc_index, kind="explore", target=route[-1], path=route,
                  landmark=sdc.landmark, cost=float(cost.ravel()[cells].sum() * scene.grid.cell))
