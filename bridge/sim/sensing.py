"""What the simulated sensor perceives from a pose (thesis §4.5.1, §6.3).

Objects are seen by a camera: within `range`, inside the field of view and in line of
sight (walls block). Free space, and so the places of the topological graph, is seen by
a LIDAR all around: within `place_range` and in line of sight. Walls seen the same way
are reported as occluders so a mapper can compute line of sight for its own hypotheses
(negative information, §5.4, Eq. 5.13). Everything here is in the world frame; the robot
turns it into robot-frame measurements.
"""

from __future__ import annotations

import math

import numpy as np

from . import geometry as geo
from .world import World, WorldObject


def in_view(pose: geo.Pose, x: float, y: float, rng: float, fov: float) -> bool:
    """Within range and inside the field of view (full angle `fov`, centred on the heading)."""
    dx, dy = geo.to_frame(pose, x, y)
    d = math.hypot(dx, dy)
    if d > rng:
        return False
    return d < 1e-9 or fov >= 2 * math.pi - 1e-9 or abs(math.atan2(dy, dx)) <= fov / 2 + 1e-9


FOOTPRINT_SIGHT_MARGIN_M = 0.3  # a footprint corner counts as seen past its own wall this thick


def visible_objects(world: World, pose: geo.Pose) -> list[WorldObject]:
    """Objects the camera detects from `pose`: its centre or, for an object with a footprint (a
    walled building), any corner of it in view and in line of sight."""
    here = (pose[0], pose[1])
    rng, fov = world.sensor.range, world.sensor.fov

    def seen(o: WorldObject) -> bool:
        if in_view(pose, o.x, o.y, rng, fov) and geo.line_of_sight(here, (o.x, o.y), world.segments):
            return True
        return any(in_view(pose, x, y, rng, fov)
                   and geo.line_of_sight(here, (x, y), world.segments, FOOTPRINT_SIGHT_MARGIN_M)
                   for x, y in o.footprint or ())

    return [o for o in world.objects if seen(o)]


def visible_places(world: World, pose: geo.Pose) -> list[str]:
    """Places of free space the LIDAR sees from `pose`: the candidates for frontier places."""
    here = (pose[0], pose[1])
    rng = world.sensor.place_range
    near = [(pid, xy) for pid, xy in world.places.nodes.items() if math.hypot(xy[0] - here[0], xy[1] - here[1]) <= rng]
    seen = geo.lines_of_sight(here, [xy for _, xy in near], world.segments)
    return [pid for (pid, _), ok in zip(near, seen) if ok]


def seen_wall_portions(world: World, pose: geo.Pose, sample: float) -> list[geo.Segment]:
    """The parts of walls in range and line of sight, as segments (world frame).

    Each wall segment is sampled every `sample` metres; maximal runs of visible samples
    become one reported segment.
    """
    here = (pose[0], pose[1])
    rng = world.sensor.place_range
    seen = []
    for x1, y1, x2, y2 in world.segments:
        length = math.hypot(x2 - x1, y2 - y1)
        if geo.point_segment_distance(here, np.array([[x1, y1, x2, y2]]))[0] > rng:
            continue
        n = max(1, math.ceil(length / sample))
        ts = np.linspace(0.0, 1.0, n + 1)
        run = None
        samples = [(x1 + t * (x2 - x1), y1 + t * (y2 - y1)) for t in ts]
        in_range = [math.hypot(p[0] - here[0], p[1] - here[1]) <= rng for p in samples]
        sight = iter(geo.lines_of_sight(here, [p for p, near in zip(samples, in_range) if near], world.segments))
        for p, near in zip(samples, in_range):
            if near and next(sight):
                run = (run[0], p) if run else (p, p)
            elif run:
                seen.append((*run[0], *run[1]))
                run = None
        if run:
            seen.append((*run[0], *run[1]))
    return [s for s in seen if (s[0], s[1]) != (s[2], s[3])]
