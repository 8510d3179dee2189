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
from typing import Callable, Optional, Sequence

import numpy as np

from bridge.messages import SDC, MapDistribution

from .actions import Candidate, PlaceGraph, landmark_labels
from .geometry import PathTree, wrap

PATH_FEATURES = ("length", "total_turn", "net_turn", "abs_net_turn", "sin_net_turn", "cos_net_turn",
                 "forward", "left", "displacement")
KIND_FEATURES = ("explore", "backtrack", "step_length")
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
            import language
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


class _Nodes:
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
        seen: dict[int, int] = {}           # id(MapNode) → its row in `own`
        own: list[tuple] = []               # (label, x, y, observed, size, uncertainty) per node object
        areas: dict[tuple, float] = {}      # one area per distinct extent
        objects: list[int] = []
        flags: list[int] = []
        counts: list[int] = []
        for particle in distribution.particles:
            for n in particle.nodes:
                row = seen.get(id(n))
                if row is None:
                    row = seen[id(n)] = len(own)
                    own.append(_own_values(n, label_index, areas))
                objects.append(row)
            flags.extend(_relation_flags(particle) if particle.edges else [0] * len(particle.nodes))
            counts.append(len(particle.nodes))
        n_p, n_l = len(distribution.particles), len(labels)
        if objects:
            values, value_of = np.unique(np.array(own, float), axis=0, return_inverse=True)
            keys, unit = np.unique(value_of.reshape(-1)[objects] * 4 + np.array(flags), return_inverse=True)
            v = values[keys // 4]
        else:
            keys, unit, v = np.zeros(0, int), np.zeros(0, int), np.zeros((0, 6))
        self.label = v[:, 0].astype(int)
        self.xy = v[:, 1:3]
        self.observed, self.size, self.uncertainty = v[:, 3:6].T
        self.related = (keys & 1).astype(float)
        self.ground_observed = ((keys >> 1) & 1).astype(float)
        unit = unit.reshape(-1)
        particle = np.repeat(np.arange(n_p), counts)
        key = particle * n_l + self.label[unit]                # instances in node order per (particle, label)
        order = np.argsort(key, kind="stable")
        ordered = key[order]
        slot = np.arange(len(order)) - np.searchsorted(ordered, ordered, side="left")
        width = max(int(slot.max(initial=-1)) + 1, 1)
        table = -np.ones((n_p, n_l, width), dtype=int)          # unit per instance, -1 = none
        table[particle[order], self.label[unit[order]], slot] = unit[order]
        rows = np.concatenate([np.tile(np.arange(n_l), n_p)[:, None], table.reshape(n_p * n_l, width)], axis=1)
        if len(rows):
            distinct, group_of = np.unique(rows, axis=0, return_inverse=True)   # sorted by label
        else:
            distinct, group_of = np.zeros((0, width + 1), int), np.zeros(0, int)
        self.group_label = distinct[:, 0]
        self.groups = distinct[:, 1:]                                      # groups × width units, -1 = none
        self.group_of = group_of.reshape(n_p, n_l)                          # (particle, label) → group

    def group_weights(self, weights: np.ndarray) -> np.ndarray:
        """Each group's share of the normalized particle weights (per label they sum to 1)."""
        total = weights.sum()
        if not total > 0:
            raise ValueError("particle weights must have a positive sum")
        n_l = self.group_of.shape[1]
        return np.bincount(self.group_of.reshape(-1), weights=np.repeat(weights / total, n_l),
                           minlength=len(self.groups))


def _own_values(n, label_index: dict, areas: dict) -> tuple:
    """What a node contributes by itself, whichever particle holds it."""
    extent = tuple(map(tuple, n.extent)) if n.extent else ()
    if extent not in areas:
        areas[extent] = _polygon_area(extent) if extent else 0.0
    return (label_index[n.label], n.mean[0], n.mean[1], n.status == "observed", np.sqrt(areas[extent]),
            np.sqrt(max(n.cov[0][0] + n.cov[1][1], 0.0)))


def _relation_flags(particle) -> list[int]:
    """Per node of the particle: 1 if it is the figure of a relation, + 2 if that relation's ground is observed."""
    status = {n.id: n.status for n in particle.nodes}
    related = {figure for figure, _ground, _relation in particle.edges}
    grounded = {figure for figure, ground, _relation in particle.edges if status.get(ground) == "observed"}
    return [(n.id in related) + 2 * (n.id in grounded) for n in particle.nodes]


def _polygon_area(poly) -> float:
    x, y = np.asarray(poly, float).T
    return 0.5 * abs(float(np.dot(x, np.roll(y, 1)) - np.dot(y, np.roll(x, 1))))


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

    def canonical_for(self, verb: Optional[str]) -> Optional[np.ndarray]:
        row = self.canonical.get(verb if verb in self.canonical else "*")
        return None if row is None else np.asarray(row, float)

    def tree(self, graph: PlaceGraph, start: SdcStart) -> PathTree:
        """Every place's shortest path from the SDC's start: one Dijkstra (the graph caches it)."""
        _, pred = graph.tree(start.place)
        return PathTree(graph.xy, pred, graph.index[start.place], start.heading)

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
        labels, nodes = self._nodes(distribution)
        tree, at = self.tree(graph, start), np.array([graph.index[end]])
        per_unit = self._unit_features(tree, at, self._path_vectors(tree, at), nodes, sdc.nav_landmark is not None)
        return labels, self._grounded(per_unit, nodes)[0][nodes.group_of]

    def _nodes(self, distribution):
        labels = landmark_labels(distribution)
        return labels, _Nodes(distribution, labels)

    def __call__(self, candidates: list[Candidate], distribution: MapDistribution, graph: PlaceGraph,
                 sdc: SDC, start: SdcStart, k: int = 2) -> np.ndarray:
        """F of Eq. 6.8 for every action: actions × (K·d), laid out as `moment_layout(feature_layout(...))`.

        Only the landmark features differ between particles, so their K moments are taken per
        (path end, label), over groups of particles that ground the label alike, for all path
        ends at once (one shortest-path tree from the SDC's start), and the rest is assembled
        around them; the moments
        of a combination (landmark feature × similarity, the similarity fixed per label) are the
        landmark feature's moments times the similarity's power.
        """
        robot = distribution.places.visited
        if start.place not in graph.index:
            start = SdcStart(robot, start.heading)
        labels, nodes = self._nodes(distribution)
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
        landmark_moments = np.zeros((len(ends), n_l, k, n_lm))
        stop_moments = np.zeros((n_l, k, n_lm))
        if n_l:
            weights = nodes.group_weights(np.array([p.weight for p in distribution.particles], float))
            grounded = self._grounded(self._unit_features(tree, at, paths, nodes, sdc.nav_landmark is not None), nodes)
            here = end_index.get(robot)
            if here is not None:
                # stopping grounds the landmark only in particles where it and its relation ground
                # are observed (§7.3): elsewhere the stop looks like a stop with no landmark
                observed_all = LANDMARK_FEATURES.index("all_observed")
                gated = grounded[here] * grounded[here, :, observed_all:observed_all + 1]
                grounded = np.concatenate([grounded, gated[None]])
            m = _label_moments(grounded, weights, nodes.group_label, n_l, k)
            landmark_moments = m[:len(ends)]
            if here is not None:
                stop_moments = m[len(ends)]
        sims = np.array([np.concatenate([self.similarity(sdc.landmark, lab), self.similarity(sdc.nav_landmark, lab)])
                         for lab in labels]).reshape(n_l, 2 * n_sim)

        end_of = np.array([end_index[c.target or robot] for c in candidates])
        label_index = {label: i for i, label in enumerate(labels)}
        label_of = np.array([label_index[c.landmark] if c.landmark is not None else -1 for c in candidates])
        stop = np.array([c.kind == "stop" for c in candidates])
        step_dist, _ = graph.tree(robot)
        nb = self.n_base
        base = np.zeros((len(candidates), k, nb))
        col = len(PATH_FEATURES)
        base[:, 0, :col] = paths[end_of]
        base[:, 0, col] = [c.kind == "explore" for c in candidates]
        base[:, 0, col + 1] = [c.kind == "backtrack" for c in candidates]
        base[:, 0, col + 2] = [step_dist[graph.index[c.target]] / self.scale if c.target else 0.0 for c in candidates]
        col += len(KIND_FEATURES)
        has = label_of >= 0
        lm = landmark_moments[end_of[has], label_of[has]]                          # n × K × f
        lm[stop[has]] = stop_moments[label_of[has & stop]]
        s = sims[label_of[has]]                                                      # n × 2S
        base[has, :, col:col + n_lm] = lm
        col += n_lm
        base[has, 0, col:col + 2 * n_sim] = s
        col += 2 * n_sim
        combined = lm[:, :, [LANDMARK_FEATURES.index(g) for g in COMBINED]]         # n × K × g
        for j in range(k):
            base[has, j, col:] = (combined[:, j, :, None] * s[:, None, :n_sim] ** (j + 1)).reshape(
                len(lm), len(COMBINED) * n_sim)

        F = np.zeros((len(candidates), k, len(self.layout)))
        F[:, :, :nb] = base
        F[stop, 0, nb] = 1.0
        col = nb + 1 + len(PATH_FEATURES) + 1
        F[stop, 0, nb + 1:col] = canons[end_of[stop]]
        stop_has = stop & has
        lm_stop = landmark_moments[end_of[stop_has], label_of[stop_has]][:, :, [LANDMARK_FEATURES.index(g)
                                                                                 for g in STOP_LANDMARK]]
        s_stop = sims[label_of[stop_has], :n_sim]
        F[stop_has, :, col:col + len(STOP_LANDMARK)] = lm_stop
        col += len(STOP_LANDMARK)
        for j in range(k):
            F[stop_has, j, col:] = (lm_stop[:, j, :, None] * s_stop[:, None, :] ** (j + 1)).reshape(
                len(lm_stop), len(STOP_LANDMARK) * n_sim)
        return F.reshape(len(candidates), -1)

    def _unit_features(self, tree: PathTree, at: np.ndarray, paths: np.ndarray, nodes: _Nodes,
                       needs_ground: bool) -> np.ndarray:
        """LANDMARK_FEATURES of every distinct landmark unit for the paths to the places `at`: ends × units × f."""
        q = nodes.xy
        arc, lateral = (v[at] for v in tree.project(q))
        start_pt, end_pt = tree.xy[tree.origin[at]], tree.xy[at]
        start_d = np.hypot(q[None, :, 0] - start_pt[:, 0, None], q[None, :, 1] - start_pt[:, 1, None])
        dx, dy = q[None, :, 0] - end_pt[:, 0, None], q[None, :, 1] - end_pt[:, 1, None]
        end_d = np.hypot(dx, dy)
        length = (paths[:, 0] * self.scale)[:, None]
        inside = (arc > 1e-6) & (arc < length - 1e-6)
        facing = np.where(end_d > 1e-6, np.cos(wrap(np.arctan2(dy, dx) - tree.final_heading[at][:, None])), 1.0)
        # §7.3's failure closed: a landmark whose relation ground is only hypothesized is not "all observed"
        all_observed = nodes.observed * (nodes.ground_observed if needs_ground else 1.0)
        closeness = np.exp(-end_d / self.near)
        ends_near = (end_d < self.near).astype(float)
        out = np.empty((len(at), len(q), len(LANDMARK_FEATURES)))
        for name, value in (("has_landmark", 1.0), ("missing_landmark", 0.0), ("observed", nodes.observed),
                            ("start_distance", start_d / self.scale), ("end_distance", end_d / self.scale),
                            ("approach", (start_d - end_d) / self.scale), ("closeness", closeness),
                            ("passes", inside & (lateral < self.pass_radius)),
                            ("through", (lateral < self.through_radius) & (arc < length - 1e-6)),
                            ("ends_facing", facing), ("ends_near", ends_near), ("size", nodes.size / self.scale),
                            ("uncertainty", nodes.uncertainty / self.scale), ("relation_exists", nodes.related),
                            ("relation_ground_observed", nodes.ground_observed), ("all_observed", all_observed),
                            ("closeness_all_observed", closeness * all_observed),
                            ("near_all_observed", ends_near * all_observed)):
            out[:, :, LANDMARK_FEATURES.index(name)] = value
        return out

    @staticmethod
    def _grounded(per_unit: np.ndarray, nodes: _Nodes) -> np.ndarray:
        """Each group's landmark features (ends × groups × f): its instance nearest the path end,
        or "missing landmark" when the particles have no instance of the label."""
        end_d = per_unit[:, :, LANDMARK_FEATURES.index("end_distance")]
        units = nodes.groups
        d = np.where(units >= 0, end_d[:, np.maximum(units, 0)], np.inf)           # ends × groups × width
        choice = units[np.arange(len(units))[None, :], d.argmin(axis=2)]
        out = per_unit[np.arange(len(per_unit))[:, None], np.maximum(choice, 0)]
        out[choice < 0] = MISSING
        return out



def _label_moments(features: np.ndarray, weights: np.ndarray, group_label: np.ndarray, n_l: int, k: int) -> np.ndarray:
    """`belief.moments` (Eq. 6.3-6.5) per (row, label) over groups of particles instead of particles:
    features rows × groups × f, `weights` each group's total particle weight (groups sorted by
    label, every label's weights summing to 1). Returns rows × labels × K × f."""
    if k < 1:
        raise ValueError(f"need at least one moment, got K={k}")
    starts = np.searchsorted(group_label, np.arange(n_l))
    w = weights[None, :, None]
    mean = np.add.reduceat(w * features, starts, axis=1)
    spread = features - mean[:, group_label]
    parts = [mean] + [np.add.reduceat(w * spread ** j, starts, axis=1) for j in range(2, k + 1)]
    return np.stack(parts, axis=2)
