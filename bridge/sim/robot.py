"""The simulated robot: moves along the place graph and reports what it senses.

The thesis evaluates with a full semantic map "revealed" to a simulated robot as it
travels, under line-of-sight and sensing-range constraints, with a partial topological
graph of visited and frontier places (§4.5.1, §6.3); the "known map" baseline of
Tables 7.2-7.5 starts with the whole map. `SimRobot` is that simulator as a pure core:
actions in, `bridge.messages.Observation`s out, exactly as a real robot bridge would
speak on the wire (docs/architecture.md, the follow loop).

Frames: world-file coordinates are the truth. Observations use the robot frame, and
place positions the odometry frame (REP-105 `odom`): origin at the start pose, x forward,
integrated from the same noisy odometry the observations report.
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np

from bridge.messages import (Action, Detection, Observation, Odometry, PlaceNode, Places,
                             RegionObservation, Sensor)
from bridge.schema import WireError

from . import geometry as geo
from . import sensing
from .config import load_config
from .detector import FaultyDetector
from .world import Region, World

# The sensing range a revealed (known-map) observation reports: every point of any world is
# within it (world coordinates stay far below the wire's 1e5 m limit). A definition, not a tunable.
REVEALED_RANGE_M = 1.0e4
TURN_TOLERANCE_RAD = 1e-6  # a final heading this close to the current one needs no turn


class SimRobot:
    """A robot in a `World`. Seeded: the same seed and actions give the same observations."""

    def __init__(self, world: World, seed: int = 0, noise: bool = True, known_map: bool = False,
                 config: Optional[dict] = None):
        self.world = world
        self.noise = noise
        self.known_map = known_map
        self._config = config or load_config()
        self._rng = np.random.default_rng(seed)
        detector = FaultyDetector(world, seed, self._config)
        self._detector = None if detector.perfect else detector   # a perfect one draws nothing
        self._pose: geo.Pose = world.robot
        self._frame_heading = world.robot[2]   # the map frame is the start pose (contracts.md)
        self._odom: geo.Pose = (0.0, 0.0, 0.0)
        self._place = world.start_place
        self._distance = 0.0
        self._time = 0.0
        self._seq = -1
        self._region_id: Optional[str] = None
        self._visited: set[str] = set()
        self._known: dict[str, geo.Point] = {}  # place id → odometry-frame position
        self._trajectory: list[geo.Pose] = []
        self.latest: Optional[Observation] = None

    # -- state
    @property
    def pose(self) -> geo.Pose:
        """True pose (x, y, theta) in the world frame."""
        return self._pose

    @property
    def distance(self) -> float:
        """True distance travelled, metres."""
        return self._distance

    @property
    def place(self) -> str:
        return self._place

    @property
    def trajectory(self) -> list[geo.Pose]:
        """True poses, one per observation (the first is the start)."""
        return list(self._trajectory)

    @property
    def visited(self) -> set[str]:
        return set(self._visited)

    @property
    def known_places(self) -> set[str]:
        return set(self._known)

    @property
    def time(self) -> float:
        """Simulated seconds since the start (the observations' stamp)."""
        return self._time

    # -- acting
    def initial_observation(self) -> Observation:
        """Observation seq 0 at the start pose; in known-map mode it reveals the whole world."""
        if self._seq >= 0:
            raise RuntimeError("the initial observation was already taken")
        return self._observe(self._pose, reveal=self.known_map)

    def execute(self, action: Action) -> list[Observation]:
        """Move along `action.path` to `action.target`, one observation per place reached, then
        turn in place to `action.final_heading` when it is given (one more observation). The
        heading is in the map frame, whose x axis is the robot's heading at the start.

        A stop moves nothing; with a `final_heading` it turns in place (docs/contracts.md, what a
        clause carries), else it returns []. A move to the place the robot stands at is a look:
        it turns to `final_heading` if given and observes once (a detector's second look at what
        it may have invented). An invalid action raises WireError (a ValueError) naming the field
        and the problem, and leaves the robot where it was.
        """
        if self._seq < 0:
            raise RuntimeError("take the initial observation before executing actions")
        heading = action.final_heading
        if heading is not None and not (isinstance(heading, (int, float)) and math.isfinite(heading)
                                        and abs(heading) <= 2 * math.pi):
            raise WireError("final_heading", f"must be a finite angle within ±2π radians, got {heading!r}")
        route = [] if action.kind == "stop" else self.check_route(action)
        observations = [self._move_to(place_id) for place_id in route]
        if heading is not None:
            heading = geo.wrap_angle(heading + self._frame_heading)   # map frame → world frame
        if heading is not None and abs(geo.wrap_angle(heading - self._pose[2])) > TURN_TOLERANCE_RAD:
            observations.append(self._turn_to(heading))
        elif action.kind != "stop" and not route:
            observations.append(self._turn_to(self._pose[2]))
        return observations

    def check_route(self, action: Action) -> list[str]:
        """The places `action` would reach in order, or WireError saying why it cannot."""
        nodes, neighbors = self.world.places.nodes, self.world.places.neighbors
        target = action.target
        if target not in nodes:
            raise WireError("target", f"unknown place {target!r}")
        path = list(action.path)
        for i, p in enumerate(path):
            if p not in nodes:
                raise WireError(f"path[{i}]", f"unknown place {p!r}")
        if not path:
            path = self._plan(target)
        if path[0] == self._place:
            path = path[1:]
        if path and path[-1] != target:
            raise WireError("path", f"ends at {path[-1]!r}, not at the target {target!r}")
        if not path and target != self._place:
            raise WireError("path", f"empty, but the robot is at {self._place!r}, not at the target {target!r}")
        previous = self._place
        for i, p in enumerate(path):
            if p not in self._known:
                raise WireError("path", f"place {p!r} has not been seen by the robot")
            if p not in neighbors[previous]:
                raise WireError("path", f"no edge from {previous!r} to {p!r} in the place graph")
            previous = p
        return path

    def _plan(self, target: str) -> list[str]:
        """Breadth-first path over the places the robot knows (an empty action path)."""
        if target not in self._known:
            raise WireError("target", f"place {target!r} has not been seen by the robot")
        parent = {self._place: None}
        queue = [self._place]
        while queue:
            here = queue.pop(0)
            if here == target:
                break
            for n in sorted(self.world.places.neighbors[here]):
                if n in self._known and n not in parent:
                    parent[n] = here
                    queue.append(n)
        if target not in parent:
            raise WireError("target", f"no known route from {self._place!r} to {target!r}")
        path = [target]
        while parent[path[-1]] is not None:
            path.append(parent[path[-1]])
        return path[::-1]

    def _move_to(self, place_id: str) -> Observation:
        x, y = self.world.places.nodes[place_id]
        px, py, pth = self._pose
        step = math.hypot(x - px, y - py)
        heading = math.atan2(y - py, x - px) if step > 1e-9 else pth
        motion = self._config["motion"]
        self._time += step / motion["speed"] + abs(geo.wrap_angle(heading - pth)) / motion["turn_rate"]
        self._distance += step
        self._pose = (x, y, heading)
        self._place = place_id
        return self._observe((px, py, pth))

    def _turn_to(self, heading: float) -> Observation:
        """Rotate in place: the next observation reports the rotation and what the robot now sees."""
        px, py, pth = self._pose
        self._time += abs(geo.wrap_angle(heading - pth)) / self._config["motion"]["turn_rate"]
        self._pose = (px, py, geo.wrap_angle(heading))
        return self._observe((px, py, pth), in_place=True)

    # -- sensing
    def _observe(self, previous: geo.Pose, reveal: bool = False, in_place: bool = False) -> Observation:
        self._seq += 1
        self._visited.add(self._place)
        odometry = self._odometry(previous, in_place)
        pose = self._pose
        objects = [o for o in (self.world.objects if reveal else sensing.visible_objects(self.world, pose))
                   if math.hypot(o.x - pose[0], o.y - pose[1]) >= self._config["sensor"]["min_range"]]
        seen = [(o.label, o.x, o.y) for o in objects] if reveal or self._detector is None else \
            self._detector.report(pose, objects)   # a known map reveals the truth; a camera has faults
        detections = [self._detection(label, x, y, noisy=not reveal) for label, x, y in seen]
        places = self.world.places.nodes if reveal else sensing.visible_places(self.world, pose)
        for pid in places:
            self._learn_place(pid)
        self._known[self._place] = (self._odom[0], self._odom[1])  # where odometry says it stands
        # a revealed world is observed everywhere: its footprint has no range, field-of-view or
        # line-of-sight limit, so the mapper hypothesizes nothing new in it (§7.4's known map)
        walls = [] if reveal else sensing.seen_wall_portions(self.world, pose, self._config["occluders"]["sample"])
        occluders = [(*geo.to_frame(pose, s[0], s[1]), *geo.to_frame(pose, s[2], s[3])) for s in walls]
        sensor = Sensor(range=REVEALED_RANGE_M, fov=2 * math.pi) if reveal else \
            Sensor(range=self.world.sensor.range, fov=self.world.sensor.fov)
        observation = Observation(
            seq=self._seq, stamp=self._time, odometry=odometry, detections=detections,
            region=self._region(pose), sensor=sensor, occluders=occluders, places=self._places(),
            regions=[self._region_extent(r, pose) for r in self.world.regions] if reveal else None)
        self._trajectory.append(pose)
        self.latest = observation
        return observation

    def _odometry(self, previous: geo.Pose, in_place: bool = False) -> Odometry:
        """Relative motion since `previous` (robot frame), noisy when `noise` is on. A turn in
        place reports no translation: the wheels counter-rotate, so only the rotation is uncertain."""
        dx, dy, dth = geo.relative(previous, self._pose)
        odo = self.world.noise["odometry"]
        moved = math.hypot(dx, dy)
        sigma = [odo["base"][k] + odo["per_m"][k] * moved for k in range(3)]
        sigma[2] += odo["per_rad"] * abs(dth)
        if self.noise:
            ex, ey = self._rng.normal(0, sigma[0]), self._rng.normal(0, sigma[1])
            dx, dy, dth = (0.0 if in_place else dx + ex, 0.0 if in_place else dy + ey,
                           geo.wrap_angle(dth + self._rng.normal(0, sigma[2])))
        self._odom = geo.compose(self._odom, dx, dy, dth)
        return Odometry(dx=dx, dy=dy, dtheta=dth, sigma=sigma)

    def _detection(self, label: str, x: float, y: float, noisy: bool) -> Detection:
        rx, ry = geo.to_frame(self._pose, x, y)
        det = self.world.noise["detection"]
        d = math.hypot(rx, ry) if noisy else 0.0
        sigma = [det["base"][k] + det["per_m"][k] * d for k in range(2)]
        if self.noise and noisy:
            rx, ry = rx + self._rng.normal(0, sigma[0]), ry + self._rng.normal(0, sigma[1])
        return Detection(label=label, x=rx, y=ry, sigma=sigma)

    def _learn_place(self, pid: str) -> None:
        """A place first seen gets its odometry-frame position (it keeps it; a visit refines it)."""
        if pid not in self._known:
            x, y = self.world.places.nodes[pid]
            self._known[pid] = geo.from_frame(self._odom, *geo.to_frame(self._pose, x, y))

    def _region(self, pose: geo.Pose) -> Optional[RegionObservation]:
        region = self.world.region_at(pose[0], pose[1])
        if region is None:
            self._region_id = None
            return None
        transition = region.id != self._region_id
        self._region_id = region.id
        return self._region_extent(region, pose, transition)

    @staticmethod
    def _region_extent(region: Region, pose: geo.Pose, transition: bool = False) -> RegionObservation:
        extent = [geo.to_frame(pose, x, y) for x, y in region.polygon]
        return RegionObservation(label=region.label, transition=transition, extent=extent)

    def _places(self) -> Places:
        nodes = [PlaceNode(id=pid, x=x, y=y, frontier=pid not in self._visited)
                 for pid, (x, y) in sorted(self._known.items())]
        edges = [(a, b) for a, b in self.world.places.edges if a in self._known and b in self._known]
        return Places(visited=self._place, nodes=nodes, edges=edges)
