"""`langmap bench fleet --robots N`: N robots follow directions at once through one router.

One `langmap router` (bridge/router.py, zenoh's router mode, an ACL per robot id) in this
process; each robot is its own OS process holding its mapper, language peer, policy and
simulated robot, every one a client-mode Peer authenticated as that robot, so all of their
traffic crosses the router (docs/reliability.md, "A fleet"). Each robot follows `--commands`
directions in hydrant/cone worlds of its own seed, one after another.

Decision latency is what the robot waits for: from its `action_done` (or the language peer's
`parsed`, for a command's first decision) to the policy's next `decision`, both heard by the
robot's follower, so one clock measures both. Success is `record.reached`.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import secrets
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from contextlib import ExitStack
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from bridge import keys
from bridge.access import ACCESS_OFF
from bridge.config import config_path
from bridge.messages import Status
from bridge.router import open_router
from bridge.session import Credentials, Peer, free_tcp_endpoint
from bridge.sim import peer as sim_peer
from bridge.sim.worlds import hydrant_cone
from language import peer as language_peer
from mapper import daemon as mapper_daemon
from policy import peer as policy_peer
from policy.runs.follow import follow
from policy.runs.record import reached, score_against

CLIENT_CONFIG = config_path("client.json5")
TEXT = "go to the hydrant behind the cone"
CONFIGS = ("1H1C", "2H1C", "1H2C")   # the thesis' Table 7.4 layouts, one per command in turn
# the events that let a decision be made: the clock of the next decision starts at them
DECISION_CUES = {("language", "parsed"), ("robot-sim", "action_done")}


@dataclass
class RobotResult:
    robot: str
    latencies: list[float] = field(default_factory=list)   # s, per decision
    reached: list[bool] = field(default_factory=list)       # per command
    ends: list[str] = field(default_factory=list)


def follow_as_robot(robot: str, endpoint: str, credentials: str, password: str, commands: int,
                    seed: int, timeout: float) -> RobotResult:
    """One robot: its four peers and a follower, all through the router; `commands` directions."""
    result = RobotResult(robot)
    cues: list[tuple[float, str, str]] = []

    def peer(component):
        return Peer(component, robot, config=CLIENT_CONFIG, connect=[endpoint],
                    credentials=Credentials(robot, password, credentials, ACCESS_OFF))

    for i in range(commands):
        world = hydrant_cone.generate(CONFIGS[i % len(CONFIGS)], seed=seed + i, sensor_range=10.0,
                                      relation="behind")
        with ExitStack() as stack:
            opened = {name: stack.enter_context(peer(name)) for name in ("mapper", "language", "policy", "robot-sim")}
            for handle in (mapper_daemon.serve(opened["mapper"], seed=seed),
                           language_peer.serve(opened["language"]),
                           policy_peer.serve(opened["policy"], seed=seed)):
                stack.callback(handle.close)
            sim = sim_peer.serve(opened["robot-sim"], world, seed=seed + i)
            stack.callback(sim.close)
            observer = stack.enter_context(peer("follow"))
            observer.subscribe(keys.status(robot), lambda k, p: cues.append(status_cue(p)))
            run = follow(observer, TEXT, command_id=f"{robot}-{i}", timeout=timeout,
                         robot_pose=lambda: sim.robot.pose)
        score_against(run, world)
        result.reached.append(bool(reached(run)))
        result.ends.append(run.end_event)
        result.latencies += decision_latencies(cues)
        cues.clear()
    return result


def status_cue(payload: bytes) -> tuple[float, str, str]:
    status = Status.from_json(payload)
    return time.monotonic(), status.component, status.event


def decision_latencies(cues: list[tuple[float, str, str]]) -> list[float]:
    """Seconds from each cue to the decision that follows it (a cue with no decision after it
    counts nothing)."""
    out, since = [], None
    for at, component, event in sorted(cues):
        if (component, event) in DECISION_CUES:
            since = at
        elif (component, event) == ("policy", "decision") and since is not None:
            out.append(at - since)
            since = None
    return out


def run_fleet(robots: int, commands: int, seed: int = 0, timeout: float = 300.0) -> tuple[list[RobotResult], float]:
    """Every robot at once, each in its own process, through one router; (results, wall time s)."""
    ids = [f"fleet{i}" for i in range(robots)]
    passwords = {robot: secrets.token_hex(8) for robot in ids}
    with tempfile.TemporaryDirectory() as tmp:
        credentials = Path(tmp) / "fleet.txt"
        credentials.write_text("".join(f"{r}:{p}\n" for r, p in passwords.items()))
        endpoint = free_tcp_endpoint()
        started = time.monotonic()
        with open_router([endpoint], credentials), \
                ProcessPoolExecutor(max_workers=robots, mp_context=multiprocessing.get_context("spawn")) as pool:
            futures = [pool.submit(follow_as_robot, robot, endpoint, str(credentials), passwords[robot], commands,
                                   seed + 100 * n, timeout) for n, robot in enumerate(ids)]
            results = [f.result() for f in futures]
        return results, time.monotonic() - started


def table(results: list[RobotResult]) -> list[dict]:
    rows = []
    for r in results:
        lat = np.array(r.latencies) * 1000 if r.latencies else np.array([np.nan])
        rows.append({"robot": r.robot, "commands": len(r.reached), "reached": sum(r.reached),
                     "decisions": len(r.latencies), "latency_p50_ms": round(float(np.median(lat)), 1),
                     "latency_p95_ms": round(float(np.percentile(lat, 95)), 1),
                     "latency_max_ms": round(float(np.max(lat)), 1), "ends": r.ends})
    return rows


def configure(parser, command: str) -> None:
    parser.add_argument("--robots", type=int, default=4, help="robots at once (default %(default)s)")
    parser.add_argument("--commands", type=int, default=2, help="directions per robot (default %(default)s)")
    parser.add_argument("--seed", type=int, default=0, help="world and noise seed (default %(default)s)")
    parser.add_argument("--timeout", type=float, default=300.0, help="s per direction before giving up")
    parser.add_argument("--json", action="store_true", help="print the results as JSON")


def run(args) -> int:
    if args.robots < 1 or args.commands < 1:
        print("langmap bench fleet: --robots and --commands must be at least 1", file=sys.stderr)
        return 2
    results, wall = run_fleet(args.robots, args.commands, args.seed, args.timeout)
    rows = table(results)
    everything = [x * 1000 for r in results for x in r.latencies]
    summary = {"robots": args.robots, "commands_per_robot": args.commands, "wall_s": round(wall, 1),
               "reached": sum(r["reached"] for r in rows), "commands": sum(r["commands"] for r in rows),
               "latency_p50_ms": round(float(np.median(everything)), 1) if everything else None,
               "latency_p95_ms": round(float(np.percentile(everything, 95)), 1) if everything else None,
               "load_average": [round(x, 2) for x in os.getloadavg()]}
    if args.json:
        print(json.dumps({"summary": summary, "robots": rows}, indent=2))
        return 0
    print(f"{'robot':<8} {'reached':>8} {'decisions':>9} {'p50 ms':>8} {'p95 ms':>8} {'max ms':>8}  ends")
    for r in rows:
        print(f"{r['robot']:<8} {r['reached']:>4}/{r['commands']:<3} {r['decisions']:>9} {r['latency_p50_ms']:>8} "
              f"{r['latency_p95_ms']:>8} {r['latency_max_ms']:>8}  {','.join(r['ends'])}")
    print(f"all      {summary['reached']:>4}/{summary['commands']:<3} {len(everything):>9} "
          f"{summary['latency_p50_ms']:>8} {summary['latency_p95_ms']:>8}  wall {summary['wall_s']} s, "
          f"load average {summary['load_average']}")
    return 0
