"""`langmap robot-sim`: the simulated robot as a peer on the wire (the shell of `SimRobot`).

It speaks only the wire contract (docs/architecture.md), so a real robot bridge can take its place:
observations out on `langmap/<robot>/observations`, actions in from
`langmap/<robot>/policy/action`, progress on `status`, rejected actions on `errors`
(docs/contracts.md, the follow loop).
"""

from __future__ import annotations

import json
import sys
import threading
from pathlib import Path
from typing import Optional

from bridge import keys
from bridge.messages import Action, Observation
from bridge.session import Peer, StopSignal

from . import detector
from .config import load_config
from .robot import SimRobot
from .world import World, load_world


class SimServer:
    """A `SimRobot` served on a Peer; `.robot` is the core, `.close()` stops serving."""

    def __init__(self, peer: Peer, robot: SimRobot, republish_s: float):
        self.peer, self.robot = peer, robot
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._key = keys.observations(peer.robot)
        self.sdc_breaks: list[int] = []  # trajectory indices where a new SDC's actions begin
        self._last_sdc: Optional[tuple] = None
        first = robot.initial_observation()
        peer.subscribe(keys.policy_action(peer.robot), self._on_action)
        self._publish([first])
        peer.status("started", observation_seq=0, place=robot.place, world=robot.world.name,
                    known_map=robot.known_map, **self._where())
        self._republisher = threading.Thread(target=self._republish, args=(republish_s,),
                                             name="robot-sim:republish", daemon=True)
        self._republisher.start()

    def _where(self) -> dict:
        return {"pose": list(self.robot.pose), "distance": self.robot.distance, "sim_time": self.robot.time}

    def _publish(self, observations: list[Observation]) -> None:
        for observation in observations:
            self.peer.put(self._key, observation)

    def _republish(self, period: float) -> None:
        """While idle, repeat the latest observation (same seq) so late joiners catch up."""
        while not self._stop.wait(period):
            if self._lock.acquire(blocking=False):
                try:
                    self._publish([self.robot.latest])
                finally:
                    self._lock.release()

    def _on_action(self, key: str, payload: bytes) -> None:
        if self._stop.is_set():
            return
        action = Action.from_json(payload)  # a WireError is reported on errors by the Peer
        with self._lock:
            try:
                observations = self.robot.execute(action)
            except ValueError as exc:
                self.peer.report_error(key, exc, payload)
                return
            self._publish(observations)
            if observations and self._last_sdc not in (None, (action.command_id, action.sdc_index)):
                self.sdc_breaks.append(len(self.robot.trajectory) - len(observations) - 1)
            if observations:
                self._last_sdc = (action.command_id, action.sdc_index)
            detail = dict(observation_seq=self.robot.latest.seq, target=action.target, place=self.robot.place,
                          command_id=action.command_id, sdc_index=action.sdc_index, **self._where())
            self.peer.status("stopped" if action.kind == "stop" else "action_done", **detail)

    def run_record(self) -> dict:
        """The path so far for `langmap render --trajectory`: true poses and SDC starts."""
        return {"points": [list(p) for p in self.robot.trajectory], "sdc_breaks": list(self.sdc_breaks),
                "distance": self.robot.distance, "world": self.robot.world.name}

    def close(self) -> None:
        self._stop.set()
        self._republisher.join(timeout=2)


def serve(peer: Peer, world: World, seed: int = 0, known_map: bool = False, noise: bool = True,
          config: Optional[dict] = None) -> SimServer:
    """Serve a simulated robot in `world` on an open Peer (docs/contracts.md)."""
    config = config or load_config()
    robot = SimRobot(world, seed=seed, noise=noise, known_map=known_map, config=config)
    return SimServer(peer, robot, float(config["peer"]["republish_s"]))


def configure(parser, command: str) -> None:
    parser.add_argument("--world", required=True, help="world file (YAML, docs/contracts.md)")
    parser.add_argument("--known-map", action="store_true",
                        help="reveal the whole world in the first observation (the thesis' known-map baseline)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the odometry and detection noise")
    parser.add_argument("--no-noise", action="store_true", help="exact odometry and detections")
    parser.add_argument("--trajectory-out", default=None, metavar="FILE.json",
                        help="on exit, write the true path by SDC (for langmap render --trajectory)")
    detector.add_arguments(parser)


def run(args) -> int:
    try:
        world = detector.with_faults(load_world(args.world), detector.faults_from_args(args))
    except ValueError as exc:   # a WorldError, or a bad detector flag
        print(f"langmap robot-sim: {exc}", file=sys.stderr)
        return 2
    stop = StopSignal()
    with Peer.from_args("robot-sim", args) as peer:
        server = serve(peer, world, seed=args.seed, known_map=args.known_map, noise=not args.no_noise)
        print(f"robot-sim: world {world.name!r} ({len(world.places.nodes)} places, {len(world.objects)} objects); "
              f"observations on {keys.observations(args.robot)}, actions from {keys.policy_action(args.robot)}",
              flush=True)
        try:
            stop.wait()
        finally:
            server.close()
            if args.trajectory_out:
                Path(args.trajectory_out).write_text(json.dumps(server.run_record()), encoding="utf-8")
    return 0
