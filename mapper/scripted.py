"""A scripted robot for a world of point objects: the observations a perfect sensor would send.

Used by the tests (thesis Fig 7.6 and the kitchen/hallway scenario driven without a policy)
and by `langmap bench mapper`; it builds wire observation messages only, no mapper logic.
"""

from __future__ import annotations

import math
from typing import Optional, Sequence

import numpy as np

from bridge.messages import Detection, Observation, Odometry, RegionObservation, Sensor


def to_robot(pose: Sequence[float], point: Sequence[float]) -> tuple[float, float]:
    """A map-frame point in the robot frame of `pose` (x, y, theta)."""
    x, y, t = pose
    c, s = math.cos(t), math.sin(t)
    dx, dy = point[0] - x, point[1] - y
    return c * dx + s * dy, -s * dx + c * dy


class ScriptedRobot:
    """Drives through given poses and reports what lies in range and field of view.

    Nothing nearer than `min_range` is reported, as with the simulator's camera
    (configs/sim.yaml): a detection under the robot has no bearing and the mapper rejects it."""

    def __init__(self, objects: Sequence[tuple[str, float, float]], sensor_range: float = 5.0,
                 fov: float = math.radians(120), sigma: float = 0.1, start=(0.0, 0.0, 0.0),
                 min_range: float = 0.3):
        self.objects = list(objects)
        self.sensor = Sensor(range=sensor_range, fov=fov)
        self.min_range = min_range
        self.sigma = sigma
        self.pose = tuple(start)
        self.seq = -1

    def visible(self, pose) -> list[Detection]:
        out = []
        for label, x, y in self.objects:
            rx, ry = to_robot(pose, (x, y))
            in_view = abs(math.atan2(ry, rx)) <= self.sensor.fov / 2
            if self.min_range <= math.hypot(rx, ry) <= self.sensor.range and in_view:
                out.append(Detection(label=label, x=rx, y=ry, sigma=[self.sigma, self.sigma]))
        return out

    def move(self, pose, region: Optional[tuple[str, bool, Optional[list]]] = None) -> Observation:
        """Go to map pose (x, y, theta) and observe; `region` = (label, transition, map-frame polygon)."""
        dx, dy = to_robot(self.pose, pose[:2])
        dtheta = (pose[2] - self.pose[2] + math.pi) % (2 * math.pi) - math.pi
        self.pose, self.seq = tuple(pose), self.seq + 1
        region_obs = None
        if region is not None:
            label, transition, polygon = region
            extent = [to_robot(pose, v) for v in polygon] if polygon is not None else None
            region_obs = RegionObservation(label=label, transition=transition, extent=extent)
        return Observation(seq=self.seq, stamp=float(self.seq),
                           odometry=Odometry(dx=dx, dy=dy, dtheta=dtheta, sigma=[0.05, 0.05, 0.02]),
                           detections=self.visible(pose), region=region_obs, sensor=self.sensor)


def behind(ground: Sequence[float], distance: float, viewer=(0.0, 0.0)) -> np.ndarray:
    """The point `distance` beyond `ground` on the ray from `viewer`."""
    g = np.asarray(ground, dtype=float)
    ray = g - np.asarray(viewer, dtype=float)
    return g + distance * ray / np.linalg.norm(ray)
