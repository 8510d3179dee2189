"""Peers as OS processes (docs/reliability.md): alive means serving, SIGTERM ends every peer cleanly,
and refused huge payloads leave no memory behind.

Every wait is bounded; memory is read from /proc (resident set), never timed.
"""

import json
import signal
import subprocess
import sys
import time

import pytest

from bridge import keys
from bridge.session import Peer
from mapper.core import Mapper
from mapper.daemon import fingerprint
from mapper.config import load_config
from mapper.persist import JOURNAL, Persistent
from mapper.journal import scan
from mapper.scripted import ScriptedRobot
from tests.conftest import wait_until

OBJECTS = [("cone", 4.0, 2.0), ("hydrant", 6.0, -1.0), ("chair", 7.0, 1.0)]


def langmap(*argv):
    return subprocess.Popen([sys.executable, "-m", "bridge.cli", *argv], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def user(endpoint) -> Peer:
    peer = Peer("user", listen=[], connect=[endpoint], token=False)
    assert peer.wait_for_peer(30.0)
    return peer


def resident_mb(pid: int) -> float:
    with open(f"/proc/{pid}/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS")) / 1024


def journal_of(state_dir, records: int, particles: int) -> None:
    """A state dir whose journal holds `records` observations after its first snapshot."""
    config = load_config()
    config["particles"] = particles
    store = Persistent(state_dir, lambda: Mapper(config, 0), fingerprint(config, 0), 10 ** 6, 64, 0.2)
    robot = ScriptedRobot(OBJECTS)
    for i in range(records):
        obs = robot.move((0.3 * i, 0.0, 0.0))
        store.fold("observations", obs.to_json().encode(), store.mapper.checked(obs))
    store.close()


def test_the_mapper_is_alive_only_once_it_answers_after_replaying_its_journal(endpoint, tmp_path):
    journal_of(tmp_path, 300, 30)
    proc = langmap("mapper", "--listen", endpoint, "--state-dir", str(tmp_path), "--particles", "30")
    try:
        with user(endpoint) as peer:
            wait_until(lambda: "mapper" in peer.alive(0.5), timeout=120, interval=0.01)
            replies = [r for r in peer.query(keys.map_query() + "?summary", timeout=0.3) if r.ok]
            assert replies and json.loads(replies[0].payload)["replayed"] == 300
    finally:
        proc.kill()
        proc.communicate(timeout=10)


def test_sigterm_ends_the_mapper_cleanly_with_a_final_snapshot(endpoint, tmp_path):
    proc = langmap("mapper", "--listen", endpoint, "--state-dir", str(tmp_path), "--particles", "6")
    with user(endpoint) as peer:
        wait_until(lambda: "mapper" in peer.alive(0.5), timeout=60)
        robot = ScriptedRobot(OBJECTS)
        for i in range(3):
            peer.put(keys.observations(), robot.move((0.5 * i, 0.0, 0.0)))
        wait_until(lambda: json.loads(peer.query(keys.map_query() + "?summary")[0].payload)["observation_seq"] == 2,
                   timeout=30)
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=30)
        assert proc.returncode == 0, err
        wait_until(lambda: "mapper" not in peer.alive(0.5), timeout=10)   # the token is withdrawn
    assert [kind for kind, _ in scan(tmp_path / JOURNAL)[0]] == ["epoch"]   # nothing left to replay


@pytest.mark.parametrize("argv", [["policy"], ["language"]])
def test_sigterm_ends_a_peer_with_rc_0(endpoint, argv, hub):
    proc = langmap(*argv, "--connect", endpoint, "--listen", "tcp/127.0.0.1:0")
    name = argv[0]
    try:
        wait_until(lambda: name in hub.alive(0.5), timeout=120)
    finally:
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=30)
    assert proc.returncode == 0, err
    assert "Traceback" not in err


def test_rejected_huge_payloads_leave_the_mappers_memory_where_it_was(endpoint):
    proc = langmap("mapper", "--listen", endpoint, "--particles", "4")
    try:
        with user(endpoint) as peer:
            wait_until(lambda: "mapper" in peer.alive(0.5), timeout=60)
            time.sleep(1.0)   # settled after start-up
            before = resident_mb(proc.pid)
            huge = b'{"schema": "langmap.observation/1", "pad": "' + b"a" * (10 * 1024 * 1024) + b'"}'
            for _ in range(60):
                peer.put(keys.observations(), huge, block=True)
            summary = wait_until(lambda: json.loads(peer.query(keys.map_query() + "?summary")[0].payload), timeout=30)
            after = resident_mb(proc.pid)
    finally:
        proc.kill()
        proc.communicate(timeout=10)
    assert summary["folded_observations"] == 0
    assert after - before < 100, f"resident memory grew from {before:.0f} to {after:.0f} MB"
