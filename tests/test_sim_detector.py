"""The simulated detector's faults (bridge/sim/detector.py, bridge/detection.py): each fault at
its configured rate within binomial (or Poisson) bounds over seeded runs, reproducible, and a
perfect detector giving the observations of a simulator without faults, byte for byte."""

import argparse
import hashlib
import math

import numpy as np
import pytest

from bridge.detection import DetectorModel
from bridge.messages import Action
from bridge.sim.config import load_config
from bridge.sim.detector import FaultyDetector, add_arguments, characterization, faults_from_args, with_faults
from bridge.sim.robot import SimRobot
from bridge.sim.world import load_world
from bridge.sim.worlds import hydrant_cone, office_kitchen

# sha256 of the observations of `observations(world, seed=7)`, recorded from the simulator before
# it had a detector model (commit ef4de4a)
PINNED = {"hydrant-cone-1H2C-behind-r3-s3": "2234dca6a76a01f22e95961343d956e364d7a977cc29709f6edd4acb6cb610a6",
          "office-kitchen-s2": "ef665ad1b5dda4e7c791a779fd4eefa288a1ec46d246b8debd1d3d06b6a05123"}
WORLDS = {"hydrant-cone-1H2C-behind-r3-s3": lambda: hydrant_cone.generate("1H2C", seed=3, sensor_range=3.0,
                                                                           relation="behind"),
          "office-kitchen-s2": lambda: office_kitchen.generate(seed=2)}


def observations(world, seed, moves=6):
    """Drive to the farthest known place `moves` times (the robot's own planner)."""
    robot = SimRobot(world, seed=seed)
    out = [robot.initial_observation()]
    for _ in range(moves):
        x, y, _ = robot.pose
        target = max(sorted(robot.known_places), key=lambda q: np.hypot(*np.subtract(world.places.nodes[q], (x, y))))
        out += robot.execute(Action(command_id="pin", sdc_index=0, kind="explore", target=target))
    return out


def digest(obs) -> str:
    return hashlib.sha256("".join(o.to_json() for o in obs).encode()).hexdigest()


@pytest.mark.parametrize("name", sorted(PINNED))
def test_a_perfect_detector_gives_the_observations_byte_for_byte(name):
    world = WORLDS[name]()
    assert digest(observations(world, 7)) == PINNED[name]
    zeros = {"miss_rate": 0.0, "false_rate": 0.0, "confusion": {}}
    assert digest(observations(with_faults(world, zeros), 7)) == PINNED[name]
    faulty = digest(observations(with_faults(world, {"miss_rate": 0.3, "false_rate": 0.5}), 7))
    assert faulty != PINNED[name]


def ring_world(faults, n=24, radius=2.0, fov_deg=360.0, labels=("cone",)):
    """A robot at the origin amid `n` objects on a circle (all in view), no walls."""
    objects = [{"id": f"o{i}", "label": labels[i % len(labels)], "x": radius * math.cos(2 * math.pi * i / n),
                "y": radius * math.sin(2 * math.pi * i / n)} for i in range(n)]
    world = load_world({"name": "ring", "robot": {"x": 0.0, "y": 0.0, "theta": 0.0},
                        "sensor": {"range": 4.0, "fov_deg": fov_deg}, "objects": objects,
                        "places": {"nodes": {"p0": [0.0, 0.0], "p1": [0.5, 0.0]}, "edges": [["p0", "p1"]]}})
    return with_faults(world, faults)


def looks(world, seeds, per_seed):
    """Every report of `per_seed` looks from the start pose, for each seed."""
    out = []
    for seed in seeds:
        detector = FaultyDetector(world, seed, load_config())
        out += [detector.report(world.robot, world.objects) for _ in range(per_seed)]
    return out


def within(count, trials, p, sigmas=4.0) -> bool:
    return abs(count - trials * p) <= sigmas * math.sqrt(trials * p * (1 - p)) + 1


def test_misses_are_at_the_configured_rate_and_grow_with_range_and_towards_the_edge():
    world = ring_world({"miss_rate": 0.2, "range_gain": 1.0, "edge_gain": 0.0})
    reports = looks(world, range(5), 200)
    trials = len(reports) * len(world.objects)
    p = float(DetectorModel(0.2, 1.0, 0.0).miss(2.0, 0.0, 4.0, 2 * math.pi))   # 0.2·(1 + ¼)/(1 + ½) = 1/6
    assert p == pytest.approx(1 / 6)
    assert within(trials - sum(len(r) for r in reports), trials, p)
    model = DetectorModel(0.2, range_gain=2.0, edge_gain=3.0)
    fov = math.radians(120)
    near, far = model.miss(0.5, 0.0, 4.0, fov), model.miss(3.9, 0.0, 4.0, fov)
    centre = model.miss(2.0, 0.0, 4.0, fov)
    edge = model.miss(2.0 * math.cos(1.0), 2.0 * math.sin(1.0), 4.0, fov)
    assert near < far and centre < edge
    # the mean over the footprint's area is the miss rate (before the clip at 1)
    rng = np.random.default_rng(0)
    r, b = 4.0 * np.sqrt(rng.random(200_000)), rng.uniform(-fov / 2, fov / 2, 200_000)
    assert float(np.mean(model.miss(r * np.cos(b), r * np.sin(b), 4.0, fov))) == pytest.approx(0.2, abs=0.005)


def test_false_detections_are_poisson_at_empty_spots_in_view():
    world = ring_world({"false_rate": 0.4}, n=6, fov_deg=120.0, labels=("cone", "hydrant"))
    reports = looks(world, range(4), 250)
    real = {(o.x, o.y) for o in world.objects}
    false = [d for r in reports for d in r if (d[1], d[2]) not in real]
    n = len(reports)
    assert abs(len(false) - 0.4 * n) <= 4 * math.sqrt(0.4 * n)
    for label, x, y in false:
        assert label in ("cone", "hydrant")
        assert 0.3 <= math.hypot(x, y) <= 4.0 and abs(math.atan2(y, x)) <= math.radians(60) + 1e-9
        assert min(math.hypot(x - ox, y - oy) for ox, oy in real) >= 1.0
    cones = sum(label == "cone" for label, _, _ in false)
    assert within(cones, len(false), 0.5)


def test_labels_are_confused_at_the_matrix_rate():
    world = ring_world({"confusion": {"cone": {"barrel": 0.25}}}, n=12)
    reports = looks(world, range(3), 100)
    labels = [d[0] for r in reports for d in r]
    assert len(labels) == 3 * 100 * 12                      # nothing missed, nothing invented
    assert set(labels) == {"cone", "barrel"}
    assert within(labels.count("barrel"), len(labels), 0.25)


def test_faults_are_seeded_and_reproducible():
    world = with_faults(WORLDS["office-kitchen-s2"](), {"miss_rate": 0.3, "false_rate": 0.3})
    assert digest(observations(world, 4)) == digest(observations(world, 4))
    assert digest(observations(world, 4)) != digest(observations(world, 5))


def test_bad_faults_are_refused_naming_the_field():
    world = WORLDS["hydrant-cone-1H2C-behind-r3-s3"]()
    with pytest.raises(ValueError, match="miss_rate"):
        with_faults(world, {"miss_rate": 1.5})
    with pytest.raises(ValueError, match="cone: probabilities sum to 1.2"):
        with_faults(world, {"confusion": {"cone": {"barrel": 0.7, "hydrant": 0.5}}})
    with pytest.raises(ValueError, match="unknown field"):
        DetectorModel.from_dict({"misses": 0.2})
    parser = argparse.ArgumentParser()
    add_arguments(parser)
    with pytest.raises(ValueError, match="--false-rate: must be a number"):
        faults_from_args(parser.parse_args(["--false-rate", "-1"]))
    assert faults_from_args(parser.parse_args([])) == {}


def test_the_confusion_flag_reads_a_file_and_the_mapper_gets_the_characterization(tmp_path):
    path = tmp_path / "confusion.yaml"
    path.write_text("cone: {barrel: 0.1}\n", encoding="utf-8")
    parser = argparse.ArgumentParser()
    add_arguments(parser)
    faults = faults_from_args(parser.parse_args(["--miss-rate", "0.2", "--confusion", str(path)]))
    world = with_faults(WORLDS["hydrant-cone-1H2C-behind-r3-s3"](), {**faults, "false_rate": 0.05})
    spec = characterization(world, load_config())
    assert spec["miss_rate"] == 0.2 and spec["false_rate"] == 0.05 and spec["confusion"] == {"cone": {"barrel": 0.1}}
    assert spec["false_labels"] == ["cone", "hydrant"] and spec["min_range"] == load_config()["sensor"]["min_range"]
