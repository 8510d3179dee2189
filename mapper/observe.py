"""Robot observations in one particle: detection association, region cases, negative information.

Thesis §5.3 "Graph modifications from robot observations" (Eq. 5.12) and the observation
likelihood of Eq. 5.13: a detection is associated by label and Mahalanobis gating first with
observed nodes, then with hypothesized ones (which then become observed at the measured place),
else it is a new object; a hypothesized object inside the sensor footprint that was not
detected lowers the particle by the miss likelihood.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import gtsam
import numpy as np
from matplotlib.path import Path as Polygon

from .footprint import Footprint
from .particles import HYPOTHESIZED, OBSERVED, Particle, Track, rotation, same_label, tag

NEW = "new"


@dataclass(frozen=True)
class Assignment:
    """What one detection is in one particle: an observed node (by key), a hypothesized node, or new."""

    kind: str                  # OBSERVED | HYPOTHESIZED | NEW
    node_id: Optional[str] = None
    key: Optional[int] = None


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


def _densities(means: np.ndarray, covs: np.ndarray, z: np.ndarray, z_cov: np.ndarray, gate: float
               ) -> list[Optional[float]]:
    """Gaussian density of a detection at each of n nodes ((n, 2) means, (n, 2, 2) covariances),
    None outside the Mahalanobis gate. One stacked solve and determinant: the same LAPACK calls
    per node as one at a time, so the same numbers."""
    if not len(means):
        return []
    s = covs + z_cov
    d = z - means
    d2 = np.vecdot(d, np.linalg.solve(s, d[..., None])[..., 0])
    dets = np.linalg.det(s)
    return [math.exp(-0.5 * float(q)) / (2 * math.pi * math.sqrt(float(det))) if q <= gate else None
            for q, det in zip(d2, dets)]


def observed_candidates(track: Track, z: np.ndarray, z_cov: np.ndarray, label: str, gate: float
                        ) -> list[tuple[int, float]]:
    """(key, density) of the observed objects of `label` gating a detection: shared by a Track's particles."""
    keys, means, covs = track.objects_of(tag(label))
    return [(key, density) for key, density in zip(keys, _densities(means, covs, z, z_cov, gate))
            if density is not None]


def associate(particle: Particle, detections: list[tuple], observed: list[list[tuple[int, float]]],
              config: dict, rng: np.random.Generator) -> tuple[list[Assignment], float]:
    """Sample an association per detection (observed first, then hypothesized); log p(z | S).

    `detections` are (label, z, z_cov) in the map frame, `observed` their observed candidates.
    Each association is sampled in proportion to its density (§5.3: a grounding is sampled per
    observation), and the particle is weighted by the sum of the densities.
    """
    gate = config["association"]["gate_chi2"]
    sigma = config["noise"]["hypothesis_sigma"]
    taken: set = set()
    out, log_lik = [], 0.0
    for (label, z, z_cov), candidates in zip(detections, observed):
        options = [(Assignment(OBSERVED, key=key), d) for key, d in candidates if key not in taken]
        if not options:
            t = tag(label)
            hyps = [node for node in particle.nodes.values()
                    if node.key is None and node.kind == "object" and node.tag == t and node.id not in taken]
            if hyps:
                marginals = [particle.marginal(node.id, sigma) for node in hyps]
                densities = _densities(np.array([m for m, _ in marginals]), np.array([c for _, c in marginals]),
                                       z, z_cov, gate)
                options = [(Assignment(HYPOTHESIZED, node_id=node.id), node.existence * density)
                           for node, density in zip(hyps, densities) if density is not None]
        if options:
            dens = np.array([d for _, d in options])
            chosen = options[int(rng.choice(len(options), p=dens / dens.sum()))][0]
            taken.add(chosen.key if chosen.kind == OBSERVED else chosen.node_id)
            out.append(chosen)
            log_lik += math.log(dens.sum())
        else:
            out.append(Assignment(NEW))
            log_lik += math.log(config["association"]["new_object_density"])
    return out, log_lik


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


def negative_information(particle: Particle, footprint: Optional[Footprint], region_extent: Optional[np.ndarray],
                         region_label: Optional[str], matched: set, config: dict) -> float:
    """Eq. 5.13 negative information: misses lower the weight; nodes below the floor are pruned.

    An object is missed when its mean is inside this step's footprint (range, fov, line of
    sight) and no detection was associated with it; a hypothesized region of another label is
    missed when its mean lies inside the region the robot observes itself to be in.
    """
    neg = config["negative_information"]
    sigma = config["noise"]["hypothesis_sigma"]
    log_lik = 0.0
    for node in [n for n in particle.nodes.values() if n.key is None and n.id not in matched]:
        if node.id not in particle.nodes:   # pruned earlier in this loop
            continue
        mean, _ = particle.marginal(node.id, sigma)
        if node.kind == "object":
            missed, factor = footprint is not None and bool(footprint.contains(mean[None])[0]), neg["miss_likelihood"]
        else:
            missed = (region_extent is not None and not same_label(node.label, region_label)
                      and Polygon(region_extent).contains_point(mean))
            factor = neg["region_miss_likelihood"]
        if missed:
            node.existence *= factor
            log_lik += math.log(factor)
            if node.existence < neg["prune_floor"]:
                particle.remove(node.id, sigma)
    return log_lik
