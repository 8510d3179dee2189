"""What the mapper refuses beyond the wire schema: sizes and magnitudes that no robot sends.

The schema (bridge.messages) already rejects wrong types, missing fields and non-finite
numbers; these checks add the mapper's own limits from `configs/mapper.yaml` so that a
hostile or broken message is rejected with the field named, before any state changes.
Decoding a payload and `admitted` are the mapper's one validation of an input: what passed
them is folded without being checked again (`Mapper.fold_admitted`).
"""

from __future__ import annotations

import math

from bridge.messages import Annotations, Observation
from bridge.schema import WireError

KINDS = {"observations": Observation, "annotations": Annotations}   # input key suffix → its message


def _need(ok: bool, field: str, reason: str) -> None:
    if not ok:
        raise WireError(field, reason)


def _bounded(values, field: str, bound: float) -> None:
    for i, v in enumerate(values):
        _need(abs(v) <= bound, f"{field}[{i}]" if len(values) > 1 else field, f"|{v}| exceeds the limit {bound}")


def check_observation(obs, limits: dict, min_range: float) -> None:
    c = limits["coordinate"]
    odo = obs.odometry
    _need(math.hypot(odo.dx, odo.dy) <= limits["step"], "odometry",
          f"a step of {math.hypot(odo.dx, odo.dy):.1f} m exceeds the {limits['step']} m limit")
    _need(abs(odo.dtheta) <= 2 * math.pi, "odometry.dtheta", "must be within ±2π")
    _bounded(odo.sigma, "odometry.sigma", c)
    _need(len(obs.detections) <= limits["detections"], "detections",
          f"{len(obs.detections)} detections exceed the limit {limits['detections']}")
    for i, det in enumerate(obs.detections):
        _bounded([det.x, det.y], f"detections[{i}].x/y", c)
        _bounded(det.sigma, f"detections[{i}].sigma", c)
        _need(math.hypot(det.x, det.y) >= min_range, f"detections[{i}]",
              f"a detection closer than {min_range} m has no bearing")
    if obs.region is not None and obs.region.extent is not None:
        _need(len(obs.region.extent) <= limits["extent_vertices"], "region.extent", "too many vertices")
        for i, v in enumerate(obs.region.extent):
            _bounded(v, f"region.extent[{i}]", c)
    if obs.sensor is not None:
        _bounded([obs.sensor.range], "sensor.range", c)
    if obs.occluders is not None:
        _need(len(obs.occluders) <= limits["occluders"], "occluders", "too many segments")
        for i, s in enumerate(obs.occluders):
            _bounded(s, f"occluders[{i}]", c)
    if obs.places is not None:
        _need(len(obs.places.nodes) <= limits["places"], "places.nodes", "too many places")
        _need(len(obs.places.edges) <= 4 * limits["places"], "places.edges", "too many edges")
        for i, n in enumerate(obs.places.nodes):
            _bounded([n.x, n.y], f"places.nodes[{i}].x/y", c)


def check_annotations(ann, limits: dict) -> None:
    _need(len(ann.entities) <= limits["entities"], "entities", f"more than {limits['entities']} entities")
    _need(len(ann.relations) <= limits["relations"], "relations", f"more than {limits['relations']} relations")
    for i, r in enumerate(ann.relations):
        _need(r.figure != r.ground, f"relations[{i}]", "figure and ground must be different entities")


def admitted(message: Observation | Annotations, config: dict) -> Observation | Annotations:
    """`message` itself if it is within the mapper's limits; else WireError naming the field."""
    if isinstance(message, Observation):
        check_observation(message, config["limits"], config["association"]["min_range"])
    elif isinstance(message, Annotations):
        check_annotations(message, config["limits"])
    else:
        raise TypeError(f"the mapper folds an Observation or Annotations, got {type(message).__name__}")
    return message
