"""Real in-process Zenoh sessions on a private loopback port: put/sub, query/queryable, errors, who is alive."""

import contextlib
import json
import queue
import subprocess
import sys
from pathlib import Path

from bridge import keys
from bridge.messages import ErrorReport, Observation, Odometry, Status
from bridge.schema import WireError
from bridge.session import Peer
from policy.experiments.soak import usage

from conftest import wait_until


def obs(seq=1):
    return Observation(seq=seq, stamp=0.0, odometry=Odometry(dx=1.0, dy=0.0, dtheta=0.0))


def collect(peer, key):
    got = queue.Queue()
    peer.subscribe(key, lambda k, payload: got.put(payload))
    return got


def test_put_reaches_subscriber(make_peer):
    robot, mapper = make_peer("robot"), make_peer("mapper")
    got = collect(mapper, keys.observations())
    message = obs(7)

    def delivered():
        robot.put(keys.observations(), message)
        try:
            return got.get(timeout=0.2)
        except queue.Empty:
            return None

    assert Observation.from_json(wait_until(delivered)) == message


def test_get_reaches_queryable_and_returns_its_reply(make_peer):
    mapper, client = make_peer("mapper"), make_peer("client")
    mapper.queryable(keys.map_query(), lambda key, params: json.dumps({"key": key, "params": params}))

    def answered():
        return client.query(keys.map_query() + "?label=hydrant;summary", timeout=1.0)

    replies = wait_until(answered)
    assert [ok for ok, _ in replies] == [True]
    assert json.loads(replies[0].payload) == {"key": "langmap/robot0/map", "params": {"label": "hydrant", "summary": ""}}


def test_failing_query_gets_an_error_reply_naming_the_problem(make_peer):
    mapper, client = make_peer("mapper"), make_peer("client")

    def refuse(key, params):
        raise WireError("label", "no such label 'unicorn'")

    mapper.queryable(keys.map_query(), refuse)

    def errored():
        return [r.payload for r in client.query(keys.map_query() + "?label=unicorn", timeout=1.0) if not r.ok]

    report = ErrorReport.from_json(wait_until(errored)[0])
    assert (report.field, report.component) == ("label", "mapper")
    assert "unicorn" in report.reason


def test_malformed_payload_is_reported_and_the_receiver_keeps_working(make_peer):
    robot, mapper, monitor = make_peer("robot"), make_peer("mapper"), make_peer("monitor")
    folded = []
    mapper.subscribe(keys.observations(), lambda k, payload: folded.append(Observation.from_json(payload).seq))
    errors = collect(monitor, keys.errors())

    bad = obs(1).to_dict()
    bad["detections"] = [{"label": "cone", "x": "left", "y": 0}]

    def rejected():
        robot.put(keys.observations(), json.dumps(bad))
        try:
            return ErrorReport.from_json(errors.get(timeout=0.2))
        except queue.Empty:
            return None

    report = wait_until(rejected)
    assert report.field == "detections[0].x" and report.key == keys.observations()
    assert report.component == "mapper" and "left" in report.excerpt
    assert folded == []

    def works():
        robot.put(keys.observations(), obs(2))
        return folded

    assert wait_until(works)[0] == 2


def test_status_and_liveliness(make_peer):
    mapper, client = make_peer("mapper"), make_peer("client")
    statuses = collect(client, keys.status())

    def heard():
        mapper.status("ready", particles=50)
        try:
            return Status.from_json(statuses.get(timeout=0.2))
        except queue.Empty:
            return None

    status = wait_until(heard)
    assert (status.component, status.event, status.detail) == ("mapper", "ready", {"particles": 50})

    wait_until(lambda: "mapper" in client.alive())
    mapper.close()
    wait_until(lambda: "mapper" not in client.alive())



def test_query_with_nobody_answering_returns_no_replies(make_peer):
    assert make_peer("client").query(keys.map_query(), timeout=0.5) == []


def test_alive_lists_exactly_the_live_components_of_its_robot(make_peer, endpoint):
    client = make_peer("client")
    for component, robot in [("mapper", "robot0"), ("language", "robot0"), ("policy", "robot1")]:
        make_peer(component, robot)
    with Peer("say", listen=["tcp/127.0.0.1:0"], connect=[endpoint], token=False) as plain:
        assert plain.wait_for_peer()
        assert client.wait_alive({"client", "mapper", "language"}, 5.0) == set()
        assert client.alive() == {"client", "mapper", "language"}      # not robot1's policy, not the tokenless say
    assert client.wait_alive({"client", "policy"}, 0.5) == {"policy"}


def test_wait_for_reader_is_false_until_a_subscriber_is_declared(make_peer):
    robot, language = make_peer("robot"), make_peer("language")
    assert robot.wait_for_reader(keys.command(), 0.5) is False
    assert robot.put_when_read(keys.command(), "unheard", 0.2) is False
    got = queue.Queue()
    language.subscribe(keys.command(), lambda k, payload: got.put(payload))
    assert robot.wait_for_reader(keys.command(), 5.0) is True
    assert robot.put_when_read(keys.command(), '"heard"', 5.0) is True
    assert got.get(timeout=5.0) == b'"heard"'
    assert got.empty()


def test_a_blocking_put_arrives_like_any_other(make_peer):
    robot, mapper = make_peer("robot"), make_peer("mapper")
    got = collect(mapper, keys.observations())
    assert robot.wait_for_reader(keys.observations(), 5.0)
    robot.put(keys.observations(), obs(3), block=True)
    assert Observation.from_json(got.get(timeout=5.0)) == obs(3)


ASKER = """
import sys, threading
from bridge.session import Peer
replies = 0
with Peer("asker", connect=[sys.argv[1]]) as peer:
    def ask():
        global replies
        while True:
            replies += sum(r.ok for r in peer.query(sys.argv[2], timeout=0.5))
    threading.Thread(target=ask, daemon=True).start()
    sys.stdin.readline()
print(replies, flush=True)
"""


ANSWERS = 20     # per session: zenoh sets up its shared memory lazily, after the first few


def locked_kb(pid: int) -> int:
    """Memory process `pid` has locked (VmLck): where Zenoh maps another process's shared-memory pool."""
    status = Path(f"/proc/{pid}/status").read_text().splitlines()
    return int(next(line for line in status if line.startswith("VmLck:")).split()[1])


def test_a_long_lived_peer_keeps_no_file_or_memory_of_peers_that_answered_it_and_left(hub, endpoint):
    """A process that takes replies from sessions of another process that come and go (the policy
    asking each command's mapper) ends with the files it had after the first, and no locked memory."""
    asker = subprocess.Popen([sys.executable, "-c", ASKER, endpoint, keys.map_query()], stdin=subprocess.PIPE,
                             stdout=subprocess.PIPE, text=True)
    try:
        assert hub.wait_alive({"asker"}, 60.0) == set()
        first = None
        for _ in range(6):
            answered = []

            def answer(key, params):
                answered.append(key)
                return '"' + "x" * 20_000 + '"'      # well over the size zenoh would send through shared memory

            with Peer("mapper", connect=[endpoint]) as mapper:
                mapper.queryable(keys.map_query(), answer)
                wait_until(lambda: len(answered) >= ANSWERS)
            wait_until(lambda: "mapper" not in hub.alive())
            first = first or usage(asker.pid)
        with contextlib.suppress(AssertionError):     # a departed peer's socket closes a moment later
            wait_until(lambda: usage(asker.pid)["files"] <= first["files"])
        last = usage(asker.pid)
        assert last["files"] <= first["files"], f"{last['files'] - first['files']} files more than after the first"
        assert locked_kb(asker.pid) == 0, "memory locked: a peer's shared-memory pool is still mapped"
    finally:
        out, _ = asker.communicate("\n", timeout=30)
    assert int(out) >= 6 * ANSWERS
