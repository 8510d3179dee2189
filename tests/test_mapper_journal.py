"""The journal keeps every accepted record and cuts a damaged tail at the last valid one; the
mapper journals each accepted payload as it arrived, checked once, and replays it to the same state."""

import functools
import json

from hypothesis import given, settings
from hypothesis import strategies as st

from bridge import keys
from bridge.messages import Detection, Observation, Odometry
from mapper import checks
from mapper.checks import admitted
from mapper.config import load_config
from mapper.core import Mapper
from mapper.inbox import Inbox, coalesced, decoded
from mapper.journal import HEADER, Journal, scan, write_atomically
from mapper.persist import JOURNAL, Persistent
from mapper.scripted import ScriptedRobot

records = st.lists(st.tuples(st.sampled_from(["observation", "annotations"]), st.binary(max_size=300)), max_size=30)


@settings(max_examples=40, deadline=None)
@given(records)
def test_what_is_appended_is_read_back_in_order(tmp_path_factory, items):
    path = tmp_path_factory.mktemp("j") / "journal.log"
    journal = Journal(path, fsync_every=4)
    for kind, payload in items:
        journal.append(kind, payload)
    journal.close()
    got, report = Journal(path).recover()
    assert got == items and report.clean


@settings(max_examples=60, deadline=None)
@given(records.filter(bool), st.data())
def test_a_truncated_tail_is_cut_and_everything_before_it_kept(tmp_path_factory, items, data):
    path = tmp_path_factory.mktemp("j") / "journal.log"
    journal = Journal(path)
    for kind, payload in items:
        journal.append(kind, payload)
    journal.close()
    full = path.read_bytes()
    cut = data.draw(st.integers(0, len(full) - 1))
    path.write_bytes(full[:cut])
    got, report = Journal(path).recover()
    assert got == items[:len(got)]
    # every record that ended before the cut survives
    ends, offset = [], 0
    for kind, payload in items:
        offset += HEADER.size + len(kind) + 1 + len(payload)
        ends.append(offset)
    assert len(got) == sum(end <= cut for end in ends)
    assert path.stat().st_size == report.valid_bytes


def test_a_corrupt_record_is_detected_and_appends_continue_after_the_cut(tmp_path):
    path = tmp_path / "journal.log"
    journal = Journal(path)
    for i in range(5):
        journal.append("observation", f"obs {i}".encode())
    journal.close()
    raw = bytearray(path.read_bytes())
    raw[-2] ^= 0xFF  # flip bits inside the last record's body
    path.write_bytes(bytes(raw))

    journal = Journal(path)
    got, report = journal.recover()
    assert [p for _, p in got] == [f"obs {i}".encode() for i in range(4)]
    assert "checksum" in report.reason and report.cut_bytes > 0
    journal.append("observation", b"obs 5")
    journal.close()
    assert [p for _, p in scan(path)[0]][-2:] == [b"obs 3", b"obs 5"]


def test_atomic_write_replaces_the_file(tmp_path):
    target = tmp_path / "snapshot.json"
    write_atomically(target, b"one")
    write_atomically(target, b"two")
    assert target.read_bytes() == b"two" and not list(tmp_path.glob("*.tmp"))


def test_sync_keeps_the_file_open_for_more_appends(tmp_path):
    path = tmp_path / "journal.log"
    journal = Journal(path, fsync_every=1000, fsync_interval=1000)
    journal.append("observation", b"one")
    journal.sync()
    journal.append("observation", b"two")
    journal.close()
    assert [p for _, p in scan(path)[0]] == [b"one", b"two"]


CONFIG = load_config({"particles": 8})
OBJECTS = [("cone", 2.0, 1.0), ("chair", 3.0, -1.0), ("door", 5.0, 0.8), ("cone", 6.0, -1.2)]


def samples(count: int) -> list[tuple[str, bytes]]:
    """Observations along a short corridor as a robot might send them: JSON not in the mapper's
    own formatting, so a re-encoded record would differ from the payload."""
    robot = ScriptedRobot(OBJECTS, sensor_range=4.0)
    return [(keys.observations(), json.dumps(robot.move((0.3 * i, 0.0, 0.0)).to_dict(), indent=1).encode())
            for i in range(count)]


def daemon_path(state_dir, payloads, backlog: int):
    """What the daemon does with its input, without Zenoh: the inbox decodes and checks it,
    each entry is journaled and folded as admitted."""
    store = Persistent(state_dir, lambda: Mapper(CONFIG, 0), {"seed": 0}, 1000, 64, 0.2)
    inbox = Inbox(100, backlog, lambda m: admitted(m, CONFIG), CONFIG["limits"], CONFIG["association"]["gate_chi2"])
    for sample in payloads:
        inbox.put_nowait(sample)
    entries = inbox.take(timeout=0.1)
    for entry in entries:
        store.fold(entry.kind, entry.record, entry.message)
    store.close()
    return store, entries


def test_each_accepted_payload_is_checked_once_and_journaled_as_received(tmp_path, monkeypatch):
    calls = []
    check = checks.check_observation
    monkeypatch.setattr(checks, "check_observation", lambda *args: calls.append(args[0]) or check(*args))
    payloads = samples(6)
    store, entries = daemon_path(tmp_path, payloads, backlog=1000)
    assert len(entries) == 6 and len(calls) == 6
    assert [p for _, p in scan(tmp_path / JOURNAL)[0][1:]] == [p for _, p in payloads]
    monkeypatch.undo()
    restored = Persistent(tmp_path, lambda: Mapper(CONFIG, 0), {"seed": 0}, 1000, 64, 0.2)
    assert restored.replayed == 6 and restored.mapper.payload() == store.mapper.payload()


def test_a_coalesced_observation_is_journaled_as_the_merge_it_folded(tmp_path):
    store, entries = daemon_path(tmp_path, samples(6), backlog=1)
    merged = [e for e in entries if e.parts]
    assert merged and sum(e.observations for e in entries) == 6
    records = [p for _, p in scan(tmp_path / JOURNAL)[0][1:]]
    assert [Observation.from_json(p) for p in records] == [e.message for e in entries]
    restored = Persistent(tmp_path, lambda: Mapper(CONFIG, 0), {"seed": 0}, 1000, 64, 0.2)
    assert restored.replayed == len(entries) and restored.mapper.payload() == store.mapper.payload()


def test_a_merge_outside_the_limits_stays_two_inputs():
    """A detection 1 m ahead, then a 1 m step: carried into the later frame it has no bearing."""
    ahead = Observation(seq=0, stamp=0.0, odometry=Odometry(0.0, 0.0, 0.0), detections=[Detection("cone", 1.0, 0.0)])
    step = Observation(seq=1, stamp=1.0, odometry=Odometry(1.0, 0.0, 0.0))
    aside = Observation(seq=2, stamp=2.0, odometry=Odometry(0.5, 0.0, 0.0), detections=[Detection("cone", 0.5, 1.0)])
    check = functools.partial(admitted, config=CONFIG)
    entries = [decoded(keys.observations(), o.to_json().encode(), check) for o in (ahead, step, aside)]
    merged = coalesced(entries, check, CONFIG["limits"], CONFIG["association"]["gate_chi2"])
    assert [e.observations for e in merged] == [1, 2] and merged[0].message == ahead
    assert merged[1].message.seq == 2 and len(merged[1].message.detections) == 1
