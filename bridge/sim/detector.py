"""The simulated camera's faults: misses, false detections and wrong labels (thesis §7.2-7.3).

The thesis' robots detected objects with a real detector that missed some; a simulator that
sees everything perfectly never tests the mapper's miss and false-detection models. This
draws the faults of `bridge.detection.DetectorModel` on top of what `sensing.visible_objects`
sees, from the world's `noise.faults` (configs/sim.yaml, a world file's `sensor.noise.faults`,
or `--miss-rate` / `--false-rate` / `--confusion`). It has its own random stream, seeded from
the robot's seed, and a perfect detector draws nothing from it: with every rate zero the
observations are those of a robot without faults, byte for byte.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Optional

import numpy as np

from bridge.config import load_yaml, merged
from bridge.detection import DetectorModel

from . import geometry as geo
from .world import World, WorldObject

FAULT_STREAM = 1   # the detector's random stream is (seed, FAULT_STREAM): apart from the noise's


class FaultyDetector:
    """What a camera with `world.noise["faults"]` reports of the objects it could see."""

    def __init__(self, world: World, seed: int, config: dict):
        """`config`: the simulator's (configs/sim.yaml), for `detector` and `sensor.min_range`."""
        self.world = world
        self.model = DetectorModel.from_dict(world.noise.get("faults"), "sensor.noise.faults")
        self.labels = tuple(sorted({o.label for o in world.objects}))
        self.clearance = float(config["detector"]["false_clearance"])
        self.tries = int(config["detector"]["false_tries"])
        self.min_range = float(config["sensor"]["min_range"])
        self._rng = np.random.default_rng((seed, FAULT_STREAM))

    @property
    def perfect(self) -> bool:
        return self.model.perfect

    def report(self, pose: geo.Pose, seen: list[WorldObject]) -> list[tuple[str, float, float]]:
        """(label, x, y) in the world frame: the objects not missed, each with the label the detector
        gives it, then the false detections of this observation."""
        sensor = self.world.sensor
        out = []
        for obj in seen:
            rx, ry = geo.to_frame(pose, obj.x, obj.y)
            if self._rng.random() < float(self.model.miss(rx, ry, sensor.range, sensor.fov)):
                continue
            out.append((self._label(obj.label), obj.x, obj.y))
        labels = self.model.false_labels or self.labels   # a world without objects: nothing to mistake
        for _ in range(int(self._rng.poisson(self.model.false_rate)) if labels else 0):
            spot = self._empty_spot(pose)
            if spot is not None:
                out.append((labels[int(self._rng.integers(len(labels)))], *spot))
        return out

    def _label(self, true_label: str) -> str:
        """The reported label, drawn from the confusion row of `true_label`."""
        row = self.model.confusion.get(" ".join(true_label.lower().split()))
        if not row:
            return true_label
        u, total = self._rng.random(), 0.0
        for reported, p in row.items():
            total += p
            if u < total:
                return reported
        return true_label

    def _empty_spot(self, pose: geo.Pose) -> Optional[geo.Point]:
        """A point uniform over the footprint's area, in line of sight, `clearance` from every object."""
        sensor = self.world.sensor
        half = math.pi if sensor.fov >= 2 * math.pi - 1e-9 else sensor.fov / 2
        for _ in range(self.tries):
            r = math.sqrt(self._rng.uniform(self.min_range ** 2, sensor.range ** 2))
            b = self._rng.uniform(-half, half)
            x, y = geo.from_frame(pose, r * math.cos(b), r * math.sin(b))
            if all(math.hypot(o.x - x, o.y - y) >= self.clearance for o in self.world.objects) \
                    and geo.line_of_sight((pose[0], pose[1]), (x, y), self.world.segments):
                return x, y
        return None


# ---------------------------------------------------------------- configuring it

def add_arguments(parser) -> None:
    """`--miss-rate`, `--false-rate`, `--confusion`: the simulated detector's faults."""
    parser.add_argument("--miss-rate", type=float, default=None, metavar="P",
                        help="mean probability that the simulated camera misses an object it could see "
                             "(more at long range and the edge of the field of view); default: the world's, 0")
    parser.add_argument("--false-rate", type=float, default=None, metavar="F",
                        help="false detections per observation (Poisson mean), at spots with nothing; "
                             "default: the world's, 0")
    parser.add_argument("--confusion", default=None, metavar="FILE.yaml",
                        help="label confusions, YAML {true label: {reported label: probability}}")


def faults_from_args(args) -> dict:
    """The `noise.faults` override the flags ask for ({} when none is given); ValueError names a bad one."""
    faults = {}
    if getattr(args, "miss_rate", None) is not None:
        faults["miss_rate"] = args.miss_rate
    if getattr(args, "false_rate", None) is not None:
        faults["false_rate"] = args.false_rate
    if getattr(args, "confusion", None):
        try:
            faults["confusion"] = load_yaml(Path(args.confusion))
        except (OSError, ValueError) as exc:
            raise ValueError(f"--confusion {args.confusion}: {exc}") from exc
    try:   # refuse a bad flag before anything starts, by its name
        DetectorModel.from_dict(faults, "flag")
    except ValueError as exc:
        names = {"flag.miss_rate": "--miss-rate", "flag.false_rate": "--false-rate",
                 "flag.confusion": f"--confusion {getattr(args, 'confusion', '')}"}
        message = str(exc)
        for field_name, flag in names.items():
            message = message.replace(field_name, flag)
        raise ValueError(message) from None
    return faults


def with_faults(world: World, faults: dict) -> World:
    """The same world with its detector's faults overridden by `faults`; ValueError names a bad one
    (the world's own faults included), before a robot is built on it."""
    noise = merged(world.noise, {"faults": faults})
    DetectorModel.from_dict(noise["faults"], "sensor.noise.faults")
    if not faults:
        return world
    return World(world.name, world.robot, world.sensor, noise, world.walls, world.objects, world.regions,
                 world.places, world.goal, world.command, world.raw)


def characterization(world: World, config: dict) -> dict:
    """The world's detector as the mapper's `detector` config section describes a robot's
    (configs/mapper.yaml): its faults, with the labels false detections carry and the camera's
    minimum range (`config`: the simulator's) filled in."""
    model = DetectorModel.from_dict(world.noise.get("faults"), "sensor.noise.faults").to_dict()
    if model["false_labels"] is None:
        model["false_labels"] = sorted({o.label for o in world.objects})
    if not model["false_labels"]:   # no label to give a false detection: the simulator makes none
        model["false_rate"] = 0.0
    model["min_range"] = float(config["sensor"]["min_range"])
    return model
