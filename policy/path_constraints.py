"""What a clause's whole path must do or avoid (docs/contracts.md, "What a clause carries"; thesis Ch. 8).

"Don't go into the kitchen", "avoid the stairs", "go through the lobby", "staying to the left of
the building": each constraint names a landmark, which grounds in every label related to it
(`language.relatedness` at least `constraint_match`), weighted by that relatedness. In each
particle (§6.1) a path *enters* an instance when one of its places lies inside the instance's
region polygon, or (an object, or a region with no polygon) when it comes within
`through_radius`; it comes *near* within `pass_radius`. A side constraint says where the robot
keeps relative to the landmark: "to the left of the building" puts the building on the path's
right, so its agreement is the instance's side of the path (policy/passing.py) times -1 for
left, +1 for right, negated by "don't". The features are expected over particles as K moments;
constraints of one kind add up.
"""

from __future__ import annotations

from typing import Callable, Optional, Sequence

import numpy as np

from bridge.messages import PathConstraint

from .belief import grouped_moments
from .features import LandmarkNodes
from .geometry import PathTree
from .passing import SIDE_SIGN, Along, nearest_slot

CONSTRAINT_FEATURES = ("avoid:enters", "avoid:near", "visit:enters", "visit:near", "keep_side:agreement")


def inside(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Which of `points` (n × 2) lie inside `polygon` (m × 2, either winding): even-odd ray casting."""
    x, y = points[:, 0], points[:, 1]
    out = np.zeros(len(points), dtype=bool)
    for (xi, yi), (xj, yj) in zip(polygon, np.roll(polygon, 1, axis=0)):
        crosses = (yi > y) != (yj > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            out ^= crosses & (x < (xj - xi) * (y - yi) / (yj - yi) + xi)
    return out


def entered_on_path(tree: PathTree, polygons: Sequence[Optional[np.ndarray]]) -> np.ndarray:
    """places × units: some place of the path from the tree's root to the place lies inside the
    unit's polygon (False for a unit without one)."""
    hit = np.zeros((len(tree.xy), len(polygons)), dtype=bool)
    for j, polygon in enumerate(polygons):
        if polygon is not None and len(polygon) >= 3:
            hit[:, j] = inside(tree.xy, polygon)
    for level in tree.levels:
        hit[level] |= hit[tree.parent[level]]
    return hit


class ConstraintFeatures:
    """CONSTRAINT_FEATURES of the paths to a set of ends, for one clause's constraints."""

    def __init__(self, match: Callable[[str, str], float], threshold: float, through_radius: float,
                 pass_radius: float):
        self.match = match
        self.threshold = float(threshold)
        self.through = float(through_radius)
        self.pass_radius = float(pass_radius)

    def label_weights(self, landmark: str, labels: Sequence[str]) -> np.ndarray:
        """How much each label is the constraint's landmark: its relatedness, 0 below the threshold."""
        m = np.array([self.match(landmark, label) for label in labels], float)
        return np.where(m >= self.threshold, m, 0.0)

    def __call__(self, constraints: Sequence[PathConstraint], labels: Sequence[str], nodes: LandmarkNodes,
                 a: Along, tree: PathTree, at: np.ndarray, weights: np.ndarray, k: int) -> np.ndarray:
        """K × len(CONSTRAINT_FEATURES) × ends; `weights` are the particles' (summing to 1)."""
        out = np.zeros((k, len(CONSTRAINT_FEATURES), len(at)))
        polygons = None
        for constraint in constraints:
            if constraint.landmark is None:
                continue
            m = self.label_weights(constraint.landmark, labels)
            if not m.any():
                continue
            if polygons is None:
                entered = entered_on_path(tree, nodes.extents())[at]                       # ends × units
                polygons = np.concatenate([entered, np.zeros((len(at), 1), dtype=bool)], axis=1)
            group_m = m[nodes.group_label][:, None]                                        # groups × 1
            enters = polygons | (a.lateral < self.through)                                 # ends × units + 1
            near = enters | (a.lateral < self.pass_radius)
            beside = a.at_slot(np.where(near, a.side, 0.0), nearest_slot(a, a.lateral))      # ends × groups
            per_group = {"enters": a.of_groups(enters).any(axis=-1).T * group_m,
                         "near": a.of_groups(near).any(axis=-1).T * group_m, "side": beside.T * group_m}
            per_particle = {name: self._strongest(v, nodes) for name, v in per_group.items()}
            if constraint.side is not None:
                flip = -1.0 if constraint.negated else 1.0
                values = {"keep_side:agreement": np.clip(-SIDE_SIGN[constraint.side] * flip * per_particle["side"],
                                                         -1.0, 1.0)}
            else:
                kind = "avoid" if constraint.negated else "visit"
                values = {f"{kind}:enters": per_particle["enters"], f"{kind}:near": per_particle["near"]}
            for name, v in values.items():
                out[:, CONSTRAINT_FEATURES.index(name)] += grouped_moments(
                    v, weights, np.zeros(len(weights), dtype=int), 1, k)[:, 0]
        return out

    @staticmethod
    def _strongest(per_group: np.ndarray, nodes: LandmarkNodes) -> np.ndarray:
        """particles × ends: per particle, the largest magnitude over the labels' groups."""
        per_label = per_group[nodes.group_of]                                       # particles × labels × ends
        pick = np.argmax(np.abs(per_label), axis=1)[:, None, :]
        return np.take_along_axis(per_label, pick, axis=1)[:, 0, :]
