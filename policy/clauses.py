"""Features of what people add to a clause: counts, sides, distances, path constraints, headings (§3.4).

The thesis' features (policy/features.py) read a clause's verb, relations and landmarks; route
directions also say "the second door" (`ordinal`), "on your left" (`side`), "two blocks"
(`distance`), "don't go into the kitchen" (`constraints`), "turn around" (`heading`), and name
halls by their floors ("the blue-tiled hall"). Each becomes columns of every candidate action,
computed from the belief and learned like the others (Eq. 6.9): what the action's path passes,
counted and sided, in every particle (policy/passing.py) and what it enters or keeps beside
(policy/path_constraints.py), as K moments (Eq. 6.3-6.5); the path's length and counts against
the commanded distance or junction ordinal (policy/distance.py), where the hall ends and whether
the next clause can turn there (extent), the turn in place (policy/turning.py) and the word
overlap of the landmark and the label (policy/words.py), which are the same in every particle.
A model trained before these columns has zero weight on them (policy/model.py) and decides
exactly as it did.
"""

from __future__ import annotations

from typing import Callable, Optional, Sequence

import numpy as np

import language
from bridge.messages import SDC, MapDistribution

from .actions import Candidate, PlaceGraph
from .belief import grouped_moments, moment_layout
from .distance import (DISTANCE_FEATURES, EXTENT_FEATURES, counted, distance_features, exits, extent_features,
                       path_counts)
from .features import KIND_CODE, Featurizer, SdcStart
from .passing import ORDINAL_FEATURES, SIDE_FEATURES, SIDE_SIGN, along, ordinal_features, passed, side_features
from .path_constraints import CONSTRAINT_FEATURES, ConstraintFeatures
from .turning import HEADING_FEATURES, heading_features
from .words import word_overlap

BELIEF_FEATURES = ORDINAL_FEATURES + SIDE_FEATURES + CONSTRAINT_FEATURES      # per particle: K moments
# the first-moment landmark features that the landmark's word overlap multiplies (combinations, §3.4)
OVERLAP_COMBINED = ("closeness", "ends_near", "through", "stop*near_all_observed")
WORD_FEATURES = ("sim_words:landmark", "sim_words:nav_landmark",
                 *(f"m1:{g}*sim_words:landmark" for g in OVERLAP_COMBINED))
PATH_FEATURES = ("ordinal:deficit_explore", *DISTANCE_FEATURES, *HEADING_FEATURES, *WORD_FEATURES, *EXTENT_FEATURES)


def clause_layout(k: int) -> list[str]:
    """The clause columns, appended after the history and confirmation columns."""
    return moment_layout(list(BELIEF_FEATURES), k) + list(PATH_FEATURES)


class ClauseFeaturizer:
    """The clause columns of every action (actions × len(clause_layout(K)))."""

    def __init__(self, featurizer: Featurizer, config: dict, match: Optional[Callable[[str, str], float]] = None,
                 overlap: Callable[[Optional[str], str], float] = word_overlap):
        self.featurizer = featurizer
        self.count_radius = float(config["count_radius"])
        self.reach = float(config["ordinal_reach"])
        self.constraints = ConstraintFeatures(match or language.relatedness, float(config["constraint_match"]),
                                              featurizer.through_radius, featurizer.pass_radius)
        self.overlap = overlap
        self._combined_columns: dict[int, list[int]] = {}        # K → the columns of F that OVERLAP_COMBINED names

    def __call__(self, candidates: Sequence[Candidate], distribution: MapDistribution, graph: PlaceGraph, sdc: SDC,
                 start: SdcStart, k: int, F: np.ndarray, headings: Sequence[Optional[float]],
                 following: Optional[SDC] = None) -> np.ndarray:
        """`F` is the belief-space block of the same actions (`moment_layout(feature_layout(...), k)`),
        `headings` each action's turn in place (policy/turning.py), `following` the command's next
        clause (None for the last)."""
        robot = distribution.places.visited
        if start.place not in graph.index:
            start = SdcStart(robot, start.heading)
        labels, nodes = self.featurizer.landmark_nodes(distribution)
        label_slot = {None: 0, **{label: i for i, label in enumerate(labels, 1)}}
        ends = sorted({c.target or robot for c in candidates})
        end_index = {e: i for i, e in enumerate(ends)}
        end_of = np.array([end_index[c.target or robot] for c in candidates], dtype=int)
        slot = np.array([label_slot[c.landmark] for c in candidates], dtype=int)
        at = np.array([graph.index[e] for e in ends], dtype=int)
        tree = self.featurizer.tree(graph, start)
        n_b = len(BELIEF_FEATURES)
        belief = np.zeros((k, n_b, len(labels) + 1, len(ends)))          # label slot 0: no landmark
        doors = None
        counting = sdc.ordinal is not None or sdc.side is not None
        door_distance = sdc.distance is not None and sdc.distance.unit == "door"
        if labels and (counting or sdc.constraints or door_distance):
            weights = np.array([p.weight for p in distribution.particles], float)
            group_weights = nodes.group_weights(weights)
            a = along(tree, at, nodes)

            def per_label(values: dict[str, np.ndarray]) -> None:
                for name, v in values.items():
                    belief[:, BELIEF_FEATURES.index(name), 1:] = grouped_moments(
                        v, group_weights, nodes.group_label, len(labels), k)

            side = SIDE_SIGN[sdc.side]
            if sdc.ordinal is not None:
                per_label(ordinal_features(a, sdc.ordinal, side, self.count_radius,
                                           self.featurizer.through_radius, self.featurizer.near, self.reach))
            if sdc.side is not None:
                per_label(side_features(a, side))
            if sdc.constraints:
                c0 = BELIEF_FEATURES.index(CONSTRAINT_FEATURES[0])
                belief[:, c0:c0 + len(CONSTRAINT_FEATURES)] = self.constraints(
                    sdc.constraints, labels, nodes, a, tree, at, weights / weights.sum(), k)[:, :, None, :]
            if door_distance:
                m = self.constraints.label_weights("door", labels)[nodes.group_label]
                count = a.of_groups(passed(a, self.count_radius, self.featurizer.through_radius)).sum(axis=-1).T
                count = count * m[:, None]                                              # groups × ends
                doors = grouped_moments(count, group_weights, nodes.group_label, len(labels), 1)[0].sum(axis=0)
        out = np.zeros((len(candidates), len(clause_layout(k))))
        out[:, :k * n_b] = belief[:, :, slot, end_of].transpose(2, 0, 1).reshape(len(candidates), k * n_b)
        col = k * n_b
        explore = np.array([KIND_CODE[c.kind] == KIND_CODE["explore"] for c in candidates])
        out[:, col] = belief[0, BELIEF_FEATURES.index("ordinal:deficit"), slot, end_of] * explore
        col += 1
        ways = exits(tree, graph.matrix, graph.xy)
        amount = counted(sdc, following)
        if amount is not None:
            degree = np.asarray((graph.matrix > 0).sum(axis=1)).reshape(-1)
            counts = path_counts(tree, degree, graph.frontier, ways)
            out[:, col:col + len(DISTANCE_FEATURES)] = distance_features(
                *amount, tree, at, counts, self.featurizer.near, doors)[end_of]
        col += len(DISTANCE_FEATURES)
        out[:, col:col + len(HEADING_FEATURES)] = heading_features(candidates, sdc, tree.net_turn[at][end_of], headings)
        col += len(HEADING_FEATURES)
        out[:, col:col + len(WORD_FEATURES)] = self._word_columns(candidates, labels, slot, sdc, F, k)
        col += len(WORD_FEATURES)
        out[:, col:] = extent_features(tree, at, ways, graph.frontier, following)[end_of]
        return out

    def _word_columns(self, candidates, labels, slot, sdc: SDC, F: np.ndarray, k: int) -> np.ndarray:
        """WORD_FEATURES: the overlap of the landmark (and navigation landmark) with the action's
        label, and the overlap times first-moment landmark features already in `F`."""
        out = np.zeros((len(candidates), len(WORD_FEATURES)))
        if sdc.landmark is None and sdc.nav_landmark is None:
            return out
        words = np.zeros((len(labels) + 1, 2))
        for i, label in enumerate(labels, 1):
            words[i] = self.overlap(sdc.landmark, label), self.overlap(sdc.nav_landmark, label)
        out[:, :2] = words[slot]
        if k not in self._combined_columns:
            names = moment_layout(self.featurizer.layout, k)
            self._combined_columns[k] = [names.index(f"m1:{g}") for g in OVERLAP_COMBINED]
        out[:, 2:] = F[:, self._combined_columns[k]] * out[:, :1]
        return out
