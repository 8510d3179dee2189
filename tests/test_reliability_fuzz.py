"""Bad input on every key of every peer, over real in-process Zenoh (docs/reliability.md).

For each key a peer listens to, hypothesis draws 1,000 payloads the key's decoder refuses
(tests/adversarial.py): each is put, and the peer must report it on `errors` under that key,
naming the field that was broken. Afterwards the peer's state is what it was and a good message
is still handled.
"""

import json
import queue
import re

from hypothesis import HealthCheck, Phase, given, settings

from bridge import keys
from bridge.messages import SDC, Action, Annotations, Command, ErrorReport, MapDistribution, Parse, Status
from bridge.sim import peer as sim_peer
from bridge.sim.world import load_world
from language.peer import decode_command
from language.peer import serve as serve_language
from mapper.daemon import serve as serve_mapper
from mapper.scripted import ScriptedRobot
from policy.peer import serve as serve_policy
from tests.adversarial import bad_payloads
from tests.conftest import wait_until

PAYLOADS_PER_KEY = 1000
BATCH = 50
FUZZ = settings(max_examples=PAYLOADS_PER_KEY, deadline=None, derandomize=True, database=None,
                phases=[Phase.explicit, Phase.generate],
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large])


def error_stream(peer) -> queue.Queue:
    reports: queue.Queue = queue.Queue()
    peer.subscribe(keys.errors(), lambda k, p: reports.put(ErrorReport.from_json(p)))
    return reports


def fuzz(sender, key, doc, decode, reports, component) -> int:
    """Put PAYLOADS_PER_KEY refused payloads on `key`; each must be answered by one report naming
    its field. Drawn first, then put in blocking batches, so the peer is not waited for one
    payload at a time."""
    drawn = []

    @FUZZ
    @given(bad_payloads(doc, decode))
    def draw(pair):
        drawn.append(pair)

    draw()
    assert len(drawn) >= PAYLOADS_PER_KEY
    for start in range(0, len(drawn), BATCH):
        batch = drawn[start:start + BATCH]
        for payload, _ in batch:
            sender.put(key, payload, block=True)
        answers = [reports.get(timeout=30) for _ in batch]
        assert {(r.component, r.key) for r in answers} == {(component, key)}, answers
        assert all(r.reason for r in answers)
        for payload, field in batch:      # a peer may report from more than one thread: match, not zip
            excerpt = payload[:200].decode("utf-8", "replace")
            match = next((r for r in answers if r.excerpt in (excerpt, "")
                          and (field is None or names(r.field, field))), None)
            assert match is not None, (field, payload[:200], [(r.field, r.reason[:80], r.excerpt[:60]) for r in answers])
            answers.remove(match)
    return len(drawn)


def names(reported: str, broken: str) -> bool:
    """Whether a report's field names the broken one: it, a part of it, or a field beside it, one
    that refers to it (a matrix entry may be reported as its symmetric partner, `cov[1][0]` for
    `cov[0][1]`; emptied place nodes as the `visited` place they no longer hold; removed entities
    as the relation whose figure is gone)."""
    beside = re.sub(r"(\[\d+\])+$", "", broken).rpartition(".")[0]
    return bool(reported) and (reported.startswith(beside) or broken.startswith(reported))


def nothing_on(inbox: queue.Queue) -> bool:
    return inbox.empty()


# ---------------------------------------------------------------- the language peer

def test_the_language_peer_refuses_bad_commands_and_still_parses(make_peer):
    peer, user = make_peer("language"), make_peer("user")
    reports = error_stream(user)
    parses: queue.Queue = queue.Queue()
    user.subscribe(keys.language_parse(), lambda k, p: parses.put(Parse.from_json(p)))
    service = serve_language(peer)
    doc = {"text": "go to the hydrant behind the cone", "id": "c1"}
    fuzz(user, keys.command(), doc, decode_command, reports, "language")
    ended = Status(component="policy", event="arrived", stamp=1.0, detail={"command_id": "c1"})
    fuzz(user, keys.status(), ended.to_dict(), Status.from_json, reports, "language")
    assert nothing_on(parses) and service.running is None
    user.put(keys.command(), Command(text="go to the hydrant behind the cone"))
    parse = parses.get(timeout=20)
    assert parse.command_id == "cmd-1"          # no refused command took an id
    assert parse.sdcs[0].landmark == "hydrant"
    service.close()


# ---------------------------------------------------------------- the simulated robot

SIM_WORLD = {
    "name": "fuzz", "robot": {"x": 1.0, "y": 1.0, "theta": 0.0}, "sensor": {"range": 3.0, "fov_deg": 120},
    "walls": [[[0.5, 0.5], [6.5, 0.5], [6.5, 2.5], [0.5, 2.5], [0.5, 0.5]]],
    "objects": [{"id": "c", "label": "cone", "x": 3.0, "y": 2.0}],
    "places": {"grid": 1.0},
}


def test_the_simulated_robot_refuses_bad_actions_and_still_moves(make_peer, tmp_path):
    path = tmp_path / "world.yaml"
    path.write_text(json.dumps(SIM_WORLD))
    peer, policy = make_peer("robot-sim"), make_peer("policy")
    reports = error_stream(policy)
    statuses: queue.Queue = queue.Queue()
    policy.subscribe(keys.status(), lambda k, p: statuses.put(Status.from_json(p)))
    server = sim_peer.serve(peer, load_world(path), seed=0)
    robot = server.robot
    here = robot.place
    there = sorted(robot.world.places.neighbors[here])[0]
    before = (robot.pose, robot.latest.seq, len(robot.trajectory), robot.place)

    def decode(payload):
        action = Action.from_json(payload)
        if action.kind != "stop":
            robot.check_route(action)                    # what the robot refuses besides the schema

    doc = Action(command_id="c1", sdc_index=0, kind="explore", target=there, path=[here, there]).to_dict()
    fuzz(policy, keys.policy_action(), doc, decode, reports, "robot-sim")
    assert (robot.pose, robot.latest.seq, len(robot.trajectory), robot.place) == before
    policy.put(keys.policy_action(), Action(command_id="c1", sdc_index=0, kind="explore", target=there,
                                            path=[here, there]))
    done = wait_until(lambda: next((s for s in iter(lambda: statuses.get(timeout=20), None)
                                    if s.event == "action_done"), None), timeout=30)
    assert done.detail["place"] == there and robot.place == there
    server.close()


# ---------------------------------------------------------------- the policy

def test_the_policy_refuses_bad_parses_maps_and_statuses_and_still_decides(make_peer):
    from policy.decision import Policy
    from policy.peer import observation_seq
    from tests.test_policy_learning import KnownMap
    from tests.test_policy_peer import EXACT, go_to_landmark_model, send_parse

    peer, others = make_peer("policy"), make_peer("mapper")
    reports = error_stream(others)
    actions: queue.Queue = queue.Queue()
    others.subscribe(keys.policy_action(), lambda k, p: actions.put(Action.from_json(p)))
    served = serve_policy(peer, policy=Policy(go_to_landmark_model(), similarity=EXACT))
    world = KnownMap({"chair": "right", "lamp": "left"})
    parse = Parse(command_id="tiny", text="go to the chair", sdcs=[SDC(verb="go", relation="to", landmark="chair")],
                  annotations=Annotations(command_id="tiny"))
    send_parse(others, served, parse)

    def state():
        return (served.parse.command_id, served.sdc, served.decisions, served.waiting_for, served.need_seq,
                served.latest.seq if served.latest else None)

    waiting_for_a_map = state()
    fuzz(others, keys.language_parse(), parse.to_dict(), Parse.from_json, reports, "policy")
    for key in (keys.map_distribution(), keys.map_compact()):   # v1 is read until the compact stream shows up
        fuzz(others, key, world.distribution().to_dict(), MapDistribution.from_json, reports, "policy")
    assert state() == waiting_for_a_map
    others.put(keys.map_distribution(), world.distribution())
    first = actions.get(timeout=20)
    assert first.kind != "stop" and first.landmark == "chair"
    wait_until(lambda: served.waiting_for == "action_done")
    moving = state()

    def decode_status(payload):
        status = Status.from_json(payload)
        if status.event == "action_done" and status.detail.get("command_id") in (None, "tiny"):
            observation_seq(status.detail)               # what the policy refuses besides the schema

    done = Status(component="robot-sim", event="action_done", stamp=1.0,
                  detail={"observation_seq": len(first.path) - 1, "command_id": "tiny"})
    fuzz(others, keys.status(), done.to_dict(), decode_status, reports, "policy")
    assert state() == moving
    world.move(first.path)
    others.status("action_done", **done.detail)
    wait_until(lambda: served.waiting_for == "observation")
    after = world.distribution()
    after.observation_seq = done.detail["observation_seq"]
    others.put(keys.map_compact(), after)
    assert actions.get(timeout=20).command_id == "tiny" and served.decisions == 2
    served.close()


# ---------------------------------------------------------------- the mapper

def test_the_mapper_refuses_bad_observations_and_annotations_and_its_map_is_unchanged(make_peer):
    from bridge.messages import Entity, Relation, Observation
    from mapper.checks import admitted

    peer, robot_peer = make_peer("mapper"), make_peer("robot-sim")
    reports = error_stream(robot_peer)
    service = serve_mapper(peer, config={"particles": 8}, seed=0)
    robot = ScriptedRobot([("cone", 4.0, 2.0), ("hydrant", 6.0, -1.0)])
    annotations = Annotations(command_id="c1", entities=[Entity(ref="e0", label="hydrant"),
                                                         Entity(ref="e1", label="cone")],
                              relations=[Relation(relation="behind", figure="e0", ground="e1")])
    for pose in [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (2.0, 0.0, 0.1)]:
        robot_peer.put(keys.observations(), robot.move(pose))
    robot_peer.put(keys.annotations(), annotations)
    wait_until(lambda: service.mapper.command_id == "c1" and service.mapper.observation_seq == 2, timeout=20)

    def current():
        replies = [r for r in robot_peer.query(keys.map_query(), timeout=10) if r.ok]
        return replies[0].payload

    before = current()
    following = robot.move((2.5, 0.0, 0.1))
    checks = {keys.observations(): (following, Observation), keys.annotations(): (annotations, Annotations)}
    for key, (good, kind) in checks.items():
        fuzz(robot_peer, key, good.to_dict(), lambda p, kind=kind: admitted(kind.from_json(p), service.config),
             reports, "mapper")
    oversized = b"{" + b" " * (9 * 1024 * 1024) + b"}"
    robot_peer.put(keys.observations(), oversized, block=True)
    assert "exceeds" in reports.get(timeout=20).reason
    assert current() == before                   # byte for byte
    robot_peer.put(keys.observations(), following)
    wait_until(lambda: service.mapper.observation_seq == 3, timeout=20)
