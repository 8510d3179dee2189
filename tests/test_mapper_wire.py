"""The mapper daemon over real in-process Zenoh: stream, queries, and a fuzz of bad payloads."""

import json
import math
import queue
import random

import numpy as np
import pytest

from bridge import keys
from bridge.messages import Annotations, Entity, ErrorReport, MapDistribution, Relation
from mapper.daemon import serve
from mapper.scripted import ScriptedRobot, behind
from tests.adversarial import replaced
from tests.conftest import wait_until

CONE_A, CONE_B = (4.0, 2.0), (4.0, -2.0)
HYDRANT = tuple(behind(CONE_B, 1.5))
ANNOTATIONS = Annotations(command_id="c7",
                          entities=[Entity(ref="e0", label="hydrant"), Entity(ref="e1", label="cone")],
                          relations=[Relation(relation="behind", figure="e0", ground="e1")])


def query(peer, selector, timeout=10.0):
    """(ok, payload) of the one reply to `selector`."""
    replies = peer.query(selector, timeout)
    assert len(replies) == 1, f"{len(replies)} replies to {selector}"
    return tuple(replies[0])


@pytest.fixture
def wire(make_peer):
    mapper_peer = make_peer("mapper")
    service = serve(mapper_peer, config={"particles": 30}, seed=1)
    client = make_peer("robot")
    stream, errors = queue.Queue(), queue.Queue()
    client.subscribe(keys.map_distribution(), lambda k, p: stream.put(MapDistribution.from_json(p)))
    client.subscribe(keys.errors(), lambda k, p: errors.put(ErrorReport.from_json(p)))
    assert client.wait_alive(["mapper"], 5.0) == set()
    yield service, client, stream, errors
    service.close()


def next_distribution(stream, timeout=10.0):
    return stream.get(timeout=timeout)


def test_stream_and_label_query_over_the_wire(wire):
    service, client, stream, errors = wire
    robot = ScriptedRobot([("cone", *CONE_A), ("cone", *CONE_B), ("hydrant", *HYDRANT)])
    start = robot.move((0.0, 0.0, 0.0))
    client.put(keys.observations(), start)
    first = next_distribution(stream)
    assert first.observation_seq == 0 and len(first.particles) == 30
    client.put(keys.observations(), start)     # the robot republishes while idle: ignored, nothing published
    client.put(keys.annotations(), ANNOTATIONS)
    second = next_distribution(stream)
    assert second.command_id == "c7" and second.seq == first.seq + 1
    for pose in [(2.0, 2.5, 0.3), (4.0, 3.5, -0.3), (5.5, 1.0, -1.57), (5.0, -0.5, -1.57)]:
        client.put(keys.observations(), robot.move(pose))
    last = None
    while last is None or last.observation_seq < 4:
        last = next_distribution(stream)
    assert last.seq == second.seq + 4 and errors.empty()

    ok, payload = query(client, keys.map_query() + "?label=hydrant")
    assert ok
    view = json.loads(payload)
    assert view["label"] == "hydrant" and len(view["particles"]) == 30
    near = sum(p["weight"] for p in view["particles"]
               if any(n["status"] == "observed" and math.dist(n["mean"], HYDRANT) < 1.0 for n in p["nodes"]))
    assert near > 0.95
    assert all(n["label"] == "hydrant" for p in view["particles"] for n in p["nodes"])

    ok, payload = query(client, keys.map_query() + "?summary")
    summary = json.loads(payload)
    assert ok and summary["particles"] == 30 and summary["observation_seq"] == 4 and summary["command_id"] == "c7"
    ok, payload = query(client, keys.map_query())
    assert ok and MapDistribution.from_json(payload).seq == last.seq
    ok, payload = query(client, keys.map_query() + "?colour=blue")
    assert not ok and "unknown colour" in ErrorReport.from_json(payload).reason


def bad_payloads(valid_obs: dict, valid_ann: dict, folded: int, count: int, seed: int = 0) -> list[tuple[str, bytes]]:
    """Payloads each invalid by construction: random bytes, truncations, poisoned or missing fields,
    seqs older than `folded`, semantic nonsense, wrong schema tags, one oversized payload."""
    rng = random.Random(seed)
    obs_key, ann_key = keys.observations(), keys.annotations()

    def numeric_paths(value, path=()):
        if isinstance(value, dict):
            for k, v in value.items():
                yield from numeric_paths(v, path + (k,))
        elif isinstance(value, list):
            for i, v in enumerate(value):
                yield from numeric_paths(v, path + (i,))
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            yield path

    with_value = replaced

    obs_numbers = list(numeric_paths(valid_obs))
    required_obs = [("seq",), ("stamp",), ("odometry",), ("odometry", "dx"), ("detections", 0, "x"),
                    ("detections", 0, "label"), ("sensor", "range"), ("schema",)]
    required_ann = [("command_id",), ("entities", 0, "ref"), ("entities", 0, "label"), ("relations", 0, "figure")]
    out = []
    while len(out) < count - 1:
        kind = rng.randrange(10)
        if kind == 0:
            out.append((rng.choice([obs_key, ann_key]), bytes(rng.randrange(256) for _ in range(rng.randrange(1, 64)))))
        elif kind == 1:
            text = json.dumps(rng.choice([valid_obs, valid_ann]))
            out.append((rng.choice([obs_key, ann_key]), text[:rng.randrange(1, len(text) - 1)].encode()))
        elif kind == 2:
            poison = rng.choice(["NaN", "Infinity", "-Infinity", '"7"', "null", "[]", "{}", "true"])
            marker = 987654.321
            doc = with_value(valid_obs, rng.choice(obs_numbers), marker)
            out.append((obs_key, json.dumps(doc).replace(str(marker), poison).encode()))
        elif kind == 3:
            out.append((obs_key, json.dumps(with_value(valid_obs, rng.choice(required_obs), KeyError)).encode()))
        elif kind == 4:
            out.append((ann_key, json.dumps(with_value(valid_ann, rng.choice(required_ann), KeyError)).encode()))
        elif kind == 5:
            out.append((obs_key, json.dumps(with_value(valid_obs, ("seq",), rng.randrange(0, folded))).encode()))
        elif kind == 6:
            path, value = rng.choice([(("detections", 0, "sigma", 0), -1.0), (("detections", 0, "x"), 1e9),
                                      (("detections", 0, "label"), "  "), (("sensor", "fov"), 0.0),
                                      (("odometry", "dx"), 5e3), (("detections", 0, "x"), 0.0),
                                      (("odometry", "sigma"), [0.1, 0.1]), (("detections",), [valid_obs["detections"][0]] * 600)])
            doc = with_value(valid_obs, path, value)
            if path == ("detections", 0, "x"):
                doc["detections"][0]["y"] = 0.0 if value == 0.0 else doc["detections"][0]["y"]
            out.append((obs_key, json.dumps(doc).encode()))
        elif kind == 7:
            path, value = rng.choice([(("relations", 0, "ground"), "e9"), (("entities", 1, "ref"), "e0"),
                                      (("entities", 0, "kind"), "thing"), (("entities", 0, "label"), ""),
                                      (("relations", 0, "ground"), "e0")])
            out.append((ann_key, json.dumps(with_value(valid_ann, path, value)).encode()))
        elif kind == 8:
            out.append((rng.choice([obs_key, ann_key]), json.dumps(with_value(
                rng.choice([valid_obs, valid_ann]), ("schema",), rng.choice(["langmap.map/1", "x", 3]))).encode()))
        else:
            out.append((rng.choice([obs_key, ann_key]), json.dumps(rng.choice([[1, 2], "text", 3.5, None])).encode()))
    return out + [(obs_key, b"{" * 10 + b"x" * (9 * 1024 * 1024))]        # oversized, alone in the last batch


def test_fuzz_of_bad_payloads_changes_nothing_and_the_daemon_keeps_answering(wire):
    service, client, stream, errors = wire
    robot = ScriptedRobot([("cone", *CONE_A), ("cone", *CONE_B)])
    for pose in [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (2.0, 0.0, 0.1)]:
        client.put(keys.observations(), robot.move(pose))
    client.put(keys.annotations(), ANNOTATIONS)
    # the two inputs have their own worker threads: wait for both, not for the last one sent
    wait_until(lambda: service.mapper.command_id == "c7" and service.mapper.observation_seq == 2, timeout=10)
    ok, before = query(client, keys.map_query())
    assert ok
    valid_obs = robot.move((2.5, 0.0, 0.1)).to_dict()
    valid_obs["seq"] = 5
    payloads = bad_payloads(valid_obs, ANNOTATIONS.to_dict(), 2, 1000)
    reports = []
    for start in range(0, len(payloads), 25):    # in batches, blocking: a default put drops under congestion
        batch = payloads[start:start + 25]
        for key, payload in batch:
            client.put(key, payload, block=True)
        reports += [errors.get(timeout=10) for _ in batch]
    assert all(r.component == "mapper" and r.reason for r in reports)
    assert {r.key for r in reports} == {keys.observations(), keys.annotations()}
    ok, after = query(client, keys.map_query())
    assert ok and after == before
    ok, summary = query(client, keys.map_query() + "?summary")
    assert ok and json.loads(summary)["observation_seq"] == 2
    client.put(keys.observations(), robot.move((3.0, 0.0, 0.1)))     # still folding good input
    wait_until(lambda: service.mapper.observation_seq == robot.seq, timeout=10)


def test_langmap_mapper_serves_until_interrupted():
    import select
    import signal
    import subprocess
    import sys
    from pathlib import Path

    from bridge.session import Peer, free_tcp_endpoint
    endpoint = free_tcp_endpoint()
    exe = Path(sys.executable).with_name("langmap")
    proc = subprocess.Popen([str(exe), "mapper", "--listen", endpoint, "--particles", "7", "--seed", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        with Peer("user", listen=[], connect=[endpoint]) as user:
            assert user.wait_for_peer(20.0)

            def summary():
                replies = [r for r in user.query(keys.map_query() + "?summary", timeout=2.0) if r.ok]
                return json.loads(replies[0].payload) if replies else None

            answer = wait_until(summary, timeout=20.0)
            assert answer["particles"] == 7 and answer["observation_seq"] == -1
            # the banner follows serve(), which already answers: read it before interrupting
            assert select.select([proc.stdout], [], [], 20.0)[0], "no banner on stdout"
            banner = proc.stdout.readline()
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=20)
    assert proc.returncode in (0, 130), err
    assert "7 particles" in banner


# ---------------------------------------------------------------- the wire view and its encodings

def _folded_mapper(steps):
    from mapper import Mapper

    mapper = Mapper({"particles": 24}, seed=3)
    robot = ScriptedRobot([("cone", *CONE_A), ("cone", *CONE_B), ("hydrant", *HYDRANT)])
    poses = [(0.0, 0.0, 0.0), (1.0, 0.5, 0.2), (2.0, 1.5, 0.3), (3.0, 2.5, -0.3), (4.5, 1.5, -1.2), (5.0, -0.5, -1.57)]
    mapper.fold_observation(robot.move(poses[0]))
    mapper.fold_annotations(ANNOTATIONS)
    yield mapper
    for pose in poses[1:steps]:
        mapper.fold_observation(robot.move(pose))
        yield mapper


def test_cached_views_equal_fresh_marginals_and_are_reused():
    """A view (observed or hypothesized) is what Particle.marginal gives now, and is built once."""
    hypothesized = 0
    for mapper in _folded_mapper(6):
        sigma = mapper.config["noise"]["hypothesis_sigma"]
        dist = mapper.distribution()
        for p, wire in zip(mapper.particles, dist.particles):
            for node, view in zip(p.nodes.values(), wire.nodes):
                mean, cov = p.marginal(node.id, sigma)
                assert (view.id, view.status) == (node.id, node.status)
                assert view.mean == (float(mean[0]), float(mean[1]))
                assert np.allclose(view.cov, 0.5 * (cov + cov.T), rtol=0, atol=0)
                hypothesized += node.key is None
        mapper.wire.changed()                       # rebuilt: every view comes from the caches
        again = mapper.distribution()
        assert all(a is b for p, q in zip(dist.particles, again.particles) for a, b in zip(p.nodes, q.nodes))
    assert hypothesized > 0


def test_a_moved_hypothesis_gets_a_new_view():
    mapper = next(_folded_mapper(1))
    p = next(p for p in mapper.particles if any(n.key is None for n in p.nodes.values()))
    node = next(n for n in p.nodes.values() if n.key is None)
    before = next(v for v in mapper.wire.nodes(p) if v.id == node.id)
    node.offset = node.offset + 1.0                # the filter moves hypotheses in place (Particle.remove)
    after = next(v for v in mapper.wire.nodes(p) if v.id == node.id)
    assert after.mean == pytest.approx((before.mean[0] + 1.0, before.mean[1] + 1.0))


def test_payloads_are_the_distribution_in_either_form_built_once_per_update():
    import pickle

    from bridge.schema import dumps

    for mapper in _folded_mapper(3):
        dist = mapper.distribution()
        v1, compact = mapper.payload(), mapper.payload("compact")
        assert v1 == dumps(dist.to_dict()) and mapper.payload() is v1
        assert MapDistribution.from_json(v1) == dist == MapDistribution.from_json(compact)
        restored = pickle.loads(pickle.dumps(mapper))
        assert restored.payload() == v1 and restored.payload("compact") == compact
    with pytest.raises(ValueError, match="format"):
        mapper.payload("xml")


def test_compact_query_decodes_to_the_v1_one_and_bad_formats_change_nothing(wire):
    service, client, stream, errors = wire
    robot = ScriptedRobot([("cone", *CONE_A), ("cone", *CONE_B)])
    client.put(keys.observations(), robot.move((0.0, 0.0, 0.0)))
    client.put(keys.annotations(), ANNOTATIONS)
    wait_until(lambda: service.mapper.command_id == "c7" and service.mapper.observation_seq == 0, timeout=10)
    ok, v1 = query(client, keys.map_query())
    ok_c, compact = query(client, keys.map_query() + "?format=compact")
    assert ok and ok_c and len(compact) < len(v1)
    assert MapDistribution.from_json(compact) == MapDistribution.from_json(v1)
    assert query(client, keys.map_query() + "?format=v1") == (True, v1)
    for selector, words in [("?format=xml", "format"), ("?format=compact;summary", "format applies"),
                            ("?format=compact;label=cone", "format applies")]:
        ok, payload = query(client, keys.map_query() + selector)
        assert not ok and words in ErrorReport.from_json(payload).reason
    assert query(client, keys.map_query()) == (True, v1)


def test_views_of_equal_values_are_shared_across_tracks():
    """Another Track holding bit-identical estimates (a restored copy here; ISAM2 updates leave most
    estimates as they were) gets the same view objects, so their JSON texts are reused too."""
    import pickle

    mapper = list(_folded_mapper(3))[-1]
    first = mapper.particles[0]
    twin = first.copy()
    twin.track = pickle.loads(pickle.dumps(first.track))
    twin.track.views.clear()
    assert twin.track is not first.track
    mapper.particles[1] = twin
    mapper.wire.changed()
    dist = mapper.distribution()
    assert [id(n) for n in dist.particles[1].nodes] == [id(n) for n in dist.particles[0].nodes]
    moved = twin.copy()
    moved.track = pickle.loads(pickle.dumps(first.track))
    moved.track.views.clear()
    hypothesis = next((n for n in moved.nodes.values() if n.key is None), None)
    if hypothesis is not None:                    # a different value is a different view
        hypothesis.offset = hypothesis.offset + 0.5
        mapper.particles[2] = moved
        mapper.wire.changed()
        views = {n.id: n for n in mapper.distribution().particles[2].nodes}
        assert views[hypothesis.id] is not next(n for n in dist.particles[0].nodes if n.id == hypothesis.id)


def test_every_update_is_published_compact_too_and_decodes_equal(wire):
    service, client, stream, errors = wire
    compact = queue.Queue()
    client.subscribe(keys.map_compact(), lambda k, p: compact.put(p))   # declared before the put, on the same link
    robot = ScriptedRobot([("cone", *CONE_A), ("hydrant", *HYDRANT)])
    client.put(keys.observations(), robot.move((0.0, 0.0, 0.0)))
    client.put(keys.annotations(), ANNOTATIONS)
    v1 = [next_distribution(stream), next_distribution(stream)]
    packed = [compact.get(timeout=10.0), compact.get(timeout=10.0)]
    assert all(json.loads(p)["schema"] == "langmap.map.compact/1" for p in packed)
    assert [MapDistribution.from_json(p) for p in packed] == v1 and errors.empty()
