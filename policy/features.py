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
from .belief import moments
from .geometry import path_shape, project, wrap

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


def _path_vector(shape: dict, scale: float) -> np.ndarray:
    net = shape["net_turn"]
    return np.array([shape["length"] / scale, shape["total_turn"] / np.pi, net / np.pi, abs(net) / np.pi,
                     np.sin(net), np.cos(net), shape["forward"] / scale, shape["left"] / scale,
                     np.hypot(shape["forward"], shape["left"]) / scale])


class _Nodes:
    """All nodes of all particles flattened, with the per-(particle, label) instance table."""

    def __init__(self, distribution: MapDistribution, labels: list[str]):
        label_index = {label: i for i, label in enumerate(labels)}
        rows, areas = [], {}     # one area per distinct extent: particles share their observed nodes
        for p, particle in enumerate(distribution.particles):
            status = {n.id: n.status for n in particle.nodes}
            ground_observed, related = set(), set()
            for figure, ground, _relation in particle.edges:
                related.add(figure)
                if status.get(ground) == "observed":
                    ground_observed.add(figure)
            for n in particle.nodes:
                extent = tuple(map(tuple, n.extent)) if n.extent else ()
                if extent not in areas:
                    areas[extent] = _polygon_area(extent) if extent else 0.0
                area = areas[extent]
                rows.append((p, label_index[n.label], n.mean[0], n.mean[1], n.status == "observed",
                             np.sqrt(area), np.sqrt(max(n.cov[0][0] + n.cov[1][1], 0.0)),
                             n.id in related, n.id in ground_observed))
        arr = np.array(rows, dtype=float).reshape(-1, 9)
        self.particle = arr[:, 0].astype(int)
        self.label = arr[:, 1].astype(int)
        # particles share most of their map (a Track's node views, copies made by resampling): the
        # geometry is computed once per distinct node, and `shared` maps every node to its row
        distinct, shared = np.unique(arr[:, 2:], axis=0, return_inverse=True)
        self.shared = shared.reshape(-1)
        self.xy = distinct[:, :2]
        self.observed, self.size, self.uncertainty, self.related, self.ground_observed = distinct[:, 2:].T
        n_p, n_l = len(distribution.particles), len(labels)
        key = self.particle * n_l + self.label                  # instances in node order per (particle, label)
        order = np.argsort(key, kind="stable")
        ordered = key[order]
        slot = np.arange(len(order)) - np.searchsorted(ordered, ordered, side="left")
        width = max(int(slot.max(initial=-1)) + 1, 1)
        self.table = -np.ones((n_p, n_l, width), dtype=int)    # node index per instance, -1 = none
        self.table[self.particle[order], self.label[order], slot] = order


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

    def path_features(self, graph: PlaceGraph, start: SdcStart, end: str) -> tuple[np.ndarray, np.ndarray, float]:
        """Path features of the SDC-start→end shortest path, its polyline and final heading."""
        ids = graph.path(start.place, end) or [end]
        points = graph.polyline(ids)
        shape = path_shape(points, start.heading)
        return _path_vector(shape, self.scale), points, shape["final_heading"]

    def particle_landmarks(self, distribution: MapDistribution, graph: PlaceGraph, sdc: SDC, start: SdcStart,
                           end: str) -> tuple[list[str], np.ndarray]:
        """The landmark features of the path ending at `end` in every particle: labels, particles × labels × f."""
        labels, nodes = self._nodes(distribution)
        _, block, _ = self._end_features(graph, start, end, nodes, len(distribution.particles), len(labels),
                                         None, sdc.nav_landmark is not None)
        return labels, block

    def _nodes(self, distribution):
        labels = landmark_labels(distribution)
        return labels, _Nodes(distribution, labels)

    def __call__(self, candidates: list[Candidate], distribution: MapDistribution, graph: PlaceGraph,
                 sdc: SDC, start: SdcStart, k: int = 2) -> np.ndarray:
        """F of Eq. 6.8 for every action: actions × (K·d), laid out as `moment_layout(feature_layout(...))`.

        Only the landmark features differ between particles, so their K moments are taken per
        (path end, label) with `belief.moments` and the rest is assembled around them; the moments
        of a combination (landmark feature × similarity, the similarity fixed per label) are the
        landmark feature's moments times the similarity's power.
        """
        robot = distribution.places.visited
        if start.place not in graph.index:
            start = SdcStart(robot, start.heading)
        labels, nodes = self._nodes(distribution)
        n_p, n_l, n_sim, n_lm = len(distribution.particles), len(labels), len(self.similarity.names), len(LANDMARK_FEATURES)
        weights = np.array([p.weight for p in distribution.particles]) if n_p else np.ones(1)
        canon = self.canonical_for(sdc.verb)
        ends = sorted({c.target or robot for c in candidates})
        end_index = {e: i for i, e in enumerate(ends)}
        paths = np.zeros((len(ends), len(PATH_FEATURES)))
        canons = np.zeros((len(ends), len(PATH_FEATURES) + 1))
        landmark_moments = np.zeros((len(ends), n_l, k, n_lm))
        stop_moments = np.zeros((n_l, k, n_lm))
        observed_all = LANDMARK_FEATURES.index("all_observed")
        for i, e in enumerate(ends):
            paths[i], block, canons[i] = self._end_features(graph, start, e, nodes, n_p, n_l, canon,
                                                            sdc.nav_landmark is not None)
            if n_l:
                landmark_moments[i] = moments(block.transpose(1, 0, 2), weights, k).reshape(n_l, k, n_lm)
            if n_l and e == robot:
                # stopping grounds the landmark only in particles where it and its relation ground
                # are observed (§7.3): elsewhere the stop looks like a stop with no landmark
                gated = block * block[:, :, observed_all:observed_all + 1]
                stop_moments = moments(gated.transpose(1, 0, 2), weights, k).reshape(n_l, k, n_lm)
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
            base[has, j, col:] = (combined[:, j, :, None] * s[:, None, :n_sim] ** (j + 1)).reshape(len(lm), -1)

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
            F[stop_has, j, col:] = (lm_stop[:, j, :, None] * s_stop[:, None, :] ** (j + 1)).reshape(len(lm_stop), -1)
        return F.reshape(len(candidates), -1)

    def _end_features(self, graph, start, end, nodes: _Nodes, n_p, n_l, canon, needs_ground: bool):
        """Path vector, landmark features [particles × labels × features], canonical distances."""
        path_vec, points, final_heading = self.path_features(graph, start, end)
        if canon is None:
            canon_vec = np.zeros(len(PATH_FEATURES) + 1)
        else:
            diff = np.abs(path_vec - canon)
            canon_vec = np.concatenate([diff, [np.linalg.norm(diff)]])
        block = np.zeros((n_p, n_l, len(LANDMARK_FEATURES)))
        if not len(nodes.xy):
            block[:, :, 1] = 1.0
            return path_vec, block, canon_vec
        q = nodes.xy
        start_d = np.hypot(*(q - points[0]).T)
        end_d = np.hypot(*(q - points[-1]).T)
        arc, lateral = project(points, q)
        length = path_vec[0] * self.scale
        inside = (arc > 1e-6) & (arc < length - 1e-6)
        bearing = np.arctan2(q[:, 1] - points[-1][1], q[:, 0] - points[-1][0])
        facing = np.where(end_d > 1e-6, np.cos(wrap(bearing - final_heading)), 1.0)
        # §7.3's failure closed: a landmark whose relation ground is only hypothesized is not "all observed"
        all_observed = nodes.observed * (nodes.ground_observed if needs_ground else 1.0)
        per_node = np.stack([
            np.ones(len(q)), np.zeros(len(q)), nodes.observed, start_d / self.scale, end_d / self.scale,
            (start_d - end_d) / self.scale, np.exp(-end_d / self.near),
            (inside & (lateral < self.pass_radius)).astype(float),
            ((lateral < self.through_radius) & (arc < length - 1e-6)).astype(float),
            facing, (end_d < self.near).astype(float), nodes.size / self.scale, nodes.uncertainty / self.scale,
            nodes.related, nodes.ground_observed, all_observed, np.exp(-end_d / self.near) * all_observed,
            (end_d < self.near) * all_observed], axis=1)
        # the grounding in each particle: the label's instance nearest the path end
        table = nodes.table
        d = np.where(table >= 0, end_d[nodes.shared[np.maximum(table, 0)]], np.inf)
        choice = table[np.arange(n_p)[:, None], np.arange(n_l)[None, :], d.argmin(axis=2)]
        present = choice >= 0
        block[present] = per_node[nodes.shared[choice[present]]]
        block[~present, 1] = 1.0
        return path_vec, block, canon_vec
