"""Every part its own OS process on loopback: the deployment of a real robot.

`langmap mapper` listens on a private port; `language`, `policy` and `robot-sim` connect to
it; `langmap say` sends the direction; the robot must stop within 1.5 m of the hydrant
(its end pose read from the status stream), and `langmap watch` in yet another process
sees the distribution stream. Every process is killed at the end; every wait is bounded.
"""

import json
import math
import queue
import subprocess
import sys
import time

import pytest

from bridge import keys
from bridge.messages import Status
from bridge.session import Peer, free_tcp_endpoint
from bridge.sim.worlds import hydrant_cone
from bridge.sim.world import dump_world
from policy.runs.follow import COMPONENTS, wait_alive
from policy.runs.record import SUCCESS_RADIUS_M

TEXT = "go to the hydrant behind the cone"
STARTUP_S = 40.0
RUN_S = 45.0


def langmap(*argv, config):
    return [sys.executable, "-m", "bridge.cli", *argv, "--config", str(config)]


@pytest.fixture
def processes(tmp_path):
    """Start processes (output to files: a full pipe would block a chatty daemon); kill all at the end."""
    started = []

    def start(cmd):
        path = tmp_path / f"{len(started)}-{cmd[3]}.log"
        with open(path, "w") as log:
            proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        proc.log = path
        started.append(proc)
        return proc

    yield start
    for proc in started:
        if proc.poll() is None:
            proc.terminate()
    for proc in started:
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=5)


def private_config(tmp_path):
    """A Zenoh config that connects nowhere by default: --listen/--connect say where."""
    path = tmp_path / "zenoh.json5"
    path.write_text(json.dumps({"mode": "peer", "scouting": {"multicast": {"enabled": False},
                                                             "gossip": {"enabled": True}},
                                "listen": {"endpoints": ["tcp/127.0.0.1:0"]}, "connect": {"endpoints": []}}))
    return path


def test_separate_processes_follow_a_direction_to_the_hydrant(tmp_path, processes):
    world = hydrant_cone.generate("1H1C", seed=0, sensor_range=10.0, relation="behind")
    world_path = tmp_path / "world.yaml"
    dump_world(world.raw, world_path)
    hydrant = world.goal
    config = private_config(tmp_path)
    hub, language_endpoint = free_tcp_endpoint(), free_tcp_endpoint()
    daemons = [processes(langmap("mapper", "--listen", hub, config=config))]
    for cmd in (["language", "--listen", language_endpoint], ["policy"], ["robot-sim", "--world", str(world_path)]):
        daemons.append(processes(langmap(*cmd, "--connect", hub, config=config)))

    watch = processes(langmap("watch", "--count", "1", "--timeout", str(STARTUP_S + RUN_S),
                              "--connect", hub, config=config))
    with Peer("test", config=config, connect=[hub]) as observer:
        statuses: queue.Queue = queue.Queue()
        observer.subscribe(keys.status(), lambda k, payload: statuses.put(Status.from_json(payload)))
        try:
            wait_alive(observer, COMPONENTS, timeout=STARTUP_S)
        except Exception:
            pytest.fail("peers did not come up:\n" + _logs(daemons))
        # `say` puts at once and exits: Zenoh peers do not forward for each other, so it
        # talks to the peer that reads commands directly (see the report on bridge.client.say)
        say = subprocess.run(langmap("say", TEXT, "--id", "mp1", "--connect", language_endpoint, config=config),
                             capture_output=True, text=True, timeout=30)
        assert say.returncode == 0, say.stderr

        end_pose, events = None, []
        deadline = time.monotonic() + RUN_S
        while time.monotonic() < deadline and (end_pose is None or ("policy", "arrived") not in events):
            try:
                status = statuses.get(timeout=1.0)
            except queue.Empty:
                continue
            if status.detail.get("command_id") not in (None, "mp1"):
                continue
            events.append((status.component, status.event))
            if status.component == "robot-sim" and status.event == "stopped":
                end_pose = status.detail.get("pose")
        assert end_pose is not None, f"the robot never acknowledged a stop; status events: {events[-20:]}\n" \
                                     + _logs(daemons)
        assert ("policy", "arrived") in events, events
        assert math.hypot(end_pose[0] - hydrant.x, end_pose[1] - hydrant.y) <= SUCCESS_RADIUS_M

    assert watch.wait(timeout=RUN_S) == 0, _logs([watch])
    assert watch.log.read_text().startswith("seq="), _logs([watch])

    # `langmap follow --connect` attaches to the running daemons and follows a second direction
    # from where the robot stands (the policy's verdict there is its own: only the plumbing is checked)
    attached = subprocess.run(langmap("follow", "--connect", hub, "--world", str(world_path), "--json",
                                      "--max-steps", "5", "--timeout", str(RUN_S), "go to the cone", config=config),
                              capture_output=True, text=True, timeout=RUN_S + 30)
    assert attached.returncode == 0, attached.stderr
    out = json.loads(attached.stdout)
    assert out["end"] in ("arrived", "gave_up", "max_steps") and out["decisions"] >= 1, out
    assert (out["pose_source"], out["sdcs_total"]) == ("robot status", 1), out
    assert out["distance_source"] == "place path" and out["distance_m"] >= 0 and len(out["end_pose"]) == 3


def _logs(procs) -> str:
    """What each process printed (its tail), and whether it exited: for failure messages."""
    out = []
    for proc in procs:
        state = "running" if proc.poll() is None else f"exited {proc.returncode}"
        out.append(f"--- {' '.join(proc.args[3:5])} ({state}):\n{proc.log.read_text()[-1500:]}")
    return "\n".join(out)
