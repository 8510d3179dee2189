"""Robot observations in one particle: detection association, region cases, negative information.

Thesis §5.3 "Graph modifications from robot observations" (Eq. 5.12) and the observation
likelihood of Eq. 5.13: a detection is associated by label and Mahalanobis gating first with
observed nodes, then with hypothesized ones (which then become observed at the measured place),
else it is a new object; a hypothesized object inside the sensor footprint that was not
detected lowers the particle by the miss likelihood.

The detector model (`detector` in configs/mapper.yaml, bridge/detection.py) makes each of these
expect a real detector's faults: every object option is weighted by p(detect) at the detection
and by p(reported label | the node's label), a detection may also be a false one (density
false rate / footprint area), a new object's label is drawn from the labels that could have been
reported so, a miss costs the footprint test's own `miss_likelihood` or the detector's miss,
whichever happened, and, when the detector makes false detections, an observed object the
robot looks at and does not see lowers its particle too (so a false object fades), by the miss
expected over where the object may be relative to the robot (not at its feet, not beyond the
view's edge). When the detector misses, a hypothesized object looked through is not pruned here
but left to grounding.rehypothesize. A perfect detector (every rate zero) leaves all of it as in
§5.3 alone.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass
from typing import Optional

import gtsam
import numpy as np
from gtsam.symbol_shorthand import X
from matplotlib.path import Path as Polygon

from bridge.detection import DetectorModel

from .footprint import Footprint
from .particles import HYPOTHESIZED, OBSERVED, Node, Particle, Track, rotation, same_label

NEW = "new"
FALSE = "false"
MIN_DETECT = 1e-3   # p(detect) of a detection that was made, at least (a model's clip at 1 is no certainty)


@dataclass(frozen=True)
class Assignment:
    """What one detection is in one particle: an observed node (by key), a hypothesized node, a new
    object (of `label`, the reported one unless the detector confuses labels), or a false detection."""

    kind: str                  # OBSERVED | HYPOTHESIZED | NEW | FALSE
    node_id: Optional[str] = None
    key: Optional[int] = None
    label: Optional[str] = None


def detector_of(config: dict) -> DetectorModel:
    return DetectorModel.from_dict(config["detector"], "mapper config detector")


@dataclass(frozen=True)
class Expected:
    """What the detector model says of one detection, the same in every particle: p(detect) where
    it was seen, and the density (per m²) of false detections of its label."""

    detect: float
    false_density: float


def expectations(obs, model: DetectorModel) -> Optional[list[Expected]]:
    """Per detection of `obs`, or None for a perfect detector (nothing to weigh)."""
    if model.perfect:
        return None
    sensor = obs.sensor
    area = None if sensor is None else sensor.fov / 2 * max(sensor.range ** 2 - model.min_range ** 2, 1e-9)
    out = []
    for d in obs.detections:   # it was detected: p(detect) is not zero there, whatever the model's clip says
        miss = model.miss_rate if sensor is None else float(model.miss(d.x, d.y, sensor.range, sensor.fov, near=False))
        out.append(Expected(max(1.0 - miss, MIN_DETECT), 0.0 if area is None else model.false_rate_of(d.label) / area))
    return out


@dataclass(frozen=True)
class Motion:
    """A step's odometry and detections in the form the motion and sensor models use: the same
    for every Track, so built once per observation. `detections` are (label, (x, y), (-y, x),
    sensor covariance) in the robot frame."""

    step: gtsam.Pose2
    adjoint: np.ndarray        # of the inverse step: carries a covariance through the step
    noise: np.ndarray          # odometry covariance
    detections: tuple

    @classmethod
    def of(cls, obs) -> "Motion":
        odo = obs.odometry
        step = gtsam.Pose2(odo.dx, odo.dy, odo.dtheta)
        dets = tuple((d.label, np.array([d.x, d.y]), np.array([-d.y, d.x]), np.diag(np.square(d.sigma)))
                     for d in obs.detections)
        return cls(step, step.inverse().AdjointMap(), np.diag(np.square(odo.sigma)), dets)


def predict_pose(track: Track, motion: Motion) -> tuple[gtsam.Pose2, np.ndarray]:
    """The motion step of Eq. 5.10: X(k+1) = X(k) ⊕ u with its propagated 3x3 covariance."""
    cov = motion.adjoint @ track.pose_cov() @ motion.adjoint.T + motion.noise
    return track.pose().compose(motion.step), cov


def detections_in_map(pose: gtsam.Pose2, pose_cov: np.ndarray, motion: Motion) -> list[tuple]:
    """The step's robot-frame detections as (label, map-frame point, covariance): sensor + pose uncertainty."""
    rot = rotation(pose.theta())
    out = []
    for label, xy, perp, sensor_cov in motion.detections:
        point = np.asarray(pose.transformFrom(xy), dtype=float)
        jac = np.hstack([rot, (rot @ perp)[:, None]])
        out.append((label, point, rot @ sensor_cov @ rot.T + jac @ pose_cov @ jac.T))
    return out


def bearing_range_noise(x: float, y: float, sigma) -> gtsam.noiseModel.Base:
    """First-order propagation of a robot-frame (x, y) sigma into (bearing, range)."""
    r2 = x * x + y * y
    r = math.sqrt(r2)
    jac = np.array([[-y / r2, x / r2], [x / r, y / r]])
    return gtsam.noiseModel.Gaussian.Covariance(jac @ np.diag(np.square(sigma)) @ jac.T)


def _gaussian(d: np.ndarray, s: np.ndarray, gate: float) -> list[Optional[float]]:
    """Gaussian density of offsets `d` (..., 2) under covariances `s` (..., 2, 2), flattened, None
    outside the Mahalanobis gate. One stacked solve and determinant: the same LAPACK calls per
    matrix as one at a time, so the same numbers."""
    d2 = np.vecdot(d, np.linalg.solve(s, d[..., None])[..., 0])
    dets = np.linalg.det(s)
    return [math.exp(-0.5 * float(q)) / (2 * math.pi * math.sqrt(float(det))) if q <= gate else None
            for q, det in zip(d2.ravel(), dets.ravel())]


def _densities(means: np.ndarray, covs: np.ndarray, z: np.ndarray, z_cov: np.ndarray, gate: float
               ) -> list[Optional[float]]:
    """The density of one detection at each of n nodes ((n, 2) means, (n, 2, 2) covariances)."""
    return _gaussian(z - means, covs + z_cov, gate) if len(means) else []


def observed_candidates(track: Track, detections: list[tuple], gate: float, model: DetectorModel
                        ) -> list[list[tuple[int, float]]]:
    """Per detection (label, z, z_cov), the (key, density) of the observed objects gating it: shared
    by a Track's particles. Objects of a label the detector may report as `label` are candidates
    too, their density times p(`label` reported | their label): a mislabel is a soft association.
    The detections of a label are gated against the objects of each source label in one stack."""
    out: list[list[tuple[int, float]]] = [[] for _ in detections]
    by_label: dict[str, list[int]] = {}
    for j, (label, _, _) in enumerate(detections):
        by_label.setdefault(label, []).append(j)
    for label, js in by_label.items():
        z = np.array([detections[j][1] for j in js])
        z_cov = np.array([detections[j][2] for j in js])
        for source in model.sources(label):
            keys, means, covs = track.objects_of(source)
            if not keys:
                continue
            p, n = model.reported(source, label), len(keys)
            dens = _gaussian(z[:, None, :] - means[None], covs[None] + z_cov[:, None], gate)
            for row, j in enumerate(js):
                out[j] += [(key, density * p) for key, density in zip(keys, dens[row * n:(row + 1) * n])
                           if density is not None]
    return out


def draw_index(rng: np.random.Generator, weights: np.ndarray) -> int:
    """An index drawn in proportion to `weights` (> 0 in sum): the draw `rng.choice(n, p=w / Σw)`
    makes, one uniform searched in the normalized cumulative sum, so the same index and stream,
    without its argument checks, which cost more than the draw (made per detection and particle)."""
    total = weights.sum()
    if not (total > 0 and np.isfinite(total)):
        raise ValueError(f"weights: need a positive finite sum to draw from, got {weights.tolist()}")
    cdf = (weights / total).cumsum()
    cdf /= cdf[-1]
    return int(cdf.searchsorted(rng.random(), side="right"))


def associate(particle: Particle, detections: list[tuple], observed: list[list[tuple[int, float]]],
              config: dict, rng: np.random.Generator, model: DetectorModel,
              expected: Optional[list[Expected]] = None) -> tuple[list[Assignment], float]:
    """Sample an association per detection (observed first, then hypothesized); log p(z | S).

    `detections` are (label, z, z_cov) in the map frame, `observed` their observed candidates,
    `expected` the detector model's terms per detection (None: a perfect detector). Each
    association is sampled in proportion to its density (§5.3: a grounding is sampled per
    observation), a false detection among them when the detector makes any, and the particle is
    weighted by the sum of the densities.
    """
    gate = config["association"]["gate_chi2"]
    sigma = config["noise"]["hypothesis_sigma"]
    taken: set = set()
    out, log_lik = [], 0.0
    for j, ((label, z, z_cov), candidates) in enumerate(zip(detections, observed)):
        options = [(Assignment(OBSERVED, key=key), d) for key, d in candidates if key not in taken]
        if not options:
            sources = model.sources(label)
            hyps = [node for node in particle.nodes.values()
                    if node.key is None and node.kind == "object" and node.tag in sources and node.id not in taken]
            if hyps:
                marginals = [particle.marginal(node.id, sigma) for node in hyps]
                densities = _densities(np.array([m for m, _ in marginals]), np.array([c for _, c in marginals]),
                                       z, z_cov, gate)
                options = [(Assignment(HYPOTHESIZED, node_id=node.id, label=node.label),
                            node.existence * density * model.reported(node.tag, label))
                           for node, density in zip(hyps, densities) if density is not None]
        if expected is not None:   # the object options need the detector to have seen it; or it is a false one
            detect, false_density = expected[j].detect, expected[j].false_density
            options = [(a, detect * d) for a, d in options] or \
                [(Assignment(NEW), detect * config["association"]["new_object_density"])]
            options += [(Assignment(FALSE), false_density)] if false_density > 0 else []
        if options:
            dens = np.array([d for _, d in options])
            chosen = options[draw_index(rng, dens)][0]
            if chosen.kind in (OBSERVED, HYPOTHESIZED):
                taken.add(chosen.key if chosen.kind == OBSERVED else chosen.node_id)
            out.append(chosen)
            log_lik += math.log(dens.sum())
        else:
            out.append(Assignment(NEW))
            log_lik += math.log(config["association"]["new_object_density"])
    return [_labelled(a, label, model, rng) for a, (label, _, _) in zip(out, detections)], log_lik


def _labelled(assignment: Assignment, reported: str, model: DetectorModel, rng: np.random.Generator) -> Assignment:
    """A new object's label: the reported one, or one the detector confuses with it, drawn in
    proportion to p(reported | label) (each label equally likely a priori)."""
    if assignment.kind != NEW:
        return assignment
    sources = model.sources(reported)
    if len(sources) == 1:
        return Assignment(NEW, label=reported)
    p = np.array([model.reported(s, reported) for s in sources])
    index = draw_index(rng, p)
    return Assignment(NEW, label=reported if index == 0 else sources[index])


CURRENT = -1   # index of the region the robot is in, among a step's region observations


def extent_in_map(pose: gtsam.Pose2, polygon) -> np.ndarray:
    return np.asarray([pose.transformFrom(np.asarray(v, dtype=float)) for v in polygon], dtype=float)


def region_case(track: Track, position: np.ndarray, region) -> tuple:
    """The three cases of §5.3 for the region the robot is in: ("same", key), ("revisit", key), ("new",)."""
    current = track.current_region
    if not region.transition and current is not None and same_label(track.regions[current][0], region.label):
        return ("same", current)
    for key, (label, extent) in track.regions.items():
        if same_label(label, region.label) and extent is not None and Polygon(extent).contains_point(position):
            return ("revisit", key)
    return ("new",)


def region_cases(track: Track, pose: gtsam.Pose2, obs) -> tuple:
    """((index, case), ...) for this step's regions: CURRENT for `obs.region`, i for `obs.regions[i]`.

    `obs.regions` (a known map revealing every region) are matched to a known region of the
    same label containing their centroid, else new; the one the robot stands in is `obs.region`.
    """
    here = np.array([pose.x(), pose.y()])
    out = []
    if obs.region is not None:
        out.append((CURRENT, region_case(track, here, obs.region)))
    for i, r in enumerate(obs.regions or []):
        if r.extent is None:
            continue
        polygon = extent_in_map(pose, r.extent)
        if obs.region is not None and same_label(r.label, obs.region.label) and Polygon(polygon).contains_point(here):
            continue
        centroid = polygon.mean(axis=0)
        known = [key for key, (label, extent) in track.regions.items()
                 if same_label(label, r.label) and extent is not None and Polygon(extent).contains_point(centroid)]
        out.append((i, ("same", known[0]) if known else ("new",)))
    return tuple(out)


_NODES, _WEIGHTS = np.array([-math.sqrt(3.0), 0.0, math.sqrt(3.0)]), np.array([1 / 6, 2 / 3, 1 / 6])
HERMITE = np.stack(np.meshgrid(_NODES, _NODES, indexing="ij"), axis=-1).reshape(-1, 2)   # 3×3 Gauss-Hermite
HERMITE_WEIGHTS = np.outer(_WEIGHTS, _WEIGHTS).ravel()                                  # points of N(0, I)


def miss_factor(base: float, footprint: Footprint, mean: np.ndarray, model: DetectorModel,
                cov: Optional[np.ndarray] = None) -> float:
    """p(no detection | an object at `mean` inside the footprint): the footprint test was wrong
    (`base`, the pose and line of sight are estimates) or the detector missed it. With `cov`, the
    object's place relative to the robot is uncertain: the detector's miss is its expectation
    over that Gaussian (3×3 Gauss-Hermite points, each missed for sure outside the footprint or
    nearer than the minimum range), so an object the estimate puts at the edge of the view or at
    the robot's feet is not taken for missed."""
    if model.perfect:
        return base
    if cov is None:
        x, y = footprint.local(mean)
        miss = float(model.miss(x[0], y[0], footprint.range, footprint.fov))
    else:
        values, vectors = np.linalg.eigh(0.5 * (cov + np.transpose(cov)))
        root = vectors * np.sqrt(np.clip(values, 0.0, None))
        miss = float(HERMITE_WEIGHTS @ footprint.missed(np.asarray(mean, dtype=float) + HERMITE @ root.T, model))
    return base + (1.0 - base) * miss


_RELATIVE: "weakref.WeakKeyDictionary[Track, dict]" = weakref.WeakKeyDictionary()


def relative_cov(particle: Particle, key: int) -> np.ndarray:
    """Map-frame covariance of an observed object's place relative to the robot now, from the
    joint marginal of the robot's keyframe and the object (an object placed from an uncertain
    pose is uncertain with it, not relative to it), the keyframe carried to the robot by its
    offset. Once per Track (never modified once built) and object."""
    track = particle.track
    cache = _RELATIVE.setdefault(track, {})
    if key not in cache:
        base = X(track.base)
        joint = track.isam.jointMarginalCovariance(gtsam.KeyVector([base, key]))
        adj = track.offset.inverse().AdjointMap()
        pose_pose = adj @ joint.at(base, base) @ adj.T + track.offset_cov
        pose_point = adj @ joint.at(base, key)
        pose = track.pose()
        rot = rotation(pose.theta())
        ahead = rot.T @ (track.point(key) - np.array([pose.x(), pose.y()]))   # the object in the robot's frame
        d_pose = np.array([[-1.0, 0.0, ahead[1]], [0.0, -1.0, -ahead[0]]])   # ... by the pose's tangent
        d_point = rot.T                                                       # ... by the object's place
        cross = d_pose @ pose_point @ d_point.T
        cov = d_pose @ pose_pose @ d_pose.T + cross + cross.T + d_point @ joint.at(key, key) @ d_point.T
        cache[key] = rot @ cov @ rot.T
    return cache[key]


def overlap_likelihood(track: Track, pose: gtsam.Pose2, obs, cases: tuple, config: dict) -> float:
    """§5.3 region observations: "a low likelihood to new regions that overlap with a previously
    traversed region". log `region_overlap_likelihood` for each new region of this step whose
    extent lies at least `region_overlap_fraction` inside the extents already traversed (a share,
    so the sliver two neighbouring rooms share under pose error does not count)."""
    neg = config["negative_information"]
    old = [Polygon(extent) for _, extent in track.regions.values() if extent is not None]
    log_lik = 0.0
    for index, case in cases if old else ():
        region = obs.region if index == CURRENT else obs.regions[index]
        if case[0] != "new" or not region.extent:
            continue
        polygon = extent_in_map(pose, region.extent)
        (x0, y0), (x1, y1) = polygon.min(axis=0), polygon.max(axis=0)
        grid = np.stack(np.meshgrid(np.linspace(x0, x1, 16), np.linspace(y0, y1, 16)), axis=-1).reshape(-1, 2)
        inside = grid[Polygon(polygon).contains_points(grid)]
        if len(inside) and np.mean(np.any([o.contains_points(inside) for o in old], axis=0)) \
                >= neg["region_overlap_fraction"]:
            log_lik += math.log(neg["region_overlap_likelihood"])
    return log_lik


def negative_information(particle: Particle, footprint: Optional[Footprint], region_extent: Optional[np.ndarray],
                         region_label: Optional[str], matched: set, config: dict,
                         model: Optional[DetectorModel] = None, detected: frozenset = frozenset()) -> float:
    """Eq. 5.13 negative information: misses lower the weight; nodes below the floor are pruned.

    An object is missed when its mean is inside this step's footprint (range, fov, line of
    sight) and no detection was associated with it (`matched` node ids, `detected` keys of
    observed ones); a hypothesized region of another label is missed when its mean lies inside
    the region the robot observes itself to be in. With a detector that makes false detections,
    an observed object missed so lowers the particle too (by the miss expected over where it may
    be relative to the robot, `miss_factor`): it may be a false one. With one that
    misses, a hypothesized object below the floor stays for `grounding.rehypothesize`.
    """
    neg = config["negative_information"]
    sigma = config["noise"]["hypothesis_sigma"]
    model = model or detector_of(config)
    log_lik = 0.0
    if model.false_rate > 0 and footprint is not None:
        unseen = [n for n in particle.nodes.values() if n.key is not None and n.kind == "object"
                  and n.key not in detected and n.id not in matched]
        means = np.array([particle.track.point(n.key) for n in unseen]).reshape(-1, 2)
        inside = footprint.contains(means) if len(means) else []
        for node, mean, hit in zip(unseen, means, inside):
            if hit:
                log_lik += math.log(miss_factor(neg["miss_likelihood"], footprint, mean, model,
                                                relative_cov(particle, node.key)))
    extent = None if region_extent is None else Polygon(region_extent)
    todo = [n for n in particle.nodes.values() if n.key is None and n.id not in matched]
    inside = _in_footprint(particle, todo, footprint)
    for i, node in enumerate(todo):
        if node.id not in particle.nodes:   # pruned earlier in this loop
            continue
        if inside is None:                  # a prune re-anchored what hung from it: means again
            inside = _in_footprint(particle, todo[i:], footprint, offset=i)
        if node.kind == "object":
            missed, mean = inside[i]
            factor = miss_factor(neg["miss_likelihood"], footprint, mean, model) if missed else 1.0
        else:
            missed = (extent is not None and not same_label(node.label, region_label)
                      and extent.contains_point(particle.mean(node.id)))
            factor = neg["region_miss_likelihood"]
        if missed:
            node.existence *= factor
            log_lik += math.log(factor)
            if node.existence < neg["prune_floor"] and not replaceable(node, model):
                particle.remove(node.id, sigma)
                inside = None
    return log_lik


def replaceable(node: Node, model: DetectorModel) -> bool:
    """Whether a hypothesized object looked through is placed again (grounding.rehypothesize)
    rather than pruned: the detector misses, so the object the language names may be where the
    robot has looked, or where it has not yet."""
    return model.miss_rate > 0 and node.kind == "object" and node.placement is not None


def _in_footprint(particle: Particle, nodes: list[Node], footprint: Optional[Footprint], offset: int = 0
                  ) -> dict[int, tuple[bool, np.ndarray]]:
    """Whether each object node's mean lies in the footprint, and the mean: one footprint test for
    all of them (the same numbers as one at a time), by the node's index from `offset`."""
    objects = [(offset + i, particle.mean(n.id)) for i, n in enumerate(nodes) if n.kind == "object"]
    if not objects:
        return {}
    means = np.array([m for _, m in objects])
    inside = footprint.contains(means) if footprint is not None else np.zeros(len(means), dtype=bool)
    return {i: (bool(hit), mean) for (i, mean), hit in zip(objects, inside)}
