"""`langmap record` / `langmap replay`: real subprocesses recording a real wire to MCAP, and a
recorded follow replayed into a fresh mapper."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from mcap.reader import make_reader

from bridge import keys
from bridge.cli import main
from bridge.messages import MapDistribution
from bridge.recording import key_matches, read_recording, schema_tag, select
from bridge.session import Peer, free_tcp_endpoint
from bridge.sim.worlds import hydrant_cone
from mapper import daemon as mapper_daemon
from policy.runs.follow import follow_world

from conftest import wait_until

STATUS = json.dumps({"schema": "langmap.status/1", "component": "test", "event": "tick", "stamp": 0.0, "detail": {}})


def start_recorder(endpoint, path):
    return subprocess.Popen([sys.executable, "-m", "bridge.cli", "record", "-o", str(path), "--connect", endpoint],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=os.environ.copy())


def put_samples(peer, count):
    """`count` status messages, one bare-text command and one schemaless JSON command, all
    once the recorder's subscription is linked."""
    assert peer.put_when_read(keys.status(), STATUS, timeout=20), "the recorder never subscribed"
    for _ in range(count - 1):
        peer.put(keys.status(), STATUS, block=True)
    peer.put(keys.command(), "go to the door", block=True)
    peer.put(keys.command(), json.dumps({"text": "go to the cone", "id": "c1"}), block=True)
    return count + 2


def test_schema_tags_and_key_patterns():
    assert schema_tag(STATUS.encode()) == "langmap.status/1"
    assert schema_tag(b'{"text": "hi"}') == "" and schema_tag(b"go to the door") is None
    assert schema_tag(b"[1, 2]") is None and schema_tag(b"\xff\xfe") is None
    assert key_matches("observations", "observations") and not key_matches("observations", "map/compact")
    assert key_matches("map/**", "map/compact") and key_matches("map/**", "map")
    assert key_matches("*/parse", "language/parse") and not key_matches("*", "language/parse")


def test_record_closes_a_valid_file_on_ctrl_c(hub, endpoint, tmp_path):
    path = tmp_path / "run.mcap"
    recorder = start_recorder(endpoint, path)
    try:
        with Peer("tester", connect=[endpoint], token=False) as peer:
            before = time.time_ns()
            sent = put_samples(peer, 50)
            after = time.time_ns()
            wait_until(lambda: path.exists() and path.stat().st_size > 0, timeout=10)
            time.sleep(0.5)   # let the last samples cross the wire before the interrupt
            recorder.send_signal(signal.SIGINT)
            _, err = recorder.communicate(timeout=20)
    finally:
        recorder.kill()
    assert recorder.returncode == 0, err
    assert f"recorded {sent} messages on 2 keys" in err
    with open(path, "rb") as stream:            # the seeking reader needs the summary and footer
        reader = make_reader(stream)
        summary = reader.get_summary()
        assert summary.statistics.message_count == sent
        channels = {(c.topic, c.message_encoding, summary.schemas[c.schema_id].name if c.schema_id else "")
                    for c in summary.channels.values()}
        assert channels == {("langmap/robot0/status", "json", "langmap.status/1"),
                            ("langmap/robot0/command", "application/octet-stream", ""),
                            ("langmap/robot0/command", "json", "")}
        assert all(s.encoding == "jsonschema" for s in summary.schemas.values())
        times = [m.log_time for _, _, m in reader.iter_messages()]
    assert all(before <= t <= after + 2e9 for t in times)
    recorded = read_recording(path)
    assert recorded.complete and [m.payload for m in recorded.messages[-2:]] == [
        b"go to the door", b'{"text": "go to the cone", "id": "c1"}']


def test_a_killed_recorder_leaves_a_file_readable_up_to_its_last_chunk(hub, endpoint, tmp_path):
    path = tmp_path / "killed.mcap"
    recorder = start_recorder(endpoint, path)
    try:
        with Peer("tester", connect=[endpoint], token=False) as peer:
            sent = put_samples(peer, 200)
            # every sample reaches the disk within a flush interval: then kill -9
            wait_until(lambda: path.exists() and len(read_recording(path).messages) == sent, timeout=15)
            recorder.send_signal(signal.SIGKILL)
            recorder.wait(timeout=10)
            peer.put(keys.status(), STATUS)
    finally:
        recorder.kill()
    with open(path, "rb") as stream, pytest.raises(Exception):
        make_reader(stream).get_summary().statistics   # no summary: the writer never finished
    recorded = read_recording(path)
    assert not recorded.complete and len(recorded.messages) == sent
    assert {m.schema for m in recorded.messages} == {"langmap.status/1", ""}


def test_replay_refuses_bad_input(tmp_path, capsys):
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap file")
    assert main(["replay", str(junk)]) == 1
    assert "not a readable MCAP file" in capsys.readouterr().err
    assert main(["replay", str(junk), "--rate", "-1"]) == 2
    assert "--rate must be 0" in capsys.readouterr().err
    assert main(["record", "-o", str(tmp_path / "x.mcap"), "--duration", "-3"]) == 2


def test_a_recorded_follow_replayed_into_a_fresh_mapper_ends_in_the_recorded_distribution(tmp_path):
    path = tmp_path / "follow.mcap"
    world = hydrant_cone.generate("1H1C", seed=0, sensor_range=10.0, relation="behind")
    run, _ = follow_world(world, "go to the hydrant behind the cone", seed=0, max_steps=30, timeout=60,
                          record=str(path))
    assert run.end_event == "arrived"
    recorded = read_recording(path)
    assert recorded.complete
    maps = [MapDistribution.from_json(m.payload) for m in recorded.messages if m.key.endswith("map/distribution")]
    final = max(maps, key=lambda d: d.seq)
    replayed = [rest for rest, _ in select(recorded.messages, ["observations", "annotations"])]
    assert "annotations" in replayed and replayed.count("observations") > 3

    endpoint = free_tcp_endpoint()
    with Peer("mapper", listen=[endpoint], connect=[]) as peer, \
            Peer("tester", connect=[endpoint], token=False) as client:
        mapper = mapper_daemon.serve(peer, seed=0)
        try:
            assert main(["replay", str(path), "--keys", "observations", "--keys", "annotations", "--rate", "1",
                         "--connect", endpoint]) == 0

            def folded_all():
                for reply in client.query(keys.map_query(), timeout=2.0):
                    if reply.ok and MapDistribution.from_json(reply.payload).seq >= final.seq:
                        return json.loads(reply.payload)
            fresh = wait_until(folded_all, timeout=60)
        finally:
            mapper.close()
    assert fresh == json.loads(final.to_json())
