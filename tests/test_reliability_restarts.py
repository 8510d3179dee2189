"""Every peer survives the others (docs/reliability.md): each peer, an OS process, is killed with
SIGKILL mid-command and started again; the command still ends, arrived or with a `gave_up` status
saying why, never a silent hang. The mapper is the hub: the others reconnect to it by themselves.
"""

import queue
import signal
import subprocess
import time

import pytest

from bridge import keys
from bridge.messages import Status
from bridge.session import Peer, free_tcp_endpoint
from bridge.sim.world import dump_world
from bridge.sim.worlds import hydrant_cone
from policy.runs.follow import COMPONENTS, wait_alive
from tests.test_multiprocess_follow import _logs, langmap, private_config, processes  # noqa: F401 (fixture)

TEXT = "go to the hydrant behind the cone"
STARTUP_S = 60.0
RUN_S = 120.0          # bounded: the policy gives up a wait after configs/policy.yaml's give_up_after


class Robot:
    """The four peers of one robot as processes around the mapper's hub, and the status stream."""

    def __init__(self, tmp_path, processes):
        world = hydrant_cone.generate("1H1C", seed=0, sensor_range=10.0, relation="behind")
        self.world_path = tmp_path / "world.yaml"
        dump_world(world.raw, self.world_path)
        self.config, self.hub, self.language_endpoint = private_config(tmp_path), free_tcp_endpoint(), free_tcp_endpoint()
        self.state = tmp_path / "mapper-state"
        self.commands = {
            "mapper": ["mapper", "--listen", self.hub, "--state-dir", str(self.state)],
            "language": ["language", "--listen", self.language_endpoint, "--connect", self.hub],
            "policy": ["policy", "--connect", self.hub],
            "robot-sim": ["robot-sim", "--world", str(self.world_path), "--connect", self.hub],
        }
        self.start_process = processes
        self.procs = {name: self.start(name) for name in self.commands}

    def start(self, name):
        return self.start_process(langmap(*self.commands[name], config=self.config))

    def kill_and_restart(self, name):
        proc = self.procs[name]
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
        self.procs[name] = self.start(name)


def follow_with_a_kill(tmp_path, processes, victim):
    """Say TEXT; at the policy's first decision kill `victim` and restart it; the events until the
    policy ends the command (or RUN_S passes)."""
    robot = Robot(tmp_path, processes)
    with Peer("test", config=robot.config, connect=[robot.hub], token=False) as observer:
        statuses: queue.Queue = queue.Queue()
        observer.subscribe(keys.status(), lambda k, payload: statuses.put(Status.from_json(payload)))
        try:
            wait_alive(observer, COMPONENTS, timeout=STARTUP_S)
        except Exception:
            pytest.fail("peers did not come up:\n" + _logs(list(robot.procs.values())))
        say = subprocess.run(langmap("say", TEXT, "--id", "k1", "--connect", robot.language_endpoint,
                                     config=robot.config), capture_output=True, text=True, timeout=60)
        assert say.returncode == 0, say.stderr
        events, killed = [], False
        deadline = time.monotonic() + RUN_S
        while time.monotonic() < deadline:
            try:
                status = statuses.get(timeout=1.0)
            except queue.Empty:
                continue
            events.append((status.component, status.event, status.detail.get("reason")))
            if status.component == "policy" and status.detail.get("command_id") == "k1":
                if status.event == "decision" and not killed:
                    robot.kill_and_restart(victim)
                    killed = True
                elif status.event in ("arrived", "gave_up"):
                    break
        assert killed, events
        return robot, observer, events


def ended(events):
    return next(((e, reason) for c, e, reason in events if c == "policy" and e in ("arrived", "gave_up")), None)


@pytest.mark.parametrize("victim", ["mapper", "language", "policy"])
def test_a_peer_killed_mid_command_comes_back_and_the_command_arrives(tmp_path, processes, victim):
    robot, _, events = follow_with_a_kill(tmp_path, processes, victim)
    assert ended(events) == ("arrived", None), f"{events[-30:]}\n" + _logs(list(robot.procs.values()))
    if victim == "policy":
        assert ("language", "resent", None) in events


def test_a_robot_killed_mid_command_ends_it_with_a_status_saying_why(tmp_path, processes):
    robot, _, events = follow_with_a_kill(tmp_path, processes, "robot-sim")
    end = ended(events)
    assert end is not None and end[0] == "gave_up" and "started again" in end[1], events[-30:]


def test_a_command_said_while_the_language_peer_is_down_is_refused_to_the_sender(tmp_path, processes):
    robot = Robot(tmp_path, processes)
    with Peer("test", config=robot.config, connect=[robot.hub], token=False) as observer:
        wait_alive(observer, COMPONENTS, timeout=STARTUP_S)
        proc = robot.procs["language"]
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
        wait_until_gone = time.monotonic() + 30
        while "language" in observer.alive() and time.monotonic() < wait_until_gone:
            time.sleep(0.2)
        say = subprocess.run(langmap("say", TEXT, "--wait", "3", "--connect", robot.hub, config=robot.config),
                             capture_output=True, text=True, timeout=60)
        assert say.returncode == 1 and "nobody reads" in say.stderr, say
