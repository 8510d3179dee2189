"""Crash safety: `kill -9` the mapper daemon, restart it, and it serves the distribution it
last published; a torn or corrupt journal tail is reported and cut, nothing before it lost."""

import json
import queue
import signal
import subprocess
import sys

import pytest

from bridge import keys
from mapper.journal import scan
from bridge.messages import Annotations, Entity, MapDistribution, Relation
from bridge.session import Peer
from mapper.core import Mapper
from mapper.persist import JOURNAL, Persistent
from mapper.scripted import ScriptedRobot, behind
from tests.conftest import wait_until

OBJECTS = [("cone", 4.0, 2.0), ("cone", 4.0, -2.0), ("hydrant", *behind((4.0, -2.0), 1.5)), ("chair", 7.0, 1.0)]
ANNOTATIONS = Annotations(command_id="c1", entities=[Entity(ref="e0", label="hydrant"), Entity(ref="e1", label="cone")],
                          relations=[Relation(relation="behind", figure="e0", ground="e1")])
POSES = [(0.5 * i, 0.2 * (i % 3), 0.05 * i) for i in range(22)]


def start(endpoint, state_dir):
    return subprocess.Popen([sys.executable, "-m", "bridge.cli", "mapper", "--listen", endpoint, "--state-dir",
                             str(state_dir), "--particles", "12", "--seed", "3", "--snapshot-every", "7",
                             "--log-level", "INFO"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def ask(peer, selector):
    replies = [r for r in peer.query(selector, timeout=3.0) if r.ok]
    return replies[0].payload if replies else None


def connected(endpoint):
    peer = Peer("user", listen=[], connect=[endpoint])
    assert peer.wait_for_peer(20.0)
    wait_until(lambda: ask(peer, keys.map_query() + "?summary"), timeout=30.0)
    return peer


def kill(proc):
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=10)


def test_kill_9_and_restart_serves_the_last_published_distribution(endpoint, tmp_path):
    state = tmp_path / "state"
    proc = start(endpoint, state)
    try:
        with connected(endpoint) as user:
            stream = queue.Queue()
            user.subscribe(keys.map_distribution(), lambda k, p: stream.put(p))
            robot = ScriptedRobot(OBJECTS)
            last = None
            for i, pose in enumerate(POSES):     # 22 observations and an annotation: snapshots at 7, 14, 21
                user.put(keys.observations(), robot.move(pose))
                if i == 3:
                    user.put(keys.annotations(), ANNOTATIONS)
                while last is None or MapDistribution.from_json(last).observation_seq < i:
                    last = stream.get(timeout=20)
            published = MapDistribution.from_json(last)
            assert published.observation_seq == 21 and published.command_id == "c1"
            assert published.seq == 23
            assert ask(user, keys.map_query()) == last
    finally:
        kill(proc)
    assert [kind for kind, _ in scan(state / JOURNAL)[0]] == ["epoch", "observations", "observations"]

    proc = start(endpoint, state)
    try:
        with connected(endpoint) as user:
            restored = ask(user, keys.map_query())
            summary = json.loads(ask(user, keys.map_query() + "?summary"))
    finally:
        kill(proc)
    assert restored == last                      # same seq, same particles, same weights: byte for byte
    assert summary["seq"] == 23 and summary["replayed"] == 2 and summary["snapshot_epoch"] == 3
    assert summary["journal_cut_bytes"] == 0

    torn = b"\x40\x00\x00\x00\x12\x34\x56\x78" + b'{"schema": "langmap.obs'   # header, half a body
    with open(state / JOURNAL, "ab") as f:       # a record torn by the crash
        f.write(torn)
    proc = start(endpoint, state)
    try:
        with connected(endpoint) as user:
            again = ask(user, keys.map_query())
            summary = json.loads(ask(user, keys.map_query() + "?summary"))
            robot.seq = 21
            user.put(keys.observations(), robot.move((11.0, 0.0, 0.0)))
            wait_until(lambda: json.loads(ask(user, keys.map_query() + "?summary"))["observation_seq"] == 22,
                       timeout=20)
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)   # a clean stop fsyncs a snapshot: slow on a busy disk
    assert again == last
    assert summary["journal_cut_bytes"] == len(torn) and "torn record" in summary["journal_cut_reason"]
    assert "torn record" in err and "cut a bad tail" in out
    assert [kind for kind, _ in scan(state / JOURNAL)[0]] == ["epoch"]   # a clean stop snapshots: nothing to replay


def folded(state_dir, inputs, snapshot_every=4, seed=0):
    store = Persistent(state_dir, lambda: Mapper({"particles": 8}, seed), {"seed": seed}, snapshot_every, 64, 0.2)
    for kind, message in inputs:
        store.fold(kind, message.to_json().encode(), store.mapper.checked(message))
    store.close()
    return store


def inputs(n):
    robot = ScriptedRobot(OBJECTS)
    out = [("observations", robot.move(pose)) for pose in POSES[:n]]
    return out[:2] + [("annotations", ANNOTATIONS)] + out[2:]


def test_a_corrupt_last_record_is_cut_and_every_record_before_it_is_kept(tmp_path):
    folded(tmp_path / "a", inputs(10))           # 11 inputs: a snapshot after 4 and 8, 3 in the journal
    journal = tmp_path / "a" / JOURNAL
    data = bytearray(journal.read_bytes())
    data[-5] ^= 0xFF                             # a flipped bit in the last record's body
    journal.write_bytes(bytes(data))
    restored = Persistent(tmp_path / "a", lambda: Mapper({"particles": 8}, 0), {"seed": 0}, 4, 64, 0.2)
    assert "checksum mismatch" in restored.recovery.reason and restored.replayed == 2
    reference = folded(tmp_path / "b", inputs(10)[:10])
    assert restored.mapper.distribution() == reference.mapper.distribution()
    assert restored.mapper.observation_seq == 8


def test_a_state_dir_refuses_a_mapper_with_other_parameters(tmp_path):
    folded(tmp_path, inputs(3), seed=0)
    with pytest.raises(ValueError, match="seed"):
        Persistent(tmp_path, lambda: Mapper({"particles": 8}, 1), {"seed": 1}, 4, 64, 0.2)
