"""The policy peer over real in-process Zenoh, with a scripted mapper and robot."""

import queue

import pytest

from bridge import keys
from bridge.messages import SDC, Action, Annotations, Parse, Status
from conftest import wait_until
from policy.decision import Policy
from policy.model import Model
from policy.peer import serve
from test_policy_core import EXACT
from test_policy_learning import KnownMap


def go_to_landmark_model():
    """Hand weights: moves prefer ending near the landmark, stops prefer it even more."""
    model = Model(EXACT.names)
    model.weights[0, model.layout.index("m1:closeness*sim_landmark:exact")] = -1.0
    model.weights[0, model.layout.index("m1:stop*closeness_all_observed*sim_landmark:exact")] = -2.0
    return model


def send_parse(language, served, parse):
    """Put the parse until the policy has taken it (a fresh subscription takes a moment to reach peers)."""
    def taken():
        if served.parse is not None and served.parse.command_id == parse.command_id:
            return True
        language.put(keys.language_parse(), parse)
        return False
    wait_until(taken, 5, interval=0.2)


def test_peer_publishes_actions_then_stop_and_arrives(make_peer):
    policy_peer = make_peer("policy")
    mapper, robot, language, user = (make_peer(n) for n in ("mapper", "robot", "language", "user"))
    actions, statuses = queue.Queue(), []
    user.subscribe(keys.policy_action(), lambda k, p: actions.put(Action.from_json(p)))
    user.subscribe(keys.status(), lambda k, p: statuses.append(Status.from_json(p)))
    served = serve(policy_peer, policy=Policy(go_to_landmark_model(), similarity=EXACT))
    try:
        world = KnownMap({"chair": "right", "lamp": "left"})
        seq = 0

        def publish_map():
            d = world.distribution()
            d.observation_seq = seq
            mapper.put(keys.map_distribution(), d)

        publish_map()                                   # a map for no command yet: ignored until the parse
        sdcs = [SDC(verb="go", relation="to", landmark="chair")]
        send_parse(language, served, Parse(command_id="tiny", text="go to the chair", sdcs=sdcs,
                                           annotations=Annotations(command_id="tiny")))
        wait_until(lambda: any(s.event == "command" for s in statuses), 5)
        publish_map()
        seen = []
        for _ in range(5):
            action = actions.get(timeout=5)
            seen.append(action)
            assert action.command_id == "tiny" and action.sdc_index == 0
            if action.kind == "stop":
                break
            world.move(action.path)
            seq += len(action.path) - 1
            robot.status("action_done", observation_seq=seq, command_id="tiny")
            publish_map()
        assert seen[0].kind != "stop" and seen[0].landmark == "chair"
        assert seen[-1].kind == "stop" and world.place == "r2"
        arrived = wait_until(lambda: [s for s in statuses if s.event == "arrived"], 5)
        assert arrived[0].detail["sdcs_completed"] == 1 and arrived[0].detail["decisions"] == len(seen)
        decisions = [s for s in statuses if s.event == "decision"]
        assert decisions[0].detail["sdc"] == 1 and decisions[0].detail["of"] == 1
        assert decisions[0].detail["alternatives"] and all("cost" in a for a in decisions[0].detail["alternatives"])
    finally:
        served.close()


def test_peer_reports_a_missing_mapper_and_keeps_serving(make_peer):
    policy_peer = make_peer("policy")
    language, user = make_peer("language"), make_peer("user")
    statuses = []
    user.subscribe(keys.status(), lambda k, p: statuses.append(Status.from_json(p)))
    served = serve(policy_peer, policy=Policy(go_to_landmark_model(), similarity=EXACT))
    served.config = dict(served.config, map_timeout=0.3)
    try:
        send_parse(language, served, Parse(command_id="lonely", text="go to the chair",
                                           sdcs=[SDC(verb="go", landmark="chair")],
                                           annotations=Annotations(command_id="lonely")))
        waiting = wait_until(lambda: [s for s in statuses if s.event == "waiting"], 5)
        assert "mapper" in waiting[0].detail["reason"] and waiting[0].detail["command_id"] == "lonely"
        assert served._thread.is_alive()
    finally:
        served.close()


def test_a_new_command_preempts_the_current_one(make_peer):
    """The second command's first decision waits for the robot to end the first one's move and
    for a map that has observed it: decided before, it would start from where the robot was."""
    policy_peer = make_peer("policy")
    mapper, robot, language, user = (make_peer(n) for n in ("mapper", "robot", "language", "user"))
    actions = queue.Queue()
    user.subscribe(keys.policy_action(), lambda k, p: actions.put(Action.from_json(p)))
    served = serve(policy_peer, policy=Policy(go_to_landmark_model(), similarity=EXACT))
    try:
        world = KnownMap({"chair": "right", "lamp": "left"})
        taken = {}

        def publish_map(command, seq):
            d = world.distribution()
            d.command_id, d.observation_seq = command, seq
            mapper.put(keys.map_distribution(), d)

        for command, landmark in (("first", "chair"), ("second", "lamp")):
            send_parse(language, served, Parse(command_id=command, text=f"go to the {landmark}",
                                               sdcs=[SDC(verb="go", relation="to", landmark=landmark)],
                                               annotations=Annotations(command_id=command)))
            publish_map(command, 0)
            if command == "second":                  # the robot is still on the first command's move
                with pytest.raises(queue.Empty):
                    actions.get(timeout=1.0)
                world.move(taken["first"].path)
                robot.status("action_done", observation_seq=3, command_id="first")
                publish_map(command, 3)
            taken[command] = actions.get(timeout=5)
            assert (taken[command].command_id, taken[command].landmark) == (command, landmark)
        assert served.parse.command_id == "second" and served.decisions == 1
        assert taken["second"].path[0] == taken["first"].path[-1]      # from where the first move ended
    finally:
        served.close()


def test_peer_asks_the_mapper_queryable_when_the_stream_is_silent(make_peer):
    """The distribution never comes on the stream; the policy gets it from langmap/<robot>/map."""
    policy_peer = make_peer("policy")
    mapper, language, user = make_peer("mapper"), make_peer("language"), make_peer("user")
    world = KnownMap({"chair": "right"})
    mapper.queryable(keys.map_query(), lambda key, params: world.distribution())
    actions = queue.Queue()
    user.subscribe(keys.policy_action(), lambda k, p: actions.put(Action.from_json(p)))
    served = serve(policy_peer, policy=Policy(go_to_landmark_model(), similarity=EXACT))
    served.config = dict(served.config, map_timeout=0.3)
    try:
        send_parse(language, served, Parse(command_id="tiny", text="go to the chair",
                                           sdcs=[SDC(verb="go", relation="to", landmark="chair")],
                                           annotations=Annotations(command_id="tiny")))
        action = actions.get(timeout=5)
        assert action.command_id == "tiny" and action.landmark == "chair" and action.kind != "stop"
    finally:
        served.close()


def test_a_robot_that_starts_before_the_first_decision_does_not_end_the_command(make_peer):
    """The robot's `started` and the parse come on different links and worker threads, so under
    load the loop can see the parse first. Before any action the robot's seqs restarting from 0
    break nothing: the command goes on (a restart after an action still ends it: test_reliability_restarts)."""
    policy_peer = make_peer("policy")
    mapper, language, user = make_peer("mapper"), make_peer("language"), make_peer("user")
    actions, statuses = queue.Queue(), []
    user.subscribe(keys.policy_action(), lambda k, p: actions.put(Action.from_json(p)))
    user.subscribe(keys.status(), lambda k, p: statuses.append(Status.from_json(p)))
    served = serve(policy_peer, policy=Policy(go_to_landmark_model(), similarity=EXACT))
    try:
        send_parse(language, served, Parse(command_id="late", text="go to the chair",
                                           sdcs=[SDC(verb="go", relation="to", landmark="chair")],
                                           annotations=Annotations(command_id="late")))
        served.events.put(("status", Status(component="robot-sim", event="started", stamp=0.0,
                                            detail={"observation_seq": 0})))   # the loop's order under load
        d = KnownMap({"chair": "right"}).distribution()
        d.command_id = "late"
        assert mapper.wait_for_reader(keys.map_distribution(), 10)
        mapper.put(keys.map_distribution(), d)
        action = actions.get(timeout=10)
        assert (action.command_id, action.landmark) == ("late", "chair")
        assert served.parse.command_id == "late" and not [s for s in statuses if s.event == "gave_up"]
    finally:
        served.close()
