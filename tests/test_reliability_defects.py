"""The defects an attacker and an unlucky operator found (docs/reliability.md), each reproduced.

Names follow one grammar (bridge/names.py) at every receiver, seqs are bounded, a forged map or
place graph is refused by the decoder, a put on a wildcard key is nobody's input, the policy names
the field it cannot use, and the CLI refuses a robot id that is not one key chunk in one line.
"""

import json
import math
import queue
import subprocess
import sys

import pytest

from bridge import keys
from bridge.messages import Annotations, ErrorReport, MapDistribution, Observation, Parse, Status
from bridge.names import is_label
from bridge.schema import WireError
from bridge.session import Peer
from mapper.daemon import serve as serve_mapper
from policy.decision import Policy
from policy.peer import serve as serve_policy
from tests.conftest import wait_until

ODD_LABELS = ["*", "'", "`", "``", "\U0010ffff", "\u202epolicy", "cone\x00", "cone\n", " cone", "", "x" * 129,
              "$*", "/", "cone/**", "??", "\u200b"]


def observation(seq=0, label="cone", places=None):
    doc = {"schema": "langmap.observation/1", "seq": seq, "stamp": 0.0,
           "odometry": {"dx": 0.0, "dy": 0.0, "dtheta": 0.0},
           "detections": [{"label": label, "x": 2.0, "y": 0.0}]}
    if places is not None:
        doc["places"] = places
    return doc


def distribution(**change):
    node = {"id": "o1", "kind": "object", "label": "cone", "status": "observed", "mean": [1.0, 0.0],
            "cov": [[1.0, 0.0], [0.0, 1.0]]}
    node.update(change.pop("node", {}))
    doc = {"schema": "langmap.map/1", "seq": 1, "observation_seq": 0, "stamp": 0.0, "ess": 1.0,
           "robot": {"x": 0.0, "y": 0.0, "theta": 0.0},
           "places": {"visited": "p0", "nodes": [{"id": "p0", "x": 0, "y": 0}, {"id": "p1", "x": 1, "y": 0}],
                      "edges": [["p0", "p1"]]},
           "particles": [{"weight": 1.0, "nodes": [node]}]}
    doc.update(change)
    return doc


# ---------------------------------------------------------------- 1. one odd label disables the policy

@pytest.mark.parametrize("label", ODD_LABELS)
def test_an_odd_label_is_refused_by_every_receiver_naming_the_field(label):
    assert not is_label(label)
    with pytest.raises(WireError) as err:
        Observation.from_dict(observation(label=label))
    assert err.value.field == "detections[0].label" and "must be a label" in err.value.reason
    with pytest.raises(WireError, match=r"entities\[0\].label"):
        Annotations.from_dict({"schema": "langmap.annotations/1", "command_id": "c1",
                               "entities": [{"ref": "e0", "label": label}]})
    for form in (lambda d: d.to_json(), lambda d: d.to_compact_json()):
        good = MapDistribution.from_dict(distribution())
        good.particles[0].nodes[0].label = label
        with pytest.raises(WireError, match=r"nodes\[0\].label"):
            MapDistribution.from_json(form(good))


@pytest.mark.parametrize("label", ["fire hydrant", "café's door", "t-shirt", "fire_hydrant", "门", "2nd floor",
                                   "kitchen\u2019s sink", "Ünïcode thing"])
def test_every_label_the_grammar_accepts_is_one_the_policy_can_ground(label):
    """What the mapper accepts, the policy can use: its word similarity finds a word in every label."""
    dist = MapDistribution.from_dict(distribution(node={"label": label}))
    parse = Parse.from_dict({"schema": "langmap.parse/1", "command_id": "c1", "text": f"go to the {label}",
                             "sdcs": [{"verb": "go", "relation": "to", "landmark": label}],
                             "annotations": {"command_id": "c1", "entities": [{"ref": "e0", "label": label}]}})
    policy = Policy()
    policy.prepare(parse, dist)
    assert policy.decide(parse.sdcs, 0, dist).kind in ("explore", "backtrack", "stop")


# ---------------------------------------------------------------- 2. one forged seq locks out the robot

@pytest.mark.parametrize("seq", [2 ** 53, 2 ** 64, 10 ** 30, int("9" * 400)])
def test_a_seq_beyond_2_to_the_53_is_refused(seq):
    with pytest.raises(WireError) as err:
        Observation.from_json(json.dumps(observation(seq=seq)))
    assert err.value.field == "seq"
    assert Observation.from_dict(observation(seq=2 ** 53 - 1)).seq == 2 ** 53 - 1


# ---------------------------------------------------------------- 9, 10. forged maps and place graphs

@pytest.mark.parametrize("change, field", [
    ({"node": {"cov": [[1.0, 2.0], [2.0, 1.0]]}}, "particles[0].nodes[0].cov"),            # not PSD
    ({"node": {"cov": [[1e300, 0.0], [0.0, 1e300]]}}, "particles[0].nodes[0].cov[0][0]"),   # 1e300 m²
    ({"node": {"mean": [1e300, 0.0]}}, "particles[0].nodes[0].mean[0]"),
    ({"particles": []}, "particles"),
    ({"robot": {"x": 1e300, "y": 0.0, "theta": 0.0}}, "robot.x"),
    ({"robot": {"x": 0.0, "y": 0.0, "theta": 0.0, "cov": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}}, "robot.cov[2][2]"),
    ({"robot": {"x": 0.0, "y": 0.0, "theta": 0.0, "cov": [[1, 2, 0], [2, 1, 0], [0, 0, 1]]}}, "robot.cov"),
    ({"ess": 5.0}, "ess"),
    ({"seq": 2 ** 64}, "seq"),
])
def test_a_forged_map_is_refused_by_the_decoder_in_either_encoding(change, field):
    doc = distribution(**change)
    with pytest.raises(WireError) as err:
        MapDistribution.from_dict(doc)
    assert err.value.field == field
    if doc["particles"] and "node" in change:   # the compact table is checked the same way
        node = doc["particles"][0]["nodes"][0]
        good = MapDistribution.from_dict(distribution())
        good.particles[0].nodes[0].mean, good.particles[0].nodes[0].cov = tuple(node["mean"]), node["cov"]
        with pytest.raises(WireError, match=r"nodes\[0\]\.(mean|cov)"):
            MapDistribution.from_json(good.to_compact_json())


@pytest.mark.parametrize("places, field", [
    ({"visited": "*", "nodes": [{"id": "*", "x": 0, "y": 0}], "edges": []}, "places.visited"),
    ({"nodes": [{"id": "$*", "x": 0, "y": 0}], "edges": []}, "places.nodes[0].id"),
    ({"nodes": [{"id": "/", "x": 0, "y": 0}], "edges": []}, "places.nodes[0].id"),
    ({"nodes": [{"id": "a", "x": 0, "y": 0}], "edges": [["a", "a"]]}, "places.edges[0]"),
    ({"nodes": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 1, "y": 0}], "edges": [["a", "b"]] * 1000},
     "places.edges[1]"),
])
def test_a_bad_place_graph_is_refused(places, field):
    with pytest.raises(WireError) as err:
        Observation.from_dict(observation(places=places))
    assert err.value.field == field
    both_ways = {"nodes": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 1, "y": 0}], "edges": [["a", "b"], ["b", "a"]]}
    assert len(Observation.from_dict(observation(places=both_ways)).places.edges) == 2


# ---------------------------------------------------------------- 8, 11. on the wire

def errors_of(peer):
    reports = queue.Queue()
    peer.subscribe(keys.errors(), lambda k, p: reports.put(ErrorReport.from_json(p)))
    return reports


def next_report(reports, component, timeout=10.0):
    def found():
        while not reports.empty():
            report = reports.get()
            if report.component == component:
                return report
        return None
    return wait_until(found, timeout=timeout)


def test_an_observation_on_a_wildcard_key_is_not_folded(make_peer):
    mapper_peer, user = make_peer("mapper"), make_peer("user")
    service = serve_mapper(mapper_peer, {"particles": 4})
    reports = errors_of(user)
    try:
        assert user.wait_for_reader(keys.observations(), 5.0)
        for key in ("langmap/*/observations", "langmap/**"):
            user.put(key, json.dumps(observation(seq=5)))
            report = next_report(reports, "mapper")
            assert report.key == key and report.field == "key"
        user.put(keys.observations(), json.dumps(observation(seq=1)))
        wait_until(lambda: service.folded["observations"] >= 1, timeout=10)   # counted after the fold sets the seq
        assert service.folded["observations"] == 1 and service.mapper.observation_seq == 1
    finally:
        service.close()


@pytest.mark.parametrize("seq", ["NaN", "Infinity", "{}", "[]", "true", "1.5", "-3", str(2 ** 64), '"7"'])
def test_a_bad_observation_seq_in_action_done_is_named_by_the_policy(make_peer, seq):
    policy_peer, robot = make_peer("policy"), make_peer("robot")
    served = serve_policy(policy_peer)
    reports = errors_of(robot)
    try:
        served.waiting_for = "action_done"       # mid-command: the robot's report is what it waits for
        assert robot.wait_for_reader(keys.status(), 5.0)
        robot.put(keys.status(), '{"schema": "langmap.status/1", "component": "robot", "event": "action_done", '
                                 f'"stamp": 0, "detail": {{"observation_seq": {seq}}}}}')
        report = next_report(reports, "policy")
        assert report.key == keys.status() and report.field == "detail.observation_seq", report
        assert served.waiting_for == "action_done"   # nothing changed: still waiting for a real report
    finally:
        served.close()


# ---------------------------------------------------------------- 12, 13. the CLI

def test_status_lists_every_live_peer_and_only_well_formed_names(make_peer, endpoint):
    peers = [make_peer(name) for name in ("mapper", "language", "policy", "robot-sim")]
    spoofed = [peers[0]._session.liveliness().declare_token(f"langmap/robot0/alive/{name}")   # held till the end
               for name in ("\u202epolicy", "x/y", "robot-sim/extra")]
    result = subprocess.run([sys.executable, "-m", "bridge.cli", "status", "--json", "--connect", endpoint,
                             "--listen", "tcp/127.0.0.1:0", "--timeout", "3"], capture_output=True, text=True,
                            timeout=60)
    assert json.loads(result.stdout)["alive"] == ["language", "mapper", "policy", "robot-sim"], result.stderr
    assert len(spoofed) == 3


@pytest.mark.parametrize("robot", ["*", "**", "a/b", "", "\u202er0"])
def test_say_to_a_robot_id_that_is_not_one_key_chunk_is_a_usage_error(robot):
    result = subprocess.run([sys.executable, "-m", "bridge.cli", "say", "go to the door", "--robot", robot],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "--robot" in result.stderr
