"""Questions when the belief over a clause's landmark is split: the trigger on hand-built two-particle
beliefs, the options' descriptions, answers grounded against them, and the view an answer leaves."""

import queue

import pytest

from bridge import keys
from bridge.messages import (SDC, Action, Annotations, Answer, ErrorReport, MapDistribution, MapNode, Parse,
                             Particle, PlaceNode, Places, Question, Status)
from bridge.messages import RobotEstimate
from bridge.schema import WireError
from bridge.sim.answering import Oracle
from bridge.sim.worlds import hydrant_cone
from conftest import wait_until
from policy.decision import Policy
from policy.experiments.dialogue import questions
from policy.peer import serve
from policy.questions import Dialogue, ground_answer, grounding_belief
from policy.runs.episode import run_episode
from policy.runs.record import reached, score_against
from policy.settings import settings
from test_policy_core import EXACT
from test_policy_learning import EDGES, PLACES
from test_policy_peer import go_to_landmark_model, send_parse

CONE = MapNode("L3", "object", "cone", "observed", (2.0, 2.6), ((0.01, 0), (0, 0.01)))
PARSE = Parse(command_id="c1", text="go to the chair", sdcs=[SDC(verb="go", relation="to", landmark="chair")],
              annotations=Annotations(command_id="c1"))


def chair(node_id, y, status="observed"):
    return MapNode(node_id, "object", "chair", status, (2.0, y), ((0.01, 0), (0, 0.01)))


def belief(first: float, nodes_a=None, nodes_b=None) -> MapDistribution:
    """Two particles on the junction's places, robot at s facing +x: the first puts its chair on
    the left arm (by a cone), the second on the right, weighted `first` and 1 - `first`."""
    places = Places("s", [PlaceNode(p, x, y) for p, (x, y) in PLACES.items()], EDGES)
    a = nodes_a if nodes_a is not None else [chair("L1", 2.0), CONE]
    b = nodes_b if nodes_b is not None else [chair("L2", -2.0), CONE]
    return MapDistribution(seq=0, observation_seq=0, stamp=0.0, ess=2.0, robot=RobotEstimate(0.0, 0.0, 0.0),
                           places=places, particles=[Particle(first, a), Particle(1.0 - first, b)],
                           command_id="c1")


def dialogue(**overrides) -> Dialogue:
    return Dialogue({**settings("questions"), **overrides})


def test_asks_when_two_observed_objects_share_the_mass():
    question = dialogue().consider(PARSE, 0, belief(0.5))
    assert question is not None and question.command_id == "c1" and question.sdc_index == 0
    options = {o.description: o for o in question.options}
    assert set(options) == {"the chair near the cone", "the chair on your right"}
    assert options["the chair near the cone"].node_ids == ["L1"] and options["the chair near the cone"].at == (2.0, 2.0)
    assert question.text == "Which chair: the chair near the cone or the chair on your right?"


def test_does_not_ask_when_one_particle_holds_the_mass():
    assert dialogue().consider(PARSE, 0, belief(0.97)) is None


def test_does_not_ask_when_the_question_costs_more_than_the_answer_saves():
    assert dialogue(price_m=10.0).consider(PARSE, 0, belief(0.5)) is None
    assert dialogue(price_m=1.0).consider(PARSE, 0, belief(0.5)) is not None


def test_one_question_at_a_time_and_never_the_same_twice():
    d = dialogue()
    first = d.consider(PARSE, 0, belief(0.5))
    assert d.consider(PARSE, 0, belief(0.5)) is None          # one open
    assert d.expire() is first
    assert d.consider(PARSE, 0, belief(0.5)) is None          # asked about this clause already
    assert d.view(belief(0.5), 0).particles[0].nodes == belief(0.5).particles[0].nodes   # unanswered: as it was


def test_a_hypothesized_chair_is_one_not_seen_yet():
    alternatives = grounding_belief(belief(0.5, nodes_b=[chair("h0", 5.0, "hypothesized")]), PARSE.sdcs[0],
                                    lambda label: label == "chair", 1.0)
    assert [(a.at is None, a.mass) for a in alternatives] == [(False, 0.5), (True, 0.5)]
    question = dialogue().consider(PARSE, 0, belief(0.5, nodes_b=[chair("h0", 5.0, "hypothesized"), CONE]))
    assert [o.label for o in question.options][1] == "another one" and question.options[1].at is None


def test_the_words_decide_when_the_map_relates_the_object_as_the_clause_says():
    behind = Parse(command_id="c1", text="go to the chair behind the cone",
                   sdcs=[SDC(verb="go", relation="to", landmark="chair", nav_relation="behind", nav_landmark="cone")],
                   annotations=Annotations(command_id="c1"))
    d = belief(0.5)
    d.particles[0].edges = [("L1", "L3", "behind")]
    d.particles[1].edges = [("L1", "L3", "behind")]
    d.particles[1].nodes = [chair("L1", 2.0), chair("L2", -2.0), CONE]
    assert dialogue().consider(behind, 0, d) is None


def test_answers_pick_the_option_they_describe():
    question = dialogue().consider(PARSE, 0, belief(0.5))
    by = {o.description: i for i, o in enumerate(question.options)}
    assert ground_answer("the one near the cone", question.options, 0.5) == by["the chair near the cone"]
    assert ground_answer("it's the one on the right", question.options, 0.5) == by["the chair on your right"]
    with pytest.raises(WireError) as bad:
        ground_answer("the purple elephant", question.options, 0.5)
    assert bad.value.field == "text"


def test_a_bad_answer_is_refused_naming_the_field_and_changes_nothing():
    d = dialogue()
    question = d.consider(PARSE, 0, belief(0.5))
    for answer, field in ((Answer("q9", "the one near the cone"), "question_id"),
                          (Answer(question.question_id, "the one near the cone", "other"), "command_id"),
                          (Answer(question.question_id, "no idea"), "text")):
        with pytest.raises(WireError) as bad:
            d.answer(answer)
        assert bad.value.field == field
        assert d.open is question and not d.grounded
    d.answer(Answer(question.question_id, "the one near the cone", "c1"))
    with pytest.raises(WireError, match="closed") as closed:
        d.answer(Answer(question.question_id, "the one near the cone"))
    assert closed.value.field == "question_id"


def test_an_answer_leaves_only_the_chosen_object_to_decide_on():
    d = dialogue()
    question = d.consider(PARSE, 0, belief(0.5))
    d.answer(Answer(question.question_id, "the one near the cone"))
    view = d.view(belief(0.5), 0)
    assert [[n.id for n in p.nodes] for p in view.particles] == [["L1", "L3"], ["L3"]]
    assert d.view(belief(0.5), 1) == belief(0.5)               # another clause: untouched


def test_not_seen_yet_rules_out_what_was_seen_and_looks_beyond_the_frontier():
    d = dialogue()
    seen_and_guessed = belief(0.5, nodes_b=[chair("h0", 5.0, "hypothesized"), CONE])
    seen_and_guessed.places.nodes[-1].frontier = True          # f2, the end of the corridor ahead
    question = d.consider(PARSE, 0, seen_and_guessed)
    d.answer(Answer(question.question_id, "another one, not that one"))
    view = d.view(seen_and_guessed, 0)
    first, second = ([(n.label, n.status, n.mean) for n in p.nodes if n.label == "chair"] for p in view.particles)
    assert first == [("chair", "hypothesized", (4.0, 0.0))]    # L1 gone, the one meant beyond the frontier
    assert second == [("chair", "hypothesized", (2.0, 5.0))]


def test_the_oracle_answers_with_the_option_at_the_goal():
    world = hydrant_cone.generate("2H1C", seed=3, sensor_range=3.0)
    x0, y0, _ = world.robot
    goal = (world.goal.x - x0, world.goal.y - y0)             # the map frame: the start pose, facing +x
    other = next((o.x - x0, o.y - y0) for o in world.objects if o.label == "hydrant" and o.id != world.goal.object)
    options = [{"label": "a", "description": "the hydrant on your left", "at": list(other)},
               {"label": "b", "description": "the hydrant on your right", "at": list(goal)}]
    question = Question.from_dict({"schema": Question.SCHEMA, "command_id": "c", "question_id": "q1",
                                   "text": "Which hydrant?", "options": options})
    assert Oracle(world)(question) == "the hydrant on your right"
    question.options[1].at = None
    assert Oracle(world)(question) == "the hydrant on your right"   # the goal not near: the one not seen yet


def test_messages_are_validated_naming_the_field():
    with pytest.raises(WireError) as one:
        Question.from_dict({"schema": Question.SCHEMA, "command_id": "c", "question_id": "q1", "text": "Which?",
                            "options": [{"label": "a", "description": "x"}]})
    assert one.value.field == "options"
    with pytest.raises(WireError) as empty:
        Question.from_dict({"schema": Question.SCHEMA, "command_id": "c", "question_id": "q1", "text": "Which?",
                            "options": [{"label": "a", "description": "x"}, {"label": " ", "description": "y"}]})
    assert empty.value.field == "options[1].label"
    with pytest.raises(WireError) as bad:
        Answer.from_dict({"schema": Answer.SCHEMA, "question_id": "q 1", "text": "the left one"})
    assert bad.value.field == "question_id"
    with pytest.raises(WireError) as blank:
        Answer.from_dict({"schema": Answer.SCHEMA, "question_id": "q1", "text": "  "})
    assert blank.value.field == "text"


def test_the_peer_waits_then_carries_on_with_its_best_guess(make_peer):
    policy_peer = make_peer("policy")
    mapper, language, user = (make_peer(n) for n in ("mapper", "language", "user"))
    actions, statuses, errors = queue.Queue(), [], queue.Queue()
    user.subscribe(keys.policy_action(), lambda k, p: actions.put(Action.from_json(p)))
    user.subscribe(keys.status(), lambda k, p: statuses.append(Status.from_json(p)))
    user.subscribe(keys.errors(), lambda k, p: errors.put(ErrorReport.from_json(p)))
    served = serve(policy_peer, policy=Policy(go_to_landmark_model(), similarity=EXACT), ask=True)
    served.dialogue.config = dict(served.dialogue.config, wait_s=1.0)
    try:
        mapper.put(keys.map_distribution(), belief(0.5))
        send_parse(language, served, PARSE)
        mapper.put(keys.map_distribution(), belief(0.5))
        asked = wait_until(lambda: [s for s in statuses if s.event == "question"], 5)
        assert actions.empty()                                  # it asks instead of moving
        user.put(keys.answer(), Answer("q7", "the one near the cone"))
        error = errors.get(timeout=5)
        assert error.key == keys.answer() and error.field == "question_id"
        wait_until(lambda: [s for s in statuses if s.event == "unanswered"], 10)
        action = actions.get(timeout=5)                         # then it decides without the answer
        assert action.command_id == "c1"
        user.put(keys.answer(), Answer(asked[0].detail["question_id"], "the one near the cone"))
        late = errors.get(timeout=5)
        assert late.field == "question_id" and "closed" in late.reason
        assert served._thread.is_alive()
    finally:
        served.close()


def test_in_process_the_oracles_answer_changes_the_goal_and_the_bench_counts_it():
    world = hydrant_cone.generate("2H1C", seed=3, sensor_range=3.0)
    policy = Policy()
    runs = {name: score_against(run_episode(world, "go to the hydrant", policy, seed=3, dialogue=d, oracle=o), world)
            for name, d, o in (("without", None, None), ("oracle", Dialogue(), Oracle(world)),
                               ("silent", Dialogue(), None))}
    assert not reached(runs["without"]) and reached(runs["oracle"]) and not reached(runs["silent"])
    assert len(runs["oracle"].questions) == 1 and runs["oracle"].answers == [runs["oracle"].questions[0].options[0].label]
    assert runs["silent"].answers == [None] and runs["silent"].distance == runs["without"].distance
    assert questions(list(runs.values())) == {"per_run": round(2 / 3, 2), "runs_asking": 66.7}
