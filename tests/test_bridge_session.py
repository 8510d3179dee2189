"""Real in-process Zenoh sessions on a private loopback port: put/sub, get/queryable, errors."""

import json
import queue

from bridge import keys
from bridge.messages import ErrorReport, Observation, Odometry, Status
from bridge.schema import WireError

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
        replies = list(client.session.get(keys.map_query() + "?label=hydrant;summary", timeout=1.0))
        return [r.ok for r in replies if r.ok]

    reply = json.loads(wait_until(answered)[0].payload.to_bytes())
    assert reply == {"key": "langmap/robot0/map", "params": {"label": "hydrant", "summary": ""}}


def test_failing_query_gets_an_error_reply_naming_the_problem(make_peer):
    mapper, client = make_peer("mapper"), make_peer("client")

    def refuse(key, params):
        raise WireError("label", "no such label 'unicorn'")

    mapper.queryable(keys.map_query(), refuse)

    def errored():
        return [r.err for r in client.session.get(keys.map_query() + "?label=unicorn", timeout=1.0) if r.err]

    report = ErrorReport.from_json(wait_until(errored)[0].payload.to_bytes())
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

    def alive():
        return sorted(str(r.ok.key_expr) for r in client.session.liveliness().get(keys.alive(), timeout=1.0) if r.ok)

    assert "langmap/robot0/alive/mapper" in wait_until(lambda: "langmap/robot0/alive/mapper" in alive() and alive())
    mapper.close()
    wait_until(lambda: "langmap/robot0/alive/mapper" not in alive())
