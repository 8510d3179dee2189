"""The visit-history columns (policy/history.py): what they count, and that they break an A-B oscillation."""

import json

import numpy as np
import pytest

from bridge.messages import MapDistribution, MapNode, Particle, PlaceNode, Places, RobotEstimate, SDC
from policy import Policy
from policy.actions import Candidate, PlaceGraph
from policy.features import Similarity
from policy.history import HISTORY_FEATURES, VisitHistory
from policy.model import DEFAULT_MODEL, Model, ModelError

LINE = [f"p{i}" for i in range(8)]          # places p0 - p1 - ... - p7, 1 m apart on a line


def line_belief(robot: str, seq: int, command_id: str = "h1") -> MapDistribution:
    nodes = [PlaceNode(p, float(i), 0.0, frontier=False) for i, p in enumerate(LINE)]
    edges = [(a, b) for a, b in zip(LINE, LINE[1:])]
    cone = MapNode("c", "object", "cone", "observed", (3.5, 5.0), ((0.05, 0.0), (0.0, 0.05)))
    x = float(LINE.index(robot))
    return MapDistribution(seq=seq, observation_seq=seq, stamp=0.0, ess=1.0, robot=RobotEstimate(x, 0.0, 0.0),
                           places=Places(visited=robot, nodes=nodes, edges=edges),
                           particles=[Particle(1.0, [cone])], command_id=command_id)


def test_history_counts_earlier_decision_places_once_per_state():
    h = VisitHistory()
    moves = [Candidate("backtrack", "p1", ("p2", "p1"), None), Candidate("backtrack", "p3", ("p2", "p3"), None),
             Candidate("stop", None, (), None)]
    for seq, place in enumerate(["p1", "p2", "p1", "p2"]):
        h.observe(line_belief(place, seq))
    h.observe(line_belief("p2", 3))               # the same state evaluated again is not a new visit
    graph = PlaceGraph(line_belief("p2", 0).places)
    F = h.features(moves, graph, "p2", 10.0)
    assert F.shape == (3, len(HISTORY_FEATURES))
    # p1: decided there twice, it is where the robot came from (p1 -> p2), and going there turns straight back
    assert F[0].tolist() == pytest.approx([2.0, 1.0, 0.0, 1.0, 0.1])
    assert F[1].tolist() == [0.0, 0.0, 0.0, 0.0, 0.0]      # p3: never been there, straight on
    assert F[2].tolist() == [0.0, 0.0, 1.0, 0.0, 0.0]      # stop at p2, where the robot had decided once before
    h.observe(line_belief("p5", 0, command_id="h2"))   # a new command starts a fresh history
    assert not h.features(moves, PlaceGraph(line_belief("p5", 0).places), "p5", 10.0).any()


def test_a_move_back_after_shuttling_twice_is_a_bounce():
    h = VisitHistory()
    moves = [Candidate("backtrack", "p1", ("p2", "p1"), None), Candidate("backtrack", "p1", ("p2", "p1"), "cone"),
             Candidate("backtrack", "p3", ("p2", "p3"), None), Candidate("stop", None, (), None)]
    for seq, place in enumerate(["p1", "p2", "p1"]):
        h.observe(line_belief(place, seq))
    assert not h.bounces(moves, "p1").any()
    h.observe(line_belief("p2", 3))
    assert h.bounces(moves, "p2").tolist() == [True, True, False, False]
    h.observe(line_belief("p3", 4))                      # moved on: p1 is no longer a shuttle's other end
    assert not h.bounces(moves, "p3").any()


def short_step_model(similarity: Similarity, history_weight: float) -> Model:
    """Likes short moves, never stops: memoryless, it shuttles between two neighbouring places."""
    model = Model(similarity.names, moments=2)
    model.weights[0, model.layout.index("m1:step_length")] = 1.0
    model.weights[0, model.layout.index("m1:stop")] = 10.0
    model.weights[0, model.layout.index("history:end_visits")] = history_weight
    return model


def walk(policy: Policy, steps: int) -> list[str]:
    sdc = SDC(verb="go")
    policy.reset()
    robot, visited = "p3", ["p3"]
    for seq in range(steps):
        action = policy.decide([sdc], 0, line_belief(robot, seq))
        assert action.kind != "stop"
        robot = action.target
        visited.append(robot)
    return visited


@pytest.fixture(scope="module")
def similarity():
    return Similarity()


def test_the_history_feature_breaks_an_a_b_oscillation(similarity):
    memoryless = Policy(short_step_model(similarity, 0.0), similarity=similarity)
    shuttle = walk(memoryless, 8)
    assert any(shuttle[i] == shuttle[i + 2] for i in range(len(shuttle) - 2)), shuttle    # it goes back and forth
    # but never a third time between the same two places in a row (the guard, `bounces`)
    assert all(len(set(shuttle[i:i + 5])) > 2 for i in range(len(shuttle) - 4)), shuttle
    remembering = Policy(short_step_model(similarity, 2.0), similarity=similarity)
    route = walk(remembering, 8)
    assert len(set(route)) >= 5, route                           # it moves on to places it has not been


def test_the_appended_columns_follow_the_layout_and_time_inside_features(similarity):
    policy = Policy(short_step_model(similarity, 1.0), similarity=similarity)
    decision = policy.evaluate([SDC(verb="go")], 0, line_belief("p3", 0))
    assert set(decision.seconds) == {"enumeration", "features", "cost"}
    assert decision.features.shape[1] == len(policy.model.layout)
    start = policy.model.layout.index(HISTORY_FEATURES[0])
    assert policy.model.layout[start:start + len(HISTORY_FEATURES)] == list(HISTORY_FEATURES)


def edited_default_model(path, keep=None, extra=()):
    """The shipped model file with only the columns `keep(name)` accepts, and `extra` ones (weight 0)."""
    data = json.loads(DEFAULT_MODEL.read_text(encoding="utf-8"))
    columns = [i for i, n in enumerate(data["feature_layout"]) if keep is None or keep(n)]
    data["feature_layout"] = [data["feature_layout"][i] for i in columns] + list(extra)
    data["weights"] = {w: [row[i] for i in columns] + [0.0] * len(extra) for w, row in data["weights"].items()}
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def test_a_model_file_without_the_history_columns_is_refused_naming_them(tmp_path):
    old = edited_default_model(tmp_path / "old.json", keep=lambda n: n not in HISTORY_FEATURES)   # a file from before
    with pytest.raises(ModelError, match="history:end_visits"):
        Model.load(old)


def test_ablating_history_masks_exactly_its_columns(similarity):
    model = Model(similarity.names, ablate=["history"])
    assert [n for n, m in zip(model.layout, model.mask) if m == 0] == list(HISTORY_FEATURES)
    stop_ablated = Model(similarity.names, ablate=["stop"])
    assert all(stop_ablated.mask[model.layout.index(n)] == 1 for n in HISTORY_FEATURES)


def test_a_clause_does_not_go_back_to_a_place_it_decided_at_twice():
    h = VisitHistory()
    moves = [Candidate("backtrack", "p1", ("p2", "p1"), None), Candidate("backtrack", "p3", ("p2", "p3"), "cone"),
             Candidate("stop", None, (), None)]
    for seq, (place, clause) in enumerate([("p1", 0), ("p2", 0), ("p1", 0), ("p3", 1), ("p2", 1), ("p3", 1)]):
        h.observe(line_belief(place, seq), clause)
    assert h.worn(moves, 0).tolist() == [True, False, False]     # p1: twice in clause 0; p3 only in clause 1
    assert h.worn(moves, 1).tolist() == [False, True, False]     # p3: twice in clause 1; a stop is never worn
    assert not h.worn(moves, 2).any()                             # a clause begun here has no history yet


def clause_walk(policy: Policy, sdcs: list[SDC], steps: int) -> list[str]:
    """Decision places of clause 0 from p3 until it stops or `steps` decisions are made."""
    policy.reset()
    robot, visited = "p3", ["p3"]
    for seq in range(steps):
        action = policy.decide(sdcs, 0, line_belief(robot, seq))
        if action.kind == "stop":
            break
        robot = action.target
        visited.append(robot)
    return visited


def test_in_a_route_direction_a_shuttling_clause_moves_on_then_stops(similarity):
    memoryless = Policy(short_step_model(similarity, 0.0), similarity=similarity)
    alone = clause_walk(memoryless, [SDC(verb="go")], 12)
    assert len(alone) == 13 and max(alone.count(p) for p in set(alone)) > 2, alone   # one clause: searches on
    route = [SDC(verb="go"), SDC(verb="turn left", heading="left")]
    leg = clause_walk(memoryless, route, 30)
    assert max(leg.count(p) for p in set(leg)) <= 2, leg             # no place decided at a third time
    assert len(leg) < 31, leg                                        # and the clause ends with a stop
    assert set(leg) == set(LINE), leg                                # after it has moved on through every place
    memoryless.reset()
    last = [SDC(verb="turn left", heading="left"), SDC(verb="go")]
    robot, visited = "p3", ["p3"]
    for seq in range(12):                                            # the last clause has no next one to hand on to
        robot = memoryless.decide(last, 1, line_belief(robot, seq)).target
        visited.append(robot)
    assert max(visited.count(p) for p in set(visited)) > 2, visited
