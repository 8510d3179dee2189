"""The Rao-Blackwellized particle filter over semantic maps (thesis §5.3, Eq. 5.10–5.13).

Each fold reads as the thesis' three steps: `propose` topology modifications per particle
(association / grounding, Eq. 5.10–5.12), `update_metric` (one ISAM2 solve per distinct
observed structure, shared by the particles that have it), `reweight` (Eq. 5.13, in log
space) and `resample` (systematic, when the ESS falls below a fraction). Functions take and
return new particles; the inputs are never modified (a Track may hand its ISAM2 to the last
Track built from it, keeping all it shows: Track.extended), so a failed fold changes nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Optional

import gtsam
import numpy as np
from gtsam.symbol_shorthand import L, R, X

from . import grounding
from .footprint import Footprint, ObservedSpace
from .observe import (FALSE, HYPOTHESIZED, NEW, OBSERVED, Assignment, associate, bearing_range_noise,
                      CURRENT, Motion, detections_in_map, detector_of, expectations, extent_in_map,
                      negative_information, observed_candidates, overlap_likelihood, predict_pose, region_cases)
from .particles import Node, Particle, Track, tag


@dataclass
class Proposal:
    """One particle's sampled modification for an observation, and its log-likelihood."""

    particle: Particle
    assignments: list[Assignment]
    regions: tuple            # ((index, case), ...) from observe.region_cases
    log_lik: float
    pose: gtsam.Pose2         # the motion step's predicted pose (Eq. 5.10), computed once per Track

    def signature(self) -> tuple:
        """Equal for particles whose observed structure gets the same factors (they share a solve)."""
        dets = tuple(a.key if a.kind == OBSERVED else FALSE if a.kind == FALSE else (NEW, tag(a.label))
                     for a in self.assignments)
        return id(self.particle.track), dets, self.regions


def propose(particles: list[Particle], obs, config: dict, rng: np.random.Generator) -> list[Proposal]:
    """Eq. 5.10/5.12: the motion node, then a sampled association per detection and the region case
    (with its overlap likelihood, §5.3), under the detector model (mapper/observe.py)."""
    gate = config["association"]["gate_chi2"]
    motion = Motion.of(obs)
    model = detector_of(config)
    expected = expectations(obs, model)
    per_track: dict[int, tuple] = {}
    out = []
    for p in particles:
        if id(p.track) not in per_track:   # what depends on the observed structure only: once per Track
            pose, cov = predict_pose(p.track, motion)
            dets = detections_in_map(pose, cov, motion)
            observed = observed_candidates(p.track, dets, gate, model)
            cases = region_cases(p.track, pose, obs)
            overlap = overlap_likelihood(p.track, pose, obs, cases, config)
            per_track[id(p.track)] = (pose, dets, observed, cases, overlap)
        pose, dets, observed, regions, overlap = per_track[id(p.track)]
        assignments, log_lik = associate(p, dets, observed, config, rng, model, expected)
        out.append(Proposal(p, assignments, regions, log_lik + overlap, pose))
    return out


def _merge_extent(old: Optional[np.ndarray], new: np.ndarray) -> np.ndarray:
    """A region's extent grows as the robot sees more of it: the convex hull of both."""
    if old is None:
        return new
    hull = _convex_hull(np.vstack([old, new]))
    return hull if len(hull) >= 3 else new


def _convex_hull(points: np.ndarray) -> np.ndarray:
    """The convex hull's vertices, counter-clockwise (Andrew's monotone chain): Qhull's hull listed
    from another vertex (a point within round-off of an edge may stay). A region's extent has tens
    of points, for which Qhull's set-up costs more than the whole chain, once per Track and fold."""
    ordered = sorted(map(tuple, points.tolist()))

    def half(seq: list) -> list:
        out: list = []
        for p in seq:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (p[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half(ordered) + half(ordered[::-1]), dtype=float).reshape(-1, 2)


def _solve(track: Track, proposal: Proposal, obs, motion: Motion, config: dict, hand_over: bool
           ) -> tuple[Track, list[Optional[int]], list[tuple[int, int]]]:
    """Extend `track` with this step's factors (`hand_over`: the last solve from it, see Track.extended);
    returns the new Track, the new detection keys and the new (region index, key)s.

    First the bookkeeping: the keyframe X(k) the measurements hang from, the landmark each one is
    of, which detections still add a factor. Then the graph, one factor per measurement, and the
    ISAM2 update."""
    frame = _keyframe(track, proposal.pose, obs, config)
    objects = _object_keys(track, proposal, obs)
    detections, measured = _detection_factors(frame, objects.keys, obs, track.measured,
                                              config["keyframes"]["max_views"])
    regions = _region_keys(track, proposal, obs, track.landmarks + len(objects.new))

    Xbase, Xk = X(track.base), X(frame.index)     # the robot's keyframe, and the one this step measures from
    graph, values = gtsam.NonlinearFactorGraph(), gtsam.Values()
    if frame.new:
        odometry = track.offset.compose(motion.step)  # the robot's offset on its keyframe, then this step
        odometry_noise = gtsam.noiseModel.Diagonal.Sigmas(_step_sigma(track, motion))
        graph.add(gtsam.BetweenFactorPose2(Xbase, Xk, odometry, odometry_noise))  # odometry since the robot's keyframe
        values.insert(Xk, proposal.pose)
    for key, bearing, distance, detection_noise in detections:
        graph.add(gtsam.BearingRangeFactor2D(Xk, key, bearing, distance, detection_noise))  # an object seen from X(k)
    for key, point in objects.new.items():
        values.insert(key, point)
    centroid_sigma = np.asarray(config["noise"]["region_centroid_sigma"], dtype=float)
    centroid_noise = gtsam.noiseModel.Diagonal.Sigmas(centroid_sigma) if regions.centroids else None
    for key, centroid in regions.centroids.items():
        graph.add(gtsam.PriorFactorPoint2(key, centroid, centroid_noise))  # a new region's centroid, from its extent
        values.insert(key, centroid)

    # the ISAM2 update, on a copy of the Track's solver or on the solver handed over (Track.extended)
    new = track.extended(graph, values, track.poses + frame.new, track.landmarks + len(objects.new) + len(regions.new),
                         objects.tags, regions.tracked, regions.current, measured, frame.at, hand_over)
    _carry_over(track, new, objects.keys, regions.seen, config["noise"]["covariance_refresh"])
    return new, [key if key in objects.new else None for key in objects.keys], regions.new


@dataclass(frozen=True)
class Keyframe:
    """The robot pose X(index) a step's measurements hang from: a new one, or one the robot stays on
    with its pose relative to it (`offset`, covariance `offset_cov`)."""

    index: int
    offset: gtsam.Pose2 = gtsam.Pose2()
    offset_cov: Optional[np.ndarray] = None     # None: X(index) is new, the robot is on it

    @property
    def new(self) -> bool:
        return self.offset_cov is None

    @property
    def at(self) -> Optional[tuple[int, gtsam.Pose2, np.ndarray]]:
        """Track.extended's `at`: where the robot stays, or None for a new keyframe."""
        return None if self.new else (self.index, self.offset, self.offset_cov)

    def seen(self, det) -> tuple[float, float, list]:
        """A robot-frame detection as measured from the keyframe, its sigma grown by the offset's."""
        if self.new:
            return det.x, det.y, det.sigma
        x, y = self.offset.transformFrom(np.array([det.x, det.y]))
        sd = np.sqrt(np.diag(self.offset_cov))
        grow = math.hypot(max(sd[0], sd[1]), math.hypot(det.x, det.y) * sd[2])
        return float(x), float(y), [math.hypot(s, grow) for s in det.sigma]


def _keyframe(track: Track, pose: gtsam.Pose2, obs, config: dict) -> Keyframe:
    """Where this step's measurements hang.

    With `keyframes.radius` > 0 the robot stays on an existing keyframe within the radius and
    heading `angle` of its new pose, so poses grow with the places visited, not with time; its
    pose relative to the keyframe is taken from the estimate, with this step's odometry noise.
    A region observation, or a detection too close to the keyframe to have a bearing from it,
    makes a new keyframe."""
    kf = config["keyframes"]
    near = (track.nearest_keyframe(pose, kf["radius"], kf["angle"])
            if kf["radius"] > 0 and obs.region is None and not obs.regions else None)
    if near is not None:
        stay = Keyframe(near, track.pose(near).between(pose), np.diag(np.square(obs.odometry.sigma)))
        if all(math.hypot(*stay.seen(d)[:2]) >= config["association"]["min_range"] for d in obs.detections):
            return stay
    return Keyframe(track.poses)


class ObjectKeys(NamedTuple):
    keys: list[int]                     # each detection's landmark L(j)
    new: dict[int, np.ndarray]          # a new landmark → where the robot sees it (its initial value)
    tags: dict[int, str]                # the Track's landmark → label tag, the new ones included


def _object_keys(track: Track, proposal: Proposal, obs) -> ObjectKeys:
    """Each detection's landmark: the observed one it is associated with, or a new L(j) numbered
    on from the Track's landmarks."""
    keys, new, tags = [], {}, dict(track.objects)
    for det, a in zip(obs.detections, proposal.assignments):
        if a.kind == FALSE:   # no object: no landmark, no factor
            keys.append(None)
            continue
        key = a.key if a.kind == OBSERVED else L(track.landmarks + len(new))
        if a.kind != OBSERVED:
            new[key] = proposal.pose.transformFrom(np.array([det.x, det.y]))
            tags[key] = tag(a.label)
        keys.append(key)
    return ObjectKeys(keys, new, tags)


def _detection_factors(frame: Keyframe, keys: list[int], obs, measured: dict, max_views: int
                       ) -> tuple[list[tuple], dict]:
    """The detections that add a factor, as (landmark, bearing, range, noise) measured from the
    keyframe, and the factor counts per (keyframe, landmark) with them: a pair takes at most
    `max_views` (bounded growth)."""
    measured, out = dict(measured), []
    for det, key in zip(obs.detections, keys):
        if key is None:   # a false detection
            continue
        views = measured.get((frame.index, key), 0)
        if views < max_views:
            measured[(frame.index, key)] = views + 1
            x, y, sigma = frame.seen(det)
            out.append((key, gtsam.Rot2(math.atan2(y, x)), math.hypot(x, y), bearing_range_noise(x, y, sigma)))
    return out, measured


class RegionKeys(NamedTuple):
    seen: list[tuple]                   # (region observation, landmark) per observed region
    new: list[tuple[int, int]]          # (region index, R(j)) of the new ones
    centroids: dict[int, np.ndarray]    # a new region → its centroid in the map (prior mean and initial value)
    tracked: dict                       # the Track's regions, R(j) → (label, extent), the new ones included
    current: Optional[int]              # the region the robot is in


def _region_keys(track: Track, proposal: Proposal, obs, landmarks: int) -> RegionKeys:
    """Each observed region's landmark: the one it matched (observe.region_cases) or a new R(j),
    numbered on from `landmarks`, at the centroid of its extent."""
    seen, new, centroids = [], [], {}
    tracked, current = dict(track.regions), track.current_region
    for index, case in proposal.regions:
        region = _region(obs, index)
        if case[0] == "new":
            key = R(landmarks + len(new))
            centroid = np.mean(np.asarray(region.extent, dtype=float), axis=0) if region.extent else np.zeros(2)
            centroids[key] = np.asarray(proposal.pose.transformFrom(centroid))
            tracked[key] = (region.label, None)
            new.append((index, key))
        else:
            key = case[1]
        seen.append((region, key))
        if index == CURRENT:
            current = key
    return RegionKeys(seen, new, centroids, tracked, current)


def _carry_over(parent: Track, track: Track, measured: list[int], seen: list[tuple], refresh: int) -> None:
    """What the new Track takes from its parent: the covariances of the landmarks not measured
    (but all are recomputed every `refresh` updates), and each seen region's extent, grown."""
    if (parent.updates + 1) % refresh:
        track.inherit_covariances(parent, set(measured))
    for region, key in seen:
        if region.extent:
            label, old = track.regions[key]
            track.regions[key] = (label, _merge_extent(old, extent_in_map(track.pose(), region.extent)))


def _step_sigma(track: Track, motion: Motion) -> np.ndarray:
    """Sigmas of the odometry from the keyframe: the offset's covariance carried through this step."""
    adj = motion.adjoint
    return np.sqrt(np.diag(adj @ track.offset_cov @ adj.T) + np.diag(motion.noise))


def _region(obs, index: int):
    return obs.region if index == CURRENT else obs.regions[index]


def _apply(proposal: Proposal, track: Track, det_keys, new_regions, obs) -> tuple[Particle, list[str]]:
    """The particle after the step: new Track, detected nodes observed; returns it and the nodes just observed."""
    q = proposal.particle.copy()
    previous_region = q.track.current_region
    q.track = track
    observed_now = []
    for det, a, key in zip(obs.detections, proposal.assignments, det_keys):
        if a.kind == HYPOTHESIZED:
            node = q.nodes[a.node_id]
            node.key, node.anchor, node.offset, node.existence = key, None, None, 1.0
            observed_now.append(node.id)
        elif a.kind == NEW:
            q.nodes[f"L{gtsam.Symbol(key).index()}"] = Node(f"L{gtsam.Symbol(key).index()}", "object", a.label, key)
    for index, key in new_regions:
        region = _region(obs, index)
        centroid = track.point(key)
        hyps = [n for n in q.of_label(region.label, "region") if n.status == HYPOTHESIZED]
        if hyps:   # the region the language hypothesized is this one (§5.3)
            node = min(hyps, key=lambda n: np.hypot(*(q.mean(n.id) - centroid)))
            node.key, node.anchor, node.offset, node.existence = key, None, None, 1.0
            observed_now.append(node.id)
        else:
            node = Node(f"R{gtsam.Symbol(key).index()}", "region", region.label, key)
            q.nodes[node.id] = node
        before = [n.id for n in q.nodes.values() if n.key == previous_region and previous_region is not None]
        if index == CURRENT and before:
            q.edges.append((node.id, before[0], "connected"))   # the robot traversed between them
    return q, observed_now


def update_metric(proposals: list[Proposal], obs, config: dict) -> list[tuple[Particle, list[str], float]]:
    """Bayesian update of the Gaussian metric map: one ISAM2 solve per distinct signature, in
    order of first appearance; the last solve from a Track takes its ISAM2 instead of a copy."""
    signatures = [prop.signature() for prop in proposals]
    last = {sig[0]: sig for sig in dict.fromkeys(signatures)}   # id(track) → its last distinct signature
    motion = Motion.of(obs)
    solved: dict[tuple, tuple] = {}
    out = []
    for prop, sig in zip(proposals, signatures):
        if sig not in solved:
            solved[sig] = _solve(prop.particle.track, prop, obs, motion, config, last[sig[0]] == sig)
        q, observed_now = _apply(prop, *solved[sig], obs)
        out.append((q, observed_now, prop.log_lik))
    return out


def footprint_of(track: Track, obs) -> Optional[Footprint]:
    if obs.sensor is None:
        return None
    pose = track.pose()
    walls = np.zeros((0, 4))
    if obs.occluders:
        segs = np.asarray(obs.occluders, dtype=float)
        a = np.asarray([pose.transformFrom(s[:2]) for s in segs])
        b = np.asarray([pose.transformFrom(s[2:]) for s in segs])
        walls = np.hstack([a, b])
    return Footprint(pose.x(), pose.y(), pose.theta(), obs.sensor.range, obs.sensor.fov, walls)


def observe(particles: list[Particle], space: ObservedSpace, obs, ctx: grounding.Context
            ) -> tuple[list[Particle], ObservedSpace]:
    """One observation: propose, update metric, negative information (and what it looked through
    placed again, for a detector that misses), re-place dependents, reweight."""
    config = ctx.config
    proposals = propose(particles, obs, config, ctx.rng)
    updated = update_metric(proposals, obs, config)
    best = max(updated, key=lambda u: u[0].log_weight + u[2])[0]
    footprint = footprint_of(best.track, obs)
    if footprint is not None and best.track.keyframed:   # on a keyframe the robot sees what it saw there
        space = space.with_footprint(footprint)
    region_extent = None
    for region in ([obs.region] if obs.region else []) + list(obs.regions or []):
        if region.extent:
            polygon = extent_in_map(best.track.pose(), region.extent)
            space = space.with_region(polygon)
            region_extent = polygon if region is obs.region else region_extent
    ctx.space = space
    model = ctx.detector
    out = []
    for (q, observed_now, log_lik), proposal in zip(updated, proposals):
        matched = set(observed_now)
        detected = frozenset(a.key for a in proposal.assignments if a.kind == OBSERVED) | \
            (q.track.objects.keys() - proposal.particle.track.objects.keys())   # seen now, or made from a detection now
        log_lik += negative_information(q, footprint, region_extent, obs.region.label if obs.region else None,
                                        matched, config, model, detected)
        log_lik += grounding.rehypothesize(q, ctx)
        for node_id in observed_now:
            log_lik += grounding.replace_dependents(q, node_id, ctx)
        q.log_weight += log_lik
        out.append(q)
    return out, space


def annotate(particles: list[Particle], annotations, ctx: grounding.Context) -> list[Particle]:
    """Eq. 5.11: ground the annotations in every particle and weight by p(α | S) (Eq. 5.13)."""
    out = []
    for p in particles:
        q = p.copy()
        q.log_weight += grounding.ground_annotations(q, annotations, ctx)
        out.append(q)
    return out


def reweight(particles: list[Particle]) -> tuple[np.ndarray, float]:
    """Normalize log weights (log-sum-exp) in place; returns the weights and the ESS."""
    logs = np.array([p.log_weight for p in particles])
    top = logs.max()
    if not np.isfinite(top):
        logs = np.zeros(len(particles))
        top = 0.0
    logs = logs - (top + math.log(np.exp(logs - top).sum()))
    for p, lw in zip(particles, logs):
        p.log_weight = float(lw)
    weights = np.exp(logs)
    weights /= weights.sum()
    return weights, float(1.0 / np.sum(weights ** 2))


def resample(particles: list[Particle], weights: np.ndarray, rng: np.random.Generator) -> list[Particle]:
    """Systematic resampling; each copy is an independent particle with weight 1/N."""
    n = len(particles)
    positions = (rng.random() + np.arange(n)) / n
    indices = np.minimum(np.searchsorted(np.cumsum(weights), positions), n - 1)
    out = []
    for i in indices:
        q = particles[i].copy()
        q.log_weight = -math.log(n)
        out.append(q)
    return out


def maybe_resample(particles: list[Particle], fraction: float, rng: np.random.Generator
                   ) -> tuple[list[Particle], float]:
    """Reweight, then resample when ESS < fraction · N; returns the particles and the ESS."""
    weights, ess = reweight(particles)
    if ess < fraction * len(particles):
        particles = resample(particles, weights, rng)
        weights, ess = reweight(particles)
    return particles, ess
