"""`langmap bench soak`: the mapper alone (mapper.bench), or with `--system` the whole loop for a day
of commands.

`--system`: the language peer and the policy are long-lived OS processes (`langmap language`,
`langmap policy`) connected to a hub in this process; each command gets a new world (hydrant/cone
layouts and relations, and the office kitchen, in turn) and so a new mapper, simulated robot and
follower, opened here on the same hub and closed after it. Per window of `--window` commands it
reports success (`record.reached`), the p95 decision latency (fleet.decision_latencies) and, for
every process, resident memory, open files and threads read from /proc: a leak in a peer, a
session or a subscription shows as growth after the first window (the warm-up).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from contextlib import ExitStack
from pathlib import Path

import numpy as np

from bridge import keys
from bridge.session import Peer, free_tcp_endpoint, open_hub
from bridge.sim import peer as sim_peer
from bridge.sim.worlds import hydrant_cone, office_kitchen
from mapper import bench as mapper_bench
from mapper import daemon as mapper_daemon
from policy.runs.follow import follow, wait_alive
from policy.runs.record import reached, score_against

from .fleet import status_cue, decision_latencies
from .table7 import KITCHEN_COMMAND

HYDRANT_COMMANDS = {"behind": "go to the hydrant behind the cone", "nearest": "go to the hydrant nearest the cone"}
LAYOUTS = ("1H1C", "2H1C", "1H2C", "2H2C")
FLAT = 0.10          # memory within 10% of the warm-up window's
STARTUP_S = 90.0


def direction(i: int, seed: int):
    """The i-th command's world and text: the generators in turn, each with its own seed."""
    if i % 5 == 4:
        return office_kitchen.generate(seed=seed + i), KITCHEN_COMMAND
    relation = "behind" if i % 2 == 0 else "nearest"
    world = hydrant_cone.generate(LAYOUTS[i % len(LAYOUTS)], seed=seed + i, sensor_range=10.0, relation=relation)
    return world, HYDRANT_COMMANDS[relation]


def usage(pid: int) -> dict:
    """Resident MB, open files and threads of process `pid` (Linux /proc)."""
    status = dict(line.split(":", 1) for line in Path(f"/proc/{pid}/status").read_text().splitlines() if ":" in line)
    return {"rss_mb": round(int(status["VmRSS"].split()[0]) / 1024, 1), "threads": int(status["Threads"]),
            "files": len(list(Path(f"/proc/{pid}/fd").iterdir()))}


def soak(commands: int, window: int, seed: int, timeout: float) -> dict:
    endpoint = free_tcp_endpoint()
    windows, rows = [], []
    with open_hub(endpoint) as hub, ExitStack() as stack:
        procs = {}
        for component in ("language", "policy"):
            proc = subprocess.Popen([sys.executable, "-m", "bridge.cli", component, "--connect", endpoint],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            stack.callback(proc.wait, 10)
            stack.callback(proc.terminate)
            procs[component] = proc.pid
        procs["bench (mapper, robot-sim, follower)"] = None   # this process: /proc/self
        wait_alive(hub, ("language", "policy"), STARTUP_S)
        started = time.monotonic()
        for i in range(commands):
            world, text = direction(i, seed)
            rows.append(one_command(endpoint, world, text, f"soak-{i}", seed + i, timeout))
            if (i + 1) % window == 0 or i + 1 == commands:
                part = rows[-((i % window) + 1):]
                latencies = [x for r in part for x in r["latencies"]]
                windows.append({
                    "commands": f"{i + 2 - len(part)}-{i + 1}", "reached": sum(r["reached"] for r in part),
                    "of": len(part), "latency_p95_ms": round(float(np.percentile(latencies, 95)) * 1000, 1)
                    if latencies else None, "wall_s": round(time.monotonic() - started, 1),
                    "peers": {name: usage(pid or os.getpid()) for name, pid in procs.items()}})
                print(json.dumps(windows[-1]), file=sys.stderr, flush=True)
    return {"windows": windows, "flat": flatness(windows)}


def one_command(endpoint: str, world, text: str, command_id: str, seed: int, timeout: float) -> dict:
    cues: list = []
    with ExitStack() as stack:
        mapper = stack.enter_context(Peer("mapper", connect=[endpoint]))
        stack.callback(mapper_daemon.serve(mapper, seed=seed).close)
        robot = stack.enter_context(Peer("robot-sim", connect=[endpoint]))
        sim = sim_peer.serve(robot, world, seed=seed)
        stack.callback(sim.close)
        observer = stack.enter_context(Peer("follow", connect=[endpoint], token=False))
        observer.subscribe(keys.status(), lambda k, p: cues.append(status_cue(p)))
        run = follow(observer, text, command_id=command_id, timeout=timeout, robot_pose=lambda: sim.robot.pose)
    score_against(run, world)
    return {"reached": bool(reached(run)), "end": run.end_event, "latencies": decision_latencies(cues)}


def flatness(windows: list[dict]) -> dict:
    """Per process: growth of memory (relative), open files and threads from the warm-up window to the last."""
    if len(windows) < 2:
        return {}
    first, last = windows[0]["peers"], windows[-1]["peers"]
    out = {}
    for name in first:
        growth = last[name]["rss_mb"] / first[name]["rss_mb"] - 1
        out[name] = {"rss_growth": round(growth, 3), "files": last[name]["files"] - first[name]["files"],
                     "threads": last[name]["threads"] - first[name]["threads"],
                     "flat": abs(growth) <= FLAT and last[name]["files"] <= first[name]["files"]
                     and last[name]["threads"] <= first[name]["threads"]}
    return out


def configure(parser, command: str) -> None:
    mapper_bench.configure(parser, command)
    parser.add_argument("--system", action="store_true",
                        help="the whole loop, one command after another, instead of the mapper alone")
    parser.add_argument("--commands", type=int, default=300, help="with --system: commands (default %(default)s)")
    parser.add_argument("--window", type=int, default=100, help="with --system: commands per row (default %(default)s)")
    parser.add_argument("--timeout", type=float, default=120.0, help="with --system: s per command")


def run(args) -> int:
    if not args.system:
        return mapper_bench.run(args)
    if args.commands < 1 or args.window < 1:
        print("langmap bench soak: --commands and --window must be at least 1", file=sys.stderr)
        return 2
    result = soak(args.commands, args.window, args.seed, args.timeout)
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    names = list(result["windows"][0]["peers"])
    print(f"{'commands':<10} {'reached':>8} {'p95 ms':>8} {'wall s':>7}  " + "  ".join(
        f"{n.split()[0]} MB/files/threads" for n in names))
    for w in result["windows"]:
        print(f"{w['commands']:<10} {w['reached']:>4}/{w['of']:<3} {w['latency_p95_ms']!s:>8} {w['wall_s']:>7}  "
              + "  ".join(f"{w['peers'][n]['rss_mb']}/{w['peers'][n]['files']}/{w['peers'][n]['threads']}"
                          for n in names))
    for name, f in result["flat"].items():
        print(f"{name}: memory {f['rss_growth']:+.1%} after warm-up, files {f['files']:+d}, threads {f['threads']:+d}"
              f" -> {'flat' if f['flat'] else 'GROWS'}")
    return 0
