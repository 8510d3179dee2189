"""Map particles (thesis Eq. 5.9): a sampled topology, a Gaussian metric map, a log weight.

The metric map of the observed structure (robot Pose2 chain X(k), observed objects L(j) and
region centroids R(j)) is a GTSAM ISAM2 held in a `Track`. Particles whose observed structure
is identical hold the same Track; a Track is never modified once built — an update copies it
(`gtsam.ISAM2(other)`, ~0.1 ms) and extends the copy, or, for the last update from it in a fold,
extends its ISAM2 itself and keeps its own estimate and caches — so a resampled copy of a
particle is independent of its original (copy on write).

A hypothesized node is not in the ISAM2: it hangs from one anchor (a node or a robot pose) by
one sampled constraint, a linear Point2 offset with isotropic noise. For such a leaf the
marginal is exactly anchor marginal + offset, covariance anchor covariance + constraint
covariance, so it needs no re-solve (§5.3, "samples a new metric constraint for the edge").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Optional

import gtsam
import numpy as np
from gtsam.symbol_shorthand import X

OBSERVED, HYPOTHESIZED = "observed", "hypothesized"
POSE_CHR = gtsam.Symbol(X(0)).chr()
SYMBOL_INDEX_BITS = 56                # a gtsam Symbol key is chr << 56 | index


def tag(label: str) -> str:
    """The form labels are compared in: case and spacing do not make a different label."""
    return " ".join(label.lower().split())


def same_label(a: str, b: str) -> bool:
    return tag(a) == tag(b)


def rotation(theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


@dataclass(frozen=True)
class Placement:
    """How a hypothesized node was sampled: its relation to `other` as the robot saw it then.

    `inverse` marks a ground placed from its (known) figure. Kept so the node can be re-sampled
    when `other` becomes observed (§5.3, region observations: "resample the location of
    hypothesized regions with a spatial relation to the new region").
    """

    relation: str
    other: str
    speaker: tuple[float, float, float]
    inverse: bool = False


@dataclass
class Node:
    id: str
    kind: str                          # "object" | "region"
    label: str
    key: Optional[int] = None          # GTSAM key in the Track once observed
    anchor: Optional[str] = None       # hypothesized: id of the node it hangs from, or "X<k>" for a pose
    offset: Optional[np.ndarray] = None  # hypothesized: map-frame offset from the anchor
    placement: Optional[Placement] = None
    existence: float = 1.0             # hypothesized: survives misses until it drops below the floor
    tag: str = field(init=False)

    def __post_init__(self):
        self.tag = tag(self.label)

    @property
    def status(self) -> str:
        return OBSERVED if self.key is not None else HYPOTHESIZED


class Track:
    """The ISAM2 over the observed structure plus what the filter needs to read from it."""

    def __init__(self, isam: gtsam.ISAM2, poses: int, landmarks: int, objects: dict[int, str],
                 regions: dict[int, tuple[str, Optional[np.ndarray]]], current_region: Optional[int],
                 relinearize: float):
        self._isam: Optional[gtsam.ISAM2] = isam
        self._handed: Optional[tuple[gtsam.ISAM2, int]] = None   # (the ISAM2 given away, our factor count)
        self.relinearize = relinearize      # ISAM2 relinearization threshold (to rebuild the solver)
        self.poses = poses                  # X(0) .. X(poses-1)
        self.landmarks = landmarks          # next landmark index (L and R share the counter)
        self.objects = objects              # L key → label tag
        self.regions = regions              # R key → (label, extent polygon in map frame or None)
        self.current_region = current_region
        self.estimate = isam.calculateEstimate()
        # where the robot is: keyframe X(base) composed with `offset` (identity when it is X(base));
        # `measured[(k, key)]` counts the detection factors from keyframe k on landmark `key`
        self.base, self.offset, self.offset_cov = poses - 1, gtsam.Pose2(), np.zeros((3, 3))
        self.measured: dict[tuple[int, int], int] = {}
        self.updates = 0
        self.keyframed = True               # this update made a new keyframe (so a new footprint)
        self._cov: dict[int, np.ndarray] = {}
        self._of_tag: dict[str, tuple] = {}
        self.views: dict = {}               # cache for read-only views of observed nodes (core.Mapper)

    @classmethod
    def start(cls, noise: dict) -> "Track":
        """X(0) at the origin: the map frame is the robot's start pose."""
        graph = gtsam.NonlinearFactorGraph()
        values = gtsam.Values()
        prior = gtsam.noiseModel.Diagonal.Sigmas(np.asarray(noise["prior_pose_sigma"], dtype=float))
        graph.add(gtsam.PriorFactorPose2(X(0), gtsam.Pose2(0, 0, 0), prior))  # the start pose defines the map frame
        values.insert(X(0), gtsam.Pose2(0, 0, 0))
        isam = _solver(noise["isam_relinearize_threshold"])
        isam.update(graph, values)
        return cls(isam, 1, 0, {}, {}, None, noise["isam_relinearize_threshold"])

    @property
    def isam(self) -> gtsam.ISAM2:
        """The solver; rebuilt from this Track's factors if it was handed to a child (`extended`)."""
        if self._isam is None:
            self._isam = _rebuilt(self._factors(), self.estimate, self.relinearize)
            self._handed = None
        return self._isam

    def _factors(self) -> gtsam.NonlinearFactorGraph:
        if self._isam is not None:
            return self._isam.getFactorsUnsafe()
        isam, count = self._handed   # a solver only appends: our factors are its first `count`
        factors, ours = isam.getFactorsUnsafe(), gtsam.NonlinearFactorGraph()
        for i in range(count):
            ours.push_back(factors.at(i))
        return ours

    def extended(self, graph: gtsam.NonlinearFactorGraph, values: gtsam.Values, poses: int, landmarks: int,
                 objects: dict, regions: dict, current_region: Optional[int], measured: dict,
                 at: Optional[tuple[int, gtsam.Pose2, np.ndarray]] = None, hand_over: bool = False) -> "Track":
        """A new Track: a copy of this ISAM2 with the factors added (this one is left as it was).

        `at` = (keyframe, offset, offset covariance) when the robot stays on an existing keyframe.
        `hand_over`: the last Track built from this one in a fold takes the ISAM2 itself, not a
        copy (copying and freeing it cost more than the update; the result is the same). This
        Track keeps its estimate and cached marginals, so what it shows is unchanged; only if it
        is extended or queried for a new marginal again (a fold that failed after its solves) is
        its solver rebuilt from its factors, equal to the original to round-off (as on restore)."""
        if hand_over:
            isam = self.isam
            self._handed, self._isam = (isam, isam.getFactorsUnsafe().size()), None
        else:
            isam = gtsam.ISAM2(self.isam)
        isam.update(graph, values)
        new = Track(isam, poses, landmarks, objects, regions, current_region, self.relinearize)
        new.measured, new.updates, new.keyframed = measured, self.updates + 1, at is None
        if at is not None:
            new.base, new.offset, new.offset_cov = at
        return new

    def nearest_keyframe(self, pose: gtsam.Pose2, radius: float, angle: float) -> Optional[int]:
        """The keyframe closest to `pose` within `radius` metres and `angle` radians, if any (§3.2 places)."""
        best, best_d = None, radius
        for k in range(self.poses):
            other = self.estimate.atPose2(X(k))
            d = math.hypot(other.x() - pose.x(), other.y() - pose.y())
            turn = abs((other.theta() - pose.theta() + math.pi) % (2 * math.pi) - math.pi)
            if d <= best_d and turn <= angle:
                best, best_d = k, d
        return best

    def __getstate__(self) -> dict:
        """Pickle the factors and the estimate: an ISAM2 does not pickle."""
        state = {k: v for k, v in self.__dict__.items() if k not in ("_isam", "_handed")}
        state["isam"] = self._factors()
        return state

    def __setstate__(self, state: dict) -> None:
        """Rebuild the solver from the factors, linearized at the pickled estimate.

        The estimate and cached covariances are the pickled ones, so the views are bit-identical;
        the rebuilt ISAM2 agrees with the original to round-off, which is why the daemon continues
        from the restored copy of each snapshot it writes (mapper/persist.py)."""
        graph = state.pop("isam")
        self.__dict__.update({"_of_tag": {}, **state})
        self._isam, self._handed = _rebuilt(graph, self.estimate, self.relinearize), None

    def inherit_covariances(self, parent: "Track", measured: set) -> None:
        """Take the parent's landmark covariances for landmarks not measured in this update.

        An approximation (information elsewhere changes them, if little): a marginal costs more
        as the pose chain grows, and the mapper recomputes all of them every
        `noise.covariance_refresh` updates and the measured ones every time.
        """
        for key, cov in parent._cov.items():
            if key not in measured and key >> SYMBOL_INDEX_BITS != POSE_CHR:   # gtsam.Symbol(key).chr()
                self._cov[key] = cov

    def pose(self, k: Optional[int] = None) -> gtsam.Pose2:
        """X(k), or the robot now (its keyframe composed with the offset) when k is None."""
        if k is None:
            return self.estimate.atPose2(X(self.base)).compose(self.offset)
        return self.estimate.atPose2(X(k))

    def pose_cov(self, k: Optional[int] = None) -> np.ndarray:
        """3x3 marginal of X(k), or of the robot now, in its tangent space (body-frame x, y, theta)."""
        key = X(self.base if k is None else k)
        if key not in self._cov:
            self._cov[key] = self.isam.marginalCovariance(key)
        if k is not None or self.base == self.poses - 1 and not self.offset_cov.any():
            return self._cov[key]
        adj = self.offset.inverse().AdjointMap()
        return adj @ self._cov[key] @ adj.T + self.offset_cov

    def point(self, key: int) -> np.ndarray:
        return np.asarray(self.estimate.atPoint2(key), dtype=float)

    def point_cov(self, key: int) -> np.ndarray:
        if key not in self._cov:
            self._cov[key] = self.isam.marginalCovariance(key)
        return self._cov[key]

    def objects_of(self, label_tag: str) -> tuple[list[int], np.ndarray, np.ndarray]:
        """The observed objects of a label: keys, (n, 2) means, (n, 2, 2) covariances, stacked
        once per Track for association (its particles' detections all gate against them)."""
        if label_tag not in self._of_tag:
            keys = [key for key, other in self.objects.items() if other == label_tag]
            self._of_tag[label_tag] = (keys, np.array([self.point(k) for k in keys]).reshape(-1, 2),
                                       np.array([self.point_cov(k) for k in keys]).reshape(-1, 2, 2))
        return self._of_tag[label_tag]


def _solver(relinearize: float) -> gtsam.ISAM2:
    params = gtsam.ISAM2Params()
    params.setRelinearizeThreshold(relinearize)
    return gtsam.ISAM2(params)


def _rebuilt(factors: gtsam.NonlinearFactorGraph, estimate: gtsam.Values, relinearize: float) -> gtsam.ISAM2:
    isam = _solver(relinearize)
    isam.update(factors, estimate)
    return isam


@dataclass
class Particle:
    nodes: dict[str, Node]
    track: Track
    log_weight: float = 0.0
    edges: list[tuple[str, str, str]] = field(default_factory=list)  # (figure, ground, relation)
    next_hypothesis: int = 0

    def copy(self) -> "Particle":
        """An independent particle: its own topology, the same (immutable) Track.

        Observed nodes are never modified (only hypothesized ones are converted, moved, weakened
        or pruned, and those are copied), so copies share them.
        """
        nodes = {k: (n if n.key is not None else replace(n)) for k, n in self.nodes.items()}
        return Particle(nodes, self.track, self.log_weight, list(self.edges), self.next_hypothesis)

    def hypothesis_id(self) -> str:
        self.next_hypothesis += 1
        return f"h{self.next_hypothesis - 1}"

    def of_label(self, label: str, kind: Optional[str] = None) -> list[Node]:
        t = tag(label)
        return [n for n in self.nodes.values() if n.tag == t and (kind is None or n.kind == kind)]

    def marginal(self, node_id: str, sigma: float) -> tuple[np.ndarray, np.ndarray]:
        """Mean and covariance (map frame) of a node; `sigma` is the hypothesis constraint sd."""
        if node_id.startswith("X") and node_id not in self.nodes:
            k = int(node_id[1:])
            pose = self.track.pose(k)
            rot = rotation(pose.theta())
            return np.array([pose.x(), pose.y()]), rot @ self.track.pose_cov(k)[:2, :2] @ rot.T
        node = self.nodes[node_id]
        if node.key is not None:
            return self.track.point(node.key), self.track.point_cov(node.key)
        mean, cov = self.marginal(node.anchor, sigma)
        return mean + node.offset, cov + sigma ** 2 * np.eye(2)

    def mean(self, node_id: str) -> np.ndarray:
        """A node's map-frame mean alone, the same sums as `marginal`'s: a reader of positions
        (misses, placements) does not pay for a covariance (an ISAM2 marginal) it never reads."""
        if node_id.startswith("X") and node_id not in self.nodes:
            pose = self.track.pose(int(node_id[1:]))
            return np.array([pose.x(), pose.y()])
        node = self.nodes[node_id]
        if node.key is not None:
            return self.track.point(node.key)
        return self.mean(node.anchor) + node.offset

    def extent(self, node_id: str) -> Optional[np.ndarray]:
        node = self.nodes.get(node_id)
        if node is None or node.key is None or node.kind != "region":
            return None
        return self.track.regions[node.key][1]

    def remove(self, node_id: str, sigma: float) -> None:
        """Prune a node; nodes hanging from it keep their place, re-anchored to its anchor."""
        gone = self.nodes.pop(node_id)
        for node in self.nodes.values():
            if node.anchor == node_id:
                node.anchor = gone.anchor
                node.offset = node.offset + gone.offset
        self.edges = [e for e in self.edges if node_id not in e[:2]]
