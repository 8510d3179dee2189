"""`langmap bench startup`: what a user waits for before a command does its work.

Each command runs as a whole new process, as a user starts it, several times (the median is
the figure: a process start is noisy on a shared machine), after one unmeasured run that warms
the file and WordNet caches. `say` is timed against a private hub with a reader of the command
key, so it measures start-up and one put, not its wait for a reader. One more run of each
under `python -X importtime` names the imports that cost it most.
"""

from __future__ import annotations

import json
import os
import queue
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

from bridge import keys
from bridge.session import Peer, free_tcp_endpoint, open_hub

# command → (arguments after `langmap`, target wall seconds); targets from the speed issue
TARGETS = {
    "help": (["--help"], None),
    "parse": (["parse", "go to the hydrant behind the cone"], 0.5),
    "say": (["say", "go to the hydrant behind the cone"], 0.3),
    "demo": (["demo"], 5.0),
}
IMPORT_LINE = re.compile(r"import time:\s+\d+ \|\s+(\d+) \|(\s*)(\S+)")


def configure(parser, command: str) -> None:
    parser.add_argument("--runs", type=int, default=5, help="measured runs per command (default %(default)s)")
    parser.add_argument("--demo-runs", type=int, default=3, help="measured runs of `langmap demo` (default %(default)s)")
    parser.add_argument("--commands", default=",".join(TARGETS),
                        help="commands to time, comma-separated (default %(default)s)")
    parser.add_argument("--top", type=int, default=5, help="costliest top-level imports listed per command")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def command_line(name: str, hub: str, importtime: bool = False) -> list[str]:
    argv, _ = TARGETS[name]
    extra = ["--connect", hub] if name == "say" else []
    return [sys.executable, *(["-X", "importtime"] if importtime else []), "-m", "bridge.cli", *argv, *extra]


def user_env() -> dict:
    """The environment as a user's shell has it: bytecode is cached (a sandbox's
    PYTHONDONTWRITEBYTECODE would make every run compile every module again)."""
    return {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def timed(argv: list[str], cwd: str) -> tuple[float, float]:
    """Wall seconds and CPU seconds (user + system) of one whole run of `argv`. On a loaded
    machine the wall time waits for the cores; the CPU time is what the command itself costs."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    done = subprocess.run(argv, cwd=cwd, env=user_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True)
    seconds = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(argv[2:])} exited {done.returncode}: {done.stderr.strip()[-300:]}")
    return seconds, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def costliest_imports(argv: list[str], cwd: str, top: int) -> list[tuple[str, float]]:
    """The top-level imports (those the command's own modules pull in first) by cumulative
    import time, from `python -X importtime`."""
    done = subprocess.run(argv, cwd=cwd, env=user_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True)
    found = []
    for line in done.stderr.splitlines():
        m = IMPORT_LINE.match(line)
        if m and len(m.group(2)) <= 1:
            found.append((m.group(3), int(m.group(1)) / 1e6))
    return sorted(found, key=lambda f: -f[1])[:top]


def measure(args) -> list[dict]:
    names = [n.strip() for n in args.commands.split(",") if n.strip()]
    unknown = [n for n in names if n not in TARGETS]
    if unknown or not names:
        raise ValueError(f"--commands: expected some of {', '.join(TARGETS)}, got {args.commands!r}")
    if args.runs < 1 or args.demo_runs < 1:
        raise ValueError("--runs and --demo-runs: need at least one measured run")
    endpoint = free_tcp_endpoint()
    hub = open_hub(endpoint)
    reader = Peer("language", keys.DEFAULT_ROBOT, listen=["tcp/127.0.0.1:0"], connect=[endpoint])
    reader.subscribe(keys.command(keys.DEFAULT_ROBOT), None, inbox=queue.Queue())
    env_cwd = tempfile.mkdtemp(prefix="langmap-startup-")   # the demo writes its picture here
    rows = []
    try:
        for name in names:
            argv = command_line(name, endpoint)
            timed(argv, env_cwd)                              # warm the caches
            runs = args.demo_runs if name == "demo" else args.runs
            samples, cpu = zip(*(timed(argv, env_cwd) for _ in range(runs)))
            target = TARGETS[name][1]
            median = statistics.median(samples)
            rows.append({"command": name, "runs": runs, "median_s": median, "min_s": min(samples),
                         "max_s": max(samples), "cpu_median_s": statistics.median(cpu), "target_s": target,
                         "met": None if target is None else median <= target,
                         "imports": costliest_imports(command_line(name, endpoint, True), env_cwd, args.top)})
            print(f"  {name}: median {median:.2f} s over {runs} runs", file=sys.stderr, flush=True)
    finally:
        reader.close()
        hub.close()
    return rows


def run(args) -> int:
    try:
        rows = measure(args)
    except (ValueError, RuntimeError) as exc:
        print(f"langmap bench startup: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps({"schema": "langmap.bench.startup/1", "load": os.getloadavg()[0], "rows": rows}))
        return 0
    print(f"whole-process wall time, s (median of N runs after a warm-up; cpu: median user + system s; "
          f"load average {os.getloadavg()[0]:.1f})")
    print(f"{'command':>8} {'N':>3} {'median':>7} {'min':>6} {'max':>6} {'cpu':>6} {'target':>7}  "
          "costliest imports (cumulative s)")
    for r in rows:
        target = "-" if r["target_s"] is None else f"{r['target_s']:.1f} {'ok' if r['met'] else 'MISS'}"
        imports = ", ".join(f"{m} {s:.2f}" for m, s in r["imports"])
        print(f"{r['command']:>8} {r['runs']:>3} {r['median_s']:>7.2f} {r['min_s']:>6.2f} {r['max_s']:>6.2f} "
              f"{r['cpu_median_s']:>6.2f} {target:>7}  {imports}")
    return 0
