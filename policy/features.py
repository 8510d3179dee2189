"""State-action features (thesis §3.4), computed in every map particle (§6.1).

For each action the features describe the shortest path from the start of the current SDC
to the action's end (not the trajectory history, Fig. 3.8), the action's landmark grounding
in that particle (the label's instance nearest the path end), what the words say about the
label (linguistic similarity), their products (combinations), and a stop copy of all of it
plus the distance of the path to the verb's canonical path (stop features).

Per-particle features are aggregated by particle weight into K moments (Eq. 6.3-6.5, 6.8).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from itertools import chain
from operator import attrgetter
from typing import Callable, Optional, Sequence

import numpy as np

import language
from bridge.messages import OTHER_THAN, SDC, MapDistribution
from bridge.schema import gc_paused

from .actions import Candidate, PlaceGraph, landmark_labels
from .belief import central_moments
from .geometry import PathTree

PATH_FEATURES = ("length", "total_turn", "net_turn", "abs_net_turn", "sin_net_turn", "cos_net_turn",
                 "forward", "left", "displacement")
KIND_FEATURES = ("explore", "backtrack", "step_length")
KIND_CODE = {"explore": 0, "backtrack": 1, "stop": 2}     # Candidate.kind as an integer column
LANDMARK_FEATURES = ("has_landmark", "missing_landmark", "observed", "start_distance", "end_distance",
                     "approach", "closeness", "passes", "through", "ends_facing", "ends_near", "size",
                     "uncertainty", "relation_exists", "relation_ground_observed", "all_observed",
                     "closeness_all_observed", "near_all_observed")
# the geometric entries crossed with the landmark similarity (combinations, §3.4)
COMBINED = ("has_landmark", "observed", "closeness", "approach", "passes", "through", "ends_facing",
            "ends_near", "relation_ground_observed", "all_observed")
# the landmark entries that the stop action also gets a copy of, alone and × the landmark similarity:
# nearness only counts for stopping when the landmark and its relation ground are observed (§7.3)
STOP_LANDMARK = ("all_observed", "closeness_all_observed", "near_all_observed")
# the landmark features of a particle with no instance of the action's label
MISSING = np.eye(len(LANDMARK_FEATURES))[LANDMARK_FEATURES.index("missing_landmark")]
# the landmark features that are 0 or 1 (their powers are themselves)
BLOCK_PAIRS = 32768      # (group, end) pairs per block of the landmark moments: their arrays stay in cache
BINARY = ("has_landmark", "missing_landmark", "observed", "passes", "through", "ends_near", "relation_exists",
          "relation_ground_observed", "all_observed", "near_all_observed")


@dataclass(frozen=True)
class SdcStart:
    """Where the current SDC began: features are measured from here (§3.4, Fig. 3.8)."""

    place: str
    heading: float


class Similarity:
    """Linguistic features: the language package's similarity vector, cached per (phrase, label)."""

    def __init__(self, similarity: Optional[Callable[[str, str], Sequence[float]]] = None,
                 names: Optional[Sequence[str]] = None):
        if similarity is None:
            similarity, names = language.similarity, language.SIMILARITY_FEATURES
        self.names = tuple(names)
        self._cached = lru_cache(maxsize=65536)(lambda phrase, label: np.asarray(similarity(phrase, label), float))

    def __call__(self, phrase: Optional[str], label: str) -> np.ndarray:
        if phrase is None:
            return np.zeros(len(self.names))
        value = self._cached(phrase, label)
        if value.shape != (len(self.names),):
            raise ValueError(f"similarity({phrase!r}, {label!r}) gave {value.shape[0]} values, "
                             f"expected {len(self.names)} ({', '.join(self.names)})")
        return value


def base_layout(similarity_names: Sequence[str]) -> list[str]:
    sims = [f"sim_landmark:{n}" for n in similarity_names] + [f"sim_nav_landmark:{n}" for n in similarity_names]
    combos = [f"{g}*sim_landmark:{n}" for g in COMBINED for n in similarity_names]
    return [*PATH_FEATURES, *KIND_FEATURES, *LANDMARK_FEATURES, *sims, *combos]


def stop_layout(similarity_names: Sequence[str]) -> list[str]:
    canon = [f"stop*canonical_diff:{n}" for n in PATH_FEATURES] + ["stop*canonical_distance"]
    landmark = [f"stop*{g}" for g in STOP_LANDMARK]
    combos = [f"stop*{g}*sim_landmark:{n}" for g in STOP_LANDMARK for n in similarity_names]
    return ["stop", *canon, *landmark, *combos]


def feature_layout(similarity_names: Sequence[str]) -> list[str]:
    """Names of one particle's feature vector: the features every action has (its path from the
    SDC's start and its landmark), then the stop features (§3.4: an indicator, the distance to the
    verb's canonical path, and whether the landmark, its relation ground included, is observed and near)."""
    return base_layout(similarity_names) + stop_layout(similarity_names)


class LandmarkNodes:
    """The landmark nodes of all particles as distinct units, and each particle's instances per label.

    Particles share most of their map (a Track's node views, copies made by resampling, one
    decoded MapNode for a node identical across particles): a node object's own attributes
    are read once however many particles hold it, and the geometry is computed once per
    distinct unit (label, position, status, size, uncertainty and the particle's relation
    flags). `groups` are the distinct instance lists of (particle, label) pairs: particles
    with the same instances of a label ground it alike for every path end (§6.1), so the
    grounding and the moments are taken per group, weighted by its particles' weight.
    """

    def __init__(self, distribution: MapDistribution, labels: list[str]):
        label_index = {label: i for i, label in enumerate(labels)}
        particles = distribution.particles
        held = [n for particle in particles for n in particle.nodes]
        counts = [len(particle.nodes) for particle in particles]
        identity = list(map(id, held))
        by_id = dict(zip(identity, held))                    # each node object once
        row = {key: r for r, key in enumerate(by_id)}
        objects = list(map(row.__getitem__, identity))
        own = _own_values(list(by_id.values()), label_index)
        flags = _relation_flags(particles, held, counts, own[objects, 3].astype(bool)) + \
            4 * _rejected_flags(particles, held, counts)
        n_p, n_l = len(distribution.particles), len(labels)
        if objects:
            values, value_of = _unique_rows(own)
            keys, unit = np.unique(value_of.reshape(-1)[objects] * 8 + flags, return_inverse=True)
            v = values[keys // 8]
        else:
            keys, unit, v = np.zeros(0, int), np.zeros(0, int), np.zeros((0, 6))
        self.label = v[:, 0].astype(int)
        self.xy = v[:, 1:3]
        self.x, self.y = v[:, 1].copy(), v[:, 2].copy()
        self.observed, self.size, self.uncertainty = v[:, 3:6].T
        self.related = (keys & 1).astype(float)
        self.ground_observed = ((keys >> 1) & 1).astype(float)
        self.rejected = ((keys >> 2) & 1).astype(bool)      # a correction said: not this one (§9.3)
        unit = unit.reshape(-1)
        self._held, self._held_unit = held, unit
        particle = np.repeat(np.arange(n_p), counts)
        key = particle * n_l + self.label[unit]                # instances in node order per (particle, label)
        order = np.argsort(key, kind="stable")
        ordered = key[order]
        slot = np.arange(len(order)) - np.searchsorted(ordered, ordered, side="left")
        width = max(int(slot.max(initial=-1)) + 1, 1)
        table = -np.ones((n_p, n_l, width), dtype=int)          # unit per instance, -1 = none
        table[particle[order], self.label[unit[order]], slot] = unit[order]
        rows = np.concatenate([np.tile(np.arange(n_l), n_p)[:, None], table.reshape(n_p * n_l, width)], axis=1)
        distinct, group_of = _unique_rows(rows)                          # sorted by label
        self.group_label = distinct[:, 0]
        self.instances = distinct[:, 1:]                                    # every instance, related or not
        kept = np.where(self.rejected[np.maximum(distinct[:, 1:], 0)], -1, distinct[:, 1:]) if self.rejected.any() \
            else distinct[:, 1:]
        self.groups = _prefer_related(kept, self.related * self.observed)  # groups × width units, -1 = none
        self.group_of = group_of.reshape(n_p, n_l)                          # (particle, label) → group

    def extents(self) -> list[Optional[np.ndarray]]:
        """Each unit's region polygon (points × 2, map frame), None for an object or a region
        without one: what "entering" a region means (policy/path_constraints.py)."""
        held = np.zeros(len(self.xy), dtype=int)
        held[self._held_unit] = np.arange(len(self._held_unit))
        extents = [self._held[i].extent for i in held]
        return [None if e is None else np.asarray(e, float).reshape(-1, 2) for e in extents]

    def group_weights(self, weights: np.ndarray) -> np.ndarray:
        """Each group's share of the normalized particle weights (per label they sum to 1)."""
        total = weights.sum()
        if not total > 0:
            raise ValueError("particle weights must have a positive sum")
        n_l = self.group_of.shape[1]
        return np.bincount(self.group_of.reshape(-1), weights=np.repeat(weights / total, n_l),
                           minlength=len(self.groups))


def _prefer_related(groups: np.ndarray, preferred: np.ndarray) -> np.ndarray:
    """Where some of a group's instances are observed figures of the map's relation edges (the
    command's annotations grounded in that particle, §5.3), only those ground the label: "the
    hydrant nearest the cone", once seen, is the hydrant the particle relates to the cone, not
    whichever hydrant is nearest the path end. Kept instances first, dropped ones -1 at the end."""
    valid = groups >= 0
    rel = valid & (preferred[np.maximum(groups, 0)] > 0)
    keep = np.where(rel.any(axis=1, keepdims=True), rel, valid)
    order = np.argsort(~keep, axis=1, kind="stable")
    return np.take_along_axis(np.where(keep, groups, -1), order, axis=1)


def _unique_rows(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct rows of `a` in lexicographic order (first column first) and each row's index
    among them: `np.unique(a, axis=0, return_inverse=True)` by one lexsort."""
    order = np.lexsort(a.T[::-1])
    ordered = a[order]
    new = np.ones(len(a), dtype=bool)
    new[1:] = (ordered[1:] != ordered[:-1]).any(axis=1)
    inverse = np.empty(len(a), dtype=int)
    inverse[order] = np.cumsum(new) - 1
    return ordered[new], inverse


def _own_values(nodes: list, label_index: dict) -> np.ndarray:
    """What each node object contributes by itself, whichever particles hold it: nodes × (label,
    x, y, observed, size, uncertainty), size being √area of its extent and uncertainty √trace Σ."""
    n = len(nodes)
    flat = chain.from_iterable
    mean = np.fromiter(flat(map(attrgetter("mean"), nodes)), float, 2 * n).reshape(n, 2)
    cov = np.fromiter(flat(flat(map(attrgetter("cov"), nodes))), float, 4 * n).reshape(n, 2, 2)
    return np.column_stack([
        np.fromiter(map(label_index.__getitem__, map(attrgetter("label"), nodes)), float, n), mean,
        np.fromiter((status == "observed" for status in map(attrgetter("status"), nodes)), float, n),
        np.sqrt(_polygon_areas(list(map(attrgetter("extent"), nodes)))),
        np.sqrt(np.maximum(cov[:, 0, 0] + cov[:, 1, 1], 0.0))])


def _relation_flags(particles, held: list, counts: list[int], observed: np.ndarray) -> np.ndarray:
    """Per held node: 1 if it is the figure of a relation in its particle, + 2 if that relation's
    ground (the particle's last node of that id) is observed."""
    edges = [(p, figure, ground) for p, particle in enumerate(particles) for figure, ground, _ in particle.edges]
    if not edges:
        return np.zeros(len(held), dtype=int)
    ids = list(map(attrgetter("id"), held))
    code = {name: i for i, name in enumerate(dict.fromkeys(ids))}
    n_codes = len(code) + 1                                   # unknown edge ends get the spare code
    node_key = np.repeat(np.arange(len(particles)), counts) * n_codes + np.array(list(map(code.__getitem__, ids)), int)
    edge_p, figure, ground = np.array([(p, code.get(f, n_codes - 1), code.get(g, n_codes - 1))
                                       for p, f, g in edges], dtype=int).T
    status = dict(zip(node_key.tolist(), observed.tolist()))
    ground_key = (edge_p * n_codes + ground).tolist()
    figure_key = edge_p * n_codes + figure
    grounded = figure_key[[status.get(g, False) for g in ground_key]]
    return np.isin(node_key, figure_key).astype(int) + 2 * np.isin(node_key, grounded)


def _rejected_flags(particles, held: list, counts: list[int]) -> np.ndarray:
    """Per held node: 1 if a correction rejected it in its particle (the ground of an OTHER_THAN
    edge, mapper/corrections.py): it grounds no landmark there."""
    rejected = [{ground for _, ground, relation in particle.edges if relation == OTHER_THAN} for particle in particles]
    if not any(rejected):
        return np.zeros(len(held), dtype=int)
    particle = np.repeat(np.arange(len(particles)), counts)
    return np.fromiter((node.id in rejected[p] for node, p in zip(held, particle.tolist())), int, len(held))


def _polygon_areas(extents: list) -> np.ndarray:
    """Area of each extent polygon (0 for none) by the shoelace formula, polygons of one vertex count at a time."""
    areas = np.zeros(len(extents))
    sizes = np.fromiter(map(len, (e or () for e in extents)), int, len(extents))
    for n_vertices in np.unique(sizes[sizes > 0]):
        which = np.flatnonzero(sizes == n_vertices)
        x, y = np.array([extents[i] for i in which], float).reshape(len(which), n_vertices, 2).transpose(2, 0, 1)
        areas[which] = 0.5 * np.abs((x * np.roll(y, 1, axis=1)).sum(axis=1) - (y * np.roll(x, 1, axis=1)).sum(axis=1))
    return areas


class Featurizer:
    """φ(x, a, S^(i)) for all actions a and particles i (§3.4, §6.1)."""

    def __init__(self, similarity: Similarity, config: dict, canonical: Optional[dict] = None):
        self.similarity = similarity
        self.scale = float(config["length_scale"])
        self.near = float(config["near_radius"])
        self.pass_radius = float(config["pass_radius"])
        self.through_radius = float(config["through_radius"])
        self.canonical = canonical or {}
        self.layout = feature_layout(similarity.names)
        self.n_base = len(base_layout(similarity.names))
        self._last_nodes: tuple = (None, None)
        self._last_tree: tuple = (None, None, None)

    def canonical_for(self, verb: Optional[str]) -> Optional[np.ndarray]:
        row = self.canonical.get(verb if verb in self.canonical else "*")
        return None if row is None else np.asarray(row, float)

    def tree(self, graph: PlaceGraph, start: SdcStart) -> PathTree:
        """Every place's shortest path from the SDC's start: one Dijkstra (the graph caches it),
        the tree kept for the last graph and start asked about."""
        graph_, start_, tree = self._last_tree
        if graph_ is not graph or start_ != start:
            _, pred = graph.tree(start.place)
            tree = PathTree(graph.xy, pred, graph.index[start.place], start.heading)
            self._last_tree = (graph, start, tree)
        return tree

    def path_features(self, graph: PlaceGraph, start: SdcStart, end: str) -> tuple[np.ndarray, np.ndarray, float]:
        """Path features of the SDC-start→end shortest path, its polyline and final heading."""
        tree = self.tree(graph, start)
        i = graph.index[end]
        points = graph.polyline(graph.path(start.place, end) or [end])
        return self._path_vectors(tree, np.array([i]))[0], points, float(tree.final_heading[i])

    def _path_vectors(self, tree: PathTree, at: np.ndarray) -> np.ndarray:
        """PATH_FEATURES of the paths to the places `at`: places × 9."""
        net, fwd, left = tree.net_turn[at], tree.forward[at], tree.left[at]
        return np.stack([tree.length[at] / self.scale, tree.total_turn[at] / np.pi, net / np.pi, np.abs(net) / np.pi,
                         np.sin(net), np.cos(net), fwd / self.scale, left / self.scale,
                         np.hypot(fwd, left) / self.scale], axis=1)

    def particle_landmarks(self, distribution: MapDistribution, graph: PlaceGraph, sdc: SDC, start: SdcStart,
                           end: str) -> tuple[list[str], np.ndarray]:
        """The landmark features of the path ending at `end` in every particle: labels, particles × labels × f."""
        labels, nodes = self.landmark_nodes(distribution)
        tree, at = self.tree(graph, start), np.array([graph.index[end]])
        choice, end_d2 = _nearest(_end_distances2(tree, at, nodes), nodes.groups)
        per_group = self._pair_features(tree, at, self._path_vectors(tree, at), nodes,
                                        self._unit_constants(nodes, sdc.nav_landmark is not None),
                                        tree.project(nodes.xy), choice, end_d2)
        return labels, np.stack([v[:, 0] for v in per_group], axis=1)[nodes.group_of]

    def landmark_nodes(self, distribution: MapDistribution) -> tuple[list[str], LandmarkNodes]:
        """The distribution's labels and landmark nodes, kept for the last distribution asked
        about (its features and its clause features read the same ones)."""
        if self._last_nodes[0] is not distribution:
            labels = landmark_labels(distribution)
            self._last_nodes = (distribution, (labels, LandmarkNodes(distribution, labels)))
        return self._last_nodes[1]

    def __call__(self, candidates: list[Candidate], distribution: MapDistribution, graph: PlaceGraph,
                 sdc: SDC, start: SdcStart, k: int = 2) -> np.ndarray:
        """F of Eq. 6.8 for every action: actions × (K·d), laid out as `moment_layout(feature_layout(...))`.

        Only the landmark features differ between particles, so their K moments are taken per
        (path end, label), over groups of particles that ground the label alike, for all path
        ends at once (one shortest-path tree from the SDC's start), and the rest is assembled
        around them; the moments of a combination (landmark feature × similarity, the similarity
        fixed per label) are the landmark feature's moments times the similarity's power. Cyclic
        GC is held off meanwhile: thousands of small temporaries, none in a cycle, would otherwise
        set off collections over the whole heap (bridge.schema.gc_paused).
        """
        with gc_paused:
            return self._matrix(candidates, distribution, graph, sdc, start, k)

    def _matrix(self, candidates, distribution, graph, sdc, start, k) -> np.ndarray:
        if k < 1:
            raise ValueError(f"need at least one moment, got K={k}")
        robot = distribution.places.visited
        if start.place not in graph.index:
            start = SdcStart(robot, start.heading)
        labels, nodes = self.landmark_nodes(distribution)
        n_l, n_sim, n_lm = len(labels), len(self.similarity.names), len(LANDMARK_FEATURES)
        canon = self.canonical_for(sdc.verb)
        ends = sorted({c.target or robot for c in candidates})
        end_index = {e: i for i, e in enumerate(ends)}
        at = np.array([graph.index[e] for e in ends], dtype=int)
        tree = self.tree(graph, start)
        paths = self._path_vectors(tree, at)
        canons = np.zeros((len(ends), len(PATH_FEATURES) + 1))
        if canon is not None:
            diff = np.abs(paths - canon)
            canons = np.concatenate([diff, np.linalg.norm(diff, axis=1)[:, None]], axis=1)
        # per label slot, slot 0 being "no landmark" (all zero)
        landmark_moments = np.zeros((len(ends), n_l + 1, k, n_lm))
        stop_moments = np.zeros((n_l + 1, k, n_lm))
        if n_l:
            weights = nodes.group_weights(np.array([p.weight for p in distribution.particles], float))
            here = end_index.get(robot)
            m = self._landmark_moments(tree, at, paths, nodes, weights, here, sdc.nav_landmark is not None, k)
            landmark_moments[:, 1:] = m[:len(ends)]
            if here is not None:
                stop_moments[1:] = m[len(ends)]
        sims = np.zeros((n_l + 1, 2 * n_sim))
        for i, lab in enumerate(labels, 1):
            sims[i] = np.concatenate([self.similarity(sdc.landmark, lab), self.similarity(sdc.nav_landmark, lab)])

        label_index = {None: 0, **{label: i for i, label in enumerate(labels, 1)}}
        end_of, slot, kind, moves = np.array(
            [(end_index[c.target or robot], label_index[c.landmark], KIND_CODE[c.kind], c.target is not None)
             for c in candidates], dtype=int).reshape(-1, 4).T
        stop = kind == KIND_CODE["stop"]
        step_dist, _ = graph.tree(robot)
        nb = self.n_base
        F = np.zeros((len(candidates), k, len(self.layout)))
        col = len(PATH_FEATURES)
        F[:, 0, :col] = paths[end_of]
        F[:, 0, col] = kind == KIND_CODE["explore"]
        F[:, 0, col + 1] = kind == KIND_CODE["backtrack"]
        F[:, 0, col + 2] = np.where(moves.astype(bool), step_dist[at][end_of] / self.scale, 0.0)
        col += len(KIND_FEATURES)
        lm = landmark_moments[end_of, slot]                                          # n × K × f
        lm[stop] = stop_moments[slot[stop]]
        s = sims[slot]                                                               # n × 2S
        F[:, :, col:col + n_lm] = lm
        col += n_lm
        F[:, 0, col:col + 2 * n_sim] = s
        col += 2 * n_sim
        combined = lm[:, :, [LANDMARK_FEATURES.index(g) for g in COMBINED]]         # n × K × g
        for j in range(k):
            np.multiply(combined[:, j, :, None], s[:, None, :n_sim] ** (j + 1),
                        out=F[:, j, col:nb].reshape(len(candidates), len(COMBINED), n_sim))

        F[stop, 0, nb] = 1.0
        col = nb + 1 + len(PATH_FEATURES) + 1
        F[stop, 0, nb + 1:col] = canons[end_of[stop]]
        stop_has = stop & (slot > 0)
        lm_stop = landmark_moments[end_of[stop_has], slot[stop_has]][:, :, [LANDMARK_FEATURES.index(g)
                                                                             for g in STOP_LANDMARK]]
        s_stop = sims[slot[stop_has], :n_sim]
        F[stop_has, :, col:col + len(STOP_LANDMARK)] = lm_stop
        col += len(STOP_LANDMARK)
        for j in range(k):
            F[stop_has, j, col:] = (lm_stop[:, j, :, None] * s_stop[:, None, :] ** (j + 1)).reshape(
                len(lm_stop), len(STOP_LANDMARK) * n_sim)
        return F.reshape(len(candidates), -1)

    def _landmark_moments(self, tree: PathTree, at: np.ndarray, paths: np.ndarray, nodes: LandmarkNodes,
                          weights: np.ndarray, here: Optional[int], needs_ground: bool, k: int) -> np.ndarray:
        """The K moments of the landmark features per (path end, label) over the particles (Eq.
        6.3-6.5): ends (+ the stop's gated copy of end `here`, last) × labels × K × f.

        Each group of alike particles grounds a label in its instance nearest the path end; the
        groups are taken a block at a time, so that the (group, end) arrays stay in cache. A
        feature of the unit alone that all of a group's instances share is the same at every
        end, and is summed once."""
        rows, row_paths = at, paths
        if here is not None:
            rows, row_paths = np.append(at, at[here]), np.concatenate([paths, paths[[here]]])
        d2 = _end_distances2(tree, at, nodes)
        consts = self._unit_constants(nodes, needs_ground)
        units, labels = nodes.groups, nodes.group_label
        fixed = {}                                             # feature → its value per group, at every end
        for name, c in consts.items():
            slots = c[units]
            if np.all((slots == slots[:, :1]) | (units < 0)):
                fixed[name] = np.where(units[:, 0] >= 0, slots[:, 0], MISSING[LANDMARK_FEATURES.index(name)])
        same = {}                                              # × all_observed is the feature itself when all is
        if consts["all_observed"].all():
            same = {"closeness_all_observed": "closeness", "near_all_observed": "ends_near"}
        gate = np.ones(len(units))
        if here is not None:
            # stopping grounds the landmark only in particles where it and its relation ground
            # are observed (§7.3): elsewhere the stop looks like a stop with no landmark
            choice, _ = _nearest(d2[:, here, None], units)
            gate = np.where(choice[:, 0] >= 0, consts["all_observed"][np.maximum(choice[:, 0], 0)], 0.0)
        projection = tree.project(nodes.xy)
        raw = np.zeros((k, len(LANDMARK_FEATURES), nodes.group_of.shape[1], len(rows)))
        block = max(1, BLOCK_PAIRS // len(rows))
        for g in range(0, len(units), block):
            choice, end_d2 = _nearest(d2, units[g:g + block])
            if here is not None:
                choice = np.concatenate([choice, choice[:, here, None]], axis=1)
                end_d2 = np.concatenate([end_d2, end_d2[:, here, None]], axis=1)
            per_pair = self._pair_features(tree, rows, row_paths, nodes, consts, projection, choice, end_d2,
                                           skip=set(fixed) | set(same))
            if here is not None:
                for v in per_pair:
                    if v is not None:
                        v[:, -1] *= gate[g:g + block]
            _add_raw_moments(raw, per_pair, weights[g:g + block], labels[g:g + block])
        n_l = raw.shape[2]
        for name, value in fixed.items():
            f = LANDMARK_FEATURES.index(name)
            for i in range(k):
                w = weights * value ** (i + 1)
                raw[i, f, :, :len(at)] = np.bincount(labels, w, minlength=n_l)[:, None]
                raw[i, f, :, len(at):] = np.bincount(labels, w * gate, minlength=n_l)[:, None]
        for name, like in same.items():
            raw[:, LANDMARK_FEATURES.index(name)] = raw[:, LANDMARK_FEATURES.index(like)]
        return central_moments(raw).transpose(3, 2, 0, 1)     # ends × labels × K × f

    def _unit_constants(self, nodes: LandmarkNodes, needs_ground: bool) -> dict[str, np.ndarray]:
        """The landmark features that depend on the grounded unit alone, per unit."""
        # §7.3's failure closed: a landmark whose relation ground is only hypothesized is not "all observed"
        return {"has_landmark": np.ones(len(nodes.xy)), "missing_landmark": np.zeros(len(nodes.xy)),
                "observed": nodes.observed, "size": nodes.size / self.scale,
                "uncertainty": nodes.uncertainty / self.scale, "relation_exists": nodes.related,
                "relation_ground_observed": nodes.ground_observed,
                "all_observed": nodes.observed * nodes.ground_observed if needs_ground else nodes.observed}

    def _pair_features(self, tree: PathTree, at: np.ndarray, paths: np.ndarray, nodes: LandmarkNodes, consts: dict,
                       projection, choice: np.ndarray, end_d2: np.ndarray, skip=()) -> list[Optional[np.ndarray]]:
        """LANDMARK_FEATURES (one groups × ends array each, None for those in `skip`) of each
        group's grounding `choice` for the paths to the places `at` (`end_d2` its squared
        distance to the end, `projection` the tree's of every unit, `consts` the features of the
        unit alone); MISSING for a group with no instance."""
        absent = choice[:, 0] < 0
        u = np.maximum(choice, 0)
        qx, qy = nodes.x[u], nodes.y[u]
        dx, dy = qx - tree.xy[at, 0], qy - tree.xy[at, 1]
        end_d = np.sqrt(end_d2)
        origin = tree.xy[tree.origin[at]]
        qx -= origin[:, 0]
        qy -= origin[:, 1]
        start_d = np.sqrt(qx * qx + qy * qy)
        pair = at * len(nodes.xy) + u                          # index into places × units
        arc, lateral = (v.reshape(-1)[pair] for v in projection)
        before_end = arc < (paths[:, 0] * self.scale - 1e-6)
        heading = tree.final_heading[at]
        dx *= np.cos(heading)
        dx += dy * np.sin(heading)
        closeness = np.exp(end_d / -self.near)
        ends_near = (end_d < self.near).astype(float)
        values = {"start_distance": start_d / self.scale, "end_distance": end_d / self.scale,
                  "approach": (start_d - end_d) / self.scale, "closeness": closeness,
                  "passes": ((arc > 1e-6) & before_end & (lateral < self.pass_radius)).astype(float),
                  "through": ((lateral < self.through_radius) & before_end).astype(float),
                  "ends_facing": np.where(end_d > 1e-6, dx / np.maximum(end_d, 1e-6), 1.0),   # cos of the bearing
                  "ends_near": ends_near}
        if not {"closeness_all_observed", "near_all_observed"} <= set(skip):
            all_observed = consts["all_observed"][u]
            values.update(closeness_all_observed=closeness * all_observed, near_all_observed=ends_near * all_observed)
        out = [None if name in skip else values[name] if name in values else consts[name][u]
               for name in LANDMARK_FEATURES]
        if absent.any():
            for v, missing in zip(out, MISSING):
                if v is not None:
                    v[absent] = missing
        return out


def _end_distances2(tree: PathTree, at: np.ndarray, nodes: LandmarkNodes) -> np.ndarray:
    """Squared distances of every unit to the places `at` (units × ends), and a last row of ∞
    that a group's empty instance slot (-1) points at."""
    d2 = np.empty((len(nodes.xy) + 1, len(at)))
    d2[-1] = np.inf
    dx, dy = np.subtract(nodes.x[:, None], tree.xy[at, 0], out=d2[:-1]), nodes.y[:, None] - tree.xy[at, 1]
    dx *= dx
    dy *= dy
    dx += dy
    return d2


def _nearest(d2: np.ndarray, units: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each group's instance nearest each end (groups × ends), the first of equally near ones
    (-1: the group has none), and its squared distance."""
    best = d2[units[:, 0]]
    choice = np.repeat(units[:, :1], d2.shape[1], axis=1)
    for slot in range(1, units.shape[1]):
        candidate = d2[units[:, slot]]
        closer = candidate < best
        best = np.where(closer, candidate, best)
        choice = np.where(closer, units[:, slot, None], choice)
    return choice, best


def _add_raw_moments(raw: np.ndarray, features: list[np.ndarray], weights: np.ndarray, labels: np.ndarray) -> None:
    """raw[i-1, f, label, end] += Σ over the groups of that label of weight × feature^i (the
    groups are sorted by label, so a block's labels are one run lo..hi)."""
    lo, hi = int(labels[0]), int(labels[-1]) + 1
    by_label = np.zeros((hi - lo, len(weights)))
    by_label[labels - lo, np.arange(len(weights))] = weights
    for f, v in enumerate(features):
        if v is None:
            continue
        power = v
        for i in range(raw.shape[0]):
            if i and LANDMARK_FEATURES[f] not in BINARY:
                power = power * v
            raw[i, f, lo:hi] += by_label @ power
