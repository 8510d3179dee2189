"""Coalescing odometry: two consecutive observations as one, when input outruns the mapper.

The degraded mode of the daemon under load: instead of dropping, consecutive
observations become one whose odometry is the composition of theirs (Eq. 5.10's motion
step, covariance propagated through the adjoint) and whose detections are the earlier ones
carried into the later robot frame, their noise grown by the later step's. A carried
detection that gates with a later one of its label (the same object seen twice) is fused
with it (product of the two Gaussians), so one object does not become two new nodes.
Nothing is dropped: a pair that cannot be merged within the limits is left as two.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Optional

import gtsam
import numpy as np

from bridge.messages import Detection, Observation, Odometry, PlaceNode, Places

from .particles import same_label


def mergeable(a: Observation, b: Observation, limits: dict) -> bool:
    """Whether b may absorb a: b is newer, nothing region-specific happens at a's pose, limits hold."""
    if b.seq <= a.seq or a.regions or b.regions:
        return False
    if a.region is not None and (a.region.transition or a.region.extent is not None or b.region is None
                                 or b.region.transition or not same_label(a.region.label, b.region.label)):
        return False
    step = _step(a).compose(_step(b))
    return (math.hypot(step.x(), step.y()) <= limits["step"]
            and len(a.detections) + len(b.detections) <= limits["detections"])


def _step(obs: Observation) -> gtsam.Pose2:
    return gtsam.Pose2(obs.odometry.dx, obs.odometry.dy, obs.odometry.dtheta)


def composed_odometry(a: Odometry, b: Odometry) -> Odometry:
    """a then b: the pose of b's frame in the frame before a, diagonal of the propagated covariance."""
    sb = gtsam.Pose2(b.dx, b.dy, b.dtheta)
    step = gtsam.Pose2(a.dx, a.dy, a.dtheta).compose(sb)
    adj = sb.inverse().AdjointMap()
    cov = adj @ np.diag(np.square(a.sigma)) @ adj.T + np.diag(np.square(b.sigma))
    return Odometry(dx=step.x(), dy=step.y(), dtheta=step.theta(), sigma=[float(s) for s in np.sqrt(np.diag(cov))])


def carried(det: Detection, b: Odometry) -> Detection:
    """A detection of the frame before step b, in the frame after it; its sigma grows by b's."""
    x, y = gtsam.Pose2(b.dx, b.dy, b.dtheta).transformTo(np.array([det.x, det.y]))
    grow = math.hypot(max(b.sigma[0], b.sigma[1]), math.hypot(det.x, det.y) * b.sigma[2])
    return Detection(label=det.label, x=float(x), y=float(y), sigma=[math.hypot(s, grow) for s in det.sigma])


def _fused(a: Detection, b: Detection, gate: float) -> Optional[Detection]:
    """The product of two diagonal Gaussians of one label when they gate (same object), else None."""
    if not same_label(a.label, b.label):
        return None
    va, vb = np.square(a.sigma), np.square(b.sigma)
    d = np.array([a.x - b.x, a.y - b.y])
    if float(np.sum(d * d / (va + vb))) > gate:
        return None
    v = va * vb / (va + vb)
    mean = (np.array([a.x, a.y]) * vb + np.array([b.x, b.y]) * va) / (va + vb)
    return Detection(label=b.label, x=float(mean[0]), y=float(mean[1]), sigma=[float(s) for s in np.sqrt(v)])


def _places(a: Optional[Places], b: Optional[Places]) -> Optional[Places]:
    """Both place updates as one (odom frame, so b's positions win; a's visited place is no frontier)."""
    if a is None or b is None:
        return b or a
    nodes = {n.id: n for n in a.nodes}
    nodes.update({n.id: n for n in b.nodes})
    if a.visited in nodes:
        nodes[a.visited] = replace(nodes[a.visited], frontier=False)
    edges = list(dict.fromkeys([tuple(e) for e in a.edges] + [tuple(e) for e in b.edges]))
    return Places(visited=b.visited or a.visited, nodes=[PlaceNode(n.id, n.x, n.y, n.frontier) for n in nodes.values()],
                  edges=edges)


def merge(a: Observation, b: Observation, gate: float) -> Observation:
    """b with a folded in (caller checked `mergeable`): composed odometry, a's detections carried into b."""
    detections = list(b.detections)
    for det in (carried(d, b.odometry) for d in a.detections):
        for i, other in enumerate(detections):
            fused = _fused(det, other, gate)
            if fused is not None:
                detections[i] = fused
                break
        else:
            detections.append(det)
    return replace(b, odometry=composed_odometry(a.odometry, b.odometry), detections=detections,
                   places=_places(a.places, b.places))
