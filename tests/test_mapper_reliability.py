"""Bounded growth: with keyframes at places, driving the same corridor again adds no
poses, no footprints and, once each keyframe has measured its landmarks `max_views` times, no
factors; the map stays where the objects are."""

import math

import numpy as np

from mapper.core import Mapper
from mapper.scripted import ScriptedRobot

WORLD = [(["cone", "chair", "door", "plant"][i % 4], 1.0 + 0.5 * i, (1.0 if i % 2 else -1.0) * (0.6 + 0.1 * (i % 5)))
         for i in range(20)]


def round_trips(mapper, robot, trips, start=0.0):
    """Along the 11 m corridor and back, 0.5 m steps; returns where the robot ended."""
    x = start
    for _ in range(trips):
        for direction in (1.0, -1.0):
            for _ in range(22):
                x += 0.5 * direction
                mapper.fold_observation(robot.move((x, 0.0, 0.0 if direction > 0 else math.pi)))
    return x


def growth(mapper):
    track = max(mapper.particles, key=lambda p: p.log_weight).track
    return track.poses, len(track.objects), track.isam.getFactorsUnsafe().size(), len(mapper.space.footprints)


def test_revisiting_places_adds_no_poses_and_factors_saturate():
    mapper = Mapper({"particles": 10, "keyframes": {"radius": 1.0, "max_views": 2}}, seed=0)
    robot = ScriptedRobot(WORLD, sensor_range=4.0)
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
    x = round_trips(mapper, robot, 1)
    once = growth(mapper)
    x = round_trips(mapper, robot, 2, x)
    twice = growth(mapper)
    round_trips(mapper, robot, 2, x)
    four = growth(mapper)
    assert once[0] == twice[0] == four[0] < 45          # poses: one per place and heading, not per observation
    assert once[1] == twice[1] == four[1] == len(WORLD)  # every object mapped once
    assert once[3] == twice[3] == four[3]               # the observed space is not re-added at a keyframe
    assert twice[2] == four[2]                          # factors: every (keyframe, landmark) pair saturated
    best = max(mapper.particles, key=lambda p: p.log_weight)
    for label, ox, oy in WORLD:
        near = [n for n in best.nodes.values() if n.label == label and n.status == "observed"
                and math.dist(best.track.point(n.key), (ox, oy)) < 0.3]
        assert len(near) == 1, (label, ox, oy)
    pose = best.track.pose()
    assert math.dist((pose.x(), pose.y()), robot.pose[:2]) < 0.3


def test_without_keyframes_every_observation_is_a_pose():
    mapper = Mapper({"particles": 5, "keyframes": {"radius": 0.0}}, seed=0)
    robot = ScriptedRobot(WORLD, sensor_range=4.0)
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
    round_trips(mapper, robot, 1)
    assert growth(mapper)[0] == 1 + 45 and np.isfinite(mapper.ess)   # X(0) and one per observation
