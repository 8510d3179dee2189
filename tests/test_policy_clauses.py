"""Clause features on hand-built beliefs: counts, sides, distances, path constraints, headings, word overlap.

Each feature is checked against a value worked out by hand, and a model with a hand-set weight
on it shows the learner can use it: the second door, the door on the left, the path of the
commanded length, the path that keeps out of the kitchen, the stop that turns left.
"""

import json
import math

import numpy as np
import pytest

from bridge.messages import (SDC, Distance, MapNode, Particle, PathConstraint, PlaceNode, Places)
from policy.actions import PlaceGraph, enumerate_actions
from policy.clauses import clause_layout
from policy.decision import Policy
from policy.distance import counted
from policy.features import Featurizer, SdcStart, Similarity
from policy.geometry import PathTree, wrap
from policy.model import DEFAULT_MODEL, Model, ModelError
from policy.path_constraints import inside
from policy.settings import settings
from policy.words import word_overlap
from test_policy_core import EXACT, distribution, line_places, node
from test_policy_history import edited_default_model

LEFT_DOORS = [(1.5, 1.0), (3.5, 1.0), (5.5, 1.0)]
RIGHT_DOORS = [(2.5, -1.0)]


def doors(places=None, particles=None):
    """A corridor p0..p7 along +x, doors beside it at x = 1.5, 3.5, 5.5 on the left and 2.5 on the right."""
    places = places or line_places(8)
    xy = LEFT_DOORS + RIGHT_DOORS
    particles = particles or [Particle(1.0, [node(f"d{i}", "door", x, y) for i, (x, y) in enumerate(xy)])]
    return distribution(places, particles)


@pytest.fixture(scope="module")
def similarity():
    return Similarity()


def model_with(similarity, **weights) -> Model:
    model = Model(similarity.names, moments=2)
    for name, w in weights.items():
        model.weights[0, model.layout.index(name.replace("__", ":"))] = w
    return model


def evaluate(model, d, sdc, similarity=EXACT, index=0, sdcs=None):
    policy = Policy(model, similarity=similarity)
    return policy, policy.evaluate(sdcs or [sdc], index, d)


def column(decision, model, name, target, landmark="door", kind=None):
    i = next(i for i, c in enumerate(decision.candidates)
             if c.target == target and c.landmark == landmark and (kind is None or c.kind == kind))
    return decision.features[i, model.layout.index(name)]


# ------------------------------------------------------------------ geometry


def test_projection_says_which_side_of_the_path_a_point_is_on():
    xy = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]])        # east, then north
    tree = PathTree(xy, np.array([-9999, 0, 1]), 0, 0.0)
    q = np.array([[1.0, 1.0], [1.0, -1.0], [3.0, 1.0], [0.0, 2.0]])
    arc, lateral, side = tree.project(q, signed=True)
    np.testing.assert_allclose(side[1, :2], [1.0, -1.0])        # left and right of the eastward leg
    np.testing.assert_allclose(side[2, 2], -1.0)                # right of the northward leg (x = 3)
    np.testing.assert_allclose(side[0, 3], 1.0)                 # the one-point path: the start heading's left
    assert arc[2, 2] == pytest.approx(3.0) and lateral[2, 2] == pytest.approx(1.0)
    unsigned = tree.project(q)
    np.testing.assert_array_equal(unsigned[0], arc)
    np.testing.assert_array_equal(unsigned[1], lateral)


# ------------------------------------------------------------------ ordinal


@pytest.mark.parametrize("sdc, target, at, deficit, beyond", [
    # the 2nd door without a side is the right-hand one at x = 2.5: p3 ends 1.12 m from it,
    # p4 passed it (1.80 m), p1 has passed one door only (x = 2.5 is 1.5 m ahead of its end)
    (SDC(landmark="door", ordinal=2), "p3", 1.0, 0.0, 0.0),
    (SDC(landmark="door", ordinal=2), "p4", 0.0, 0.0, 1.0),
    (SDC(landmark="door", ordinal=2), "p1", 0.0, 0.5, 0.0),
    # on the left the 2nd door is at x = 3.5: p4 is 1.12 m from it, p5 passed it, p2 is short of it
    (SDC(landmark="door", ordinal=2, side="left"), "p4", 1.0, 0.0, 0.0),
    (SDC(landmark="door", ordinal=2, side="left"), "p5", 0.0, 0.0, 1.0),
    (SDC(landmark="door", ordinal=2, side="left"), "p2", 0.0, 0.5, 0.0),
    # there is no second door on the right
    (SDC(landmark="door", ordinal=2, side="right"), "p7", 0.0, 0.5, 0.0),
    # the last door on the left: at x = 5.5 (p5, p6); from p4 another lies ahead
    (SDC(landmark="door", ordinal=-1, side="left"), "p6", 1.0, 0.0, 0.0),
    (SDC(landmark="door", ordinal=-1, side="left"), "p4", 0.0, 1.0, 0.0),
])
def test_ordinal_features_count_the_instances_the_path_passes(sdc, target, at, deficit, beyond):
    model = Model(EXACT.names)
    _, decision = evaluate(model, doors(), sdc)
    assert column(decision, model, "m1:ordinal:at", target) == at
    assert column(decision, model, "m1:ordinal:deficit", target) == deficit
    assert column(decision, model, "m1:ordinal:beyond", target) == beyond
    assert column(decision, model, "m1:ordinal:at", target, landmark=None) == 0.0     # no landmark, no count


def test_a_particle_with_fewer_doors_puts_the_second_door_on_the_hypothesized_one():
    places = line_places(8, frontier_from=4)
    seen = node("d0", "door", 1.5, 1.0)
    hypothesized = node("h", "door", 5.5, 1.0, status="hypothesized")
    d = distribution(places, [Particle(0.5, [seen, hypothesized]), Particle(0.5, [seen])])
    model = Model(EXACT.names)
    _, decision = evaluate(model, d, SDC(landmark="door", ordinal=2))
    assert column(decision, model, "m1:ordinal:at", "p5") == pytest.approx(0.5)
    assert column(decision, model, "m2:ordinal:at", "p5") == pytest.approx(0.25)     # variance of {1, 0}
    assert column(decision, model, "m1:ordinal:deficit", "p5") == pytest.approx(0.25)  # {0, 1/2}
    assert column(decision, model, "ordinal:deficit_explore", "p5") == pytest.approx(0.25)   # p5 is a frontier
    assert column(decision, model, "ordinal:deficit_explore", "p2") == 0.0


def test_a_weight_on_the_ordinal_makes_the_policy_go_to_the_second_door():
    model = model_with(EXACT, m1__ordinal__at=-5.0, m1__step_length=0.1)
    for sdc, target in [(SDC(verb="go", landmark="door", ordinal=1, side="left"), "p1"),
                        (SDC(verb="go", landmark="door", ordinal=2, side="left"), "p3"),
                        (SDC(verb="go", landmark="door", ordinal=2), "p2"),
                        (SDC(verb="go", landmark="door", ordinal=3, side="left"), "p5")]:
        _, decision = evaluate(model, doors(), sdc)
        assert decision.candidates[decision.chosen].target == target, sdc
    plain = SDC(verb="go", landmark="door")
    _, decision = evaluate(model, doors(), plain)                 # no ordinal: the columns are zero
    assert not decision.features[:, model.n_fixed:model.n_fixed + 6].any()


# ------------------------------------------------------------------ side


def two_doors():
    return distribution(line_places(8), [Particle(1.0, [node("l", "door", 2, 1), node("r", "door", 4, -1)])])


def test_side_features_are_the_grounded_instances_side_of_the_path():
    model = Model(EXACT.names)
    _, decision = evaluate(model, two_doors(), SDC(landmark="door", side="right"))
    assert column(decision, model, "m1:side:signed", "p2") == pytest.approx(1.0)       # nearest: the left door
    assert column(decision, model, "m1:side:agreement", "p2") == pytest.approx(-1.0)
    assert column(decision, model, "m1:side:signed", "p4") == pytest.approx(-1.0)
    assert column(decision, model, "m1:side:agreement", "p4") == pytest.approx(1.0)
    # from the start, heading +x, the left door at (2, 1) bears atan(1/2) to the left
    stop = column(decision, model, "m1:side:signed", None, kind="stop")
    assert stop == pytest.approx(1 / math.sqrt(5))


def test_a_weight_on_side_agreement_makes_the_policy_take_the_door_on_the_commanded_side():
    model = model_with(EXACT, m1__side__agreement=-3.0, m1__end_distance=1.0)
    for side, target in (("left", "p2"), ("right", "p4")):
        _, decision = evaluate(model, two_doors(), SDC(verb="go", landmark="door", side=side))
        chosen = decision.candidates[decision.chosen]
        assert (chosen.target, chosen.landmark) == (target, "door"), side


# ------------------------------------------------------------------ distance


def branching_corridor():
    """p0..p6 along +x with side branches q2 (2, 1) and q4 (4, 1): p2 and p4 are intersections."""
    nodes = [PlaceNode(f"p{i}", float(i), 0.0) for i in range(7)] + [PlaceNode("q2", 2, 1), PlaceNode("q4", 4, 1)]
    edges = [(f"p{i}", f"p{i + 1}") for i in range(6)] + [("p2", "q2"), ("p4", "q4")]
    return distribution(Places("p0", nodes, edges), [Particle(1.0)])


@pytest.mark.parametrize("distance, target, expected", [
    # short, long, match, at_segment_end
    (Distance(3, "m"), "p2", (1 / 3, 0.0, math.exp(-1 / 1.5), 1.0)),
    (Distance(3, "m"), "p3", (0.0, 0.0, 1.0, 0.0)),
    (Distance(3, "m"), "p5", (0.0, 2 / 3, math.exp(-2 / 1.5), 0.0)),
    (Distance(2, "intersection"), "p4", (0.0, 0.0, 1.0, 1.0)),
    (Distance(2, "intersection"), "p3", (0.25, 0.0, math.exp(-1), 0.0)),   # past the first: 1.5 counted
    (Distance(1, "intersection"), "p3", (0.0, 0.5, math.exp(-1), 0.0)),    # past the first, not at it
    (Distance(1, "segment"), "p2", (0.0, 0.0, 1.0, 1.0)),
    (Distance(1, "segment"), "p3", (0.0, 0.0, 1.0, 0.0)),      # one segment done, partway down the next
    (Distance(2, "block"), "p4", (0.0, 0.0, 1.0, 1.0)),
    (Distance(2, "block"), "q2", (0.0, 0.0, 1.0, 1.0)),        # p2, then the turn into the branch's dead end
    (Distance(3, "place"), "p3", (0.0, 0.0, 1.0, 0.0)),
])
def test_distance_features_compare_the_path_with_the_commanded_amount(distance, target, expected):
    model = Model(EXACT.names)
    _, decision = evaluate(model, branching_corridor(), SDC(verb="go", distance=distance))
    got = [column(decision, model, f"distance:{n}", target, landmark=None)
           for n in ("short", "long", "match", "at_segment_end")]
    np.testing.assert_allclose(got, expected, atol=1e-12)


def test_a_distance_in_doors_counts_the_expected_doors_passed(similarity):
    model = Model(similarity.names)
    _, decision = evaluate(model, doors(), SDC(verb="go", distance=Distance(2, "door")), similarity=similarity)
    assert column(decision, model, "distance:match", "p3", landmark=None) == pytest.approx(math.exp(-1 / 0.5))
    assert column(decision, model, "distance:match", "p2", landmark=None) == pytest.approx(1.0)


def test_a_weight_on_the_distance_match_makes_the_policy_go_the_commanded_length():
    model = model_with(EXACT, distance__match=-2.0, m1__stop=1.0)
    for distance, target in ((Distance(3, "m"), "p3"), (Distance(5, "m"), "p5"), (Distance(1, "segment"), "p2"),
                             (Distance(2, "intersection"), "p4")):
        _, decision = evaluate(model, branching_corridor(), SDC(verb="go", distance=distance))
        chosen = decision.candidates[decision.chosen]
        assert chosen.target == target, distance


@pytest.mark.parametrize("sdc, following, expected", [
    (SDC(verb="turn left", ordinal=2, heading="left"), None, (2.0, "opening:left")),
    (SDC(verb="turn right", landmark="hallway", ordinal=1, heading="right"), None, (1.0, "opening:right")),
    (SDC(verb="go", landmark="corridor", ordinal=3, side="left"), None, (3.0, "opening:left")),
    (SDC(verb="go", landmark="intersection", ordinal=2), SDC(verb="turn left", heading="left"), (2.0, "intersection")),
    (SDC(verb="go", landmark="opening", ordinal=1), SDC(verb="turn right", heading="right"), (1.0, "opening:right")),
    (SDC(verb="go", landmark="opening", ordinal=1), None, (1.0, "intersection")),
    (SDC(verb="go", landmark="door", ordinal=2, side="left"), None, None),     # doors: counted on the map
    (SDC(verb="turn left", heading="left"), None, None),
    (SDC(verb="go", distance=Distance(5, "m"), ordinal=2, heading="left"), None, (5.0, "m")),
])
def test_an_ordinal_over_junctions_is_counted_like_a_distance(sdc, following, expected):
    assert counted(sdc, following) == expected


@pytest.mark.parametrize("target, expected", [
    # short, long, match: p2 and p4 have a corridor on the left of a robot going +x
    ("p1", (0.75, 0.0, math.exp(-3))), ("p2", (0.5, 0.0, math.exp(-2))), ("p3", (0.25, 0.0, math.exp(-1))),
    ("p4", (0.0, 0.0, 1.0)), ("p5", (0.0, 0.25, math.exp(-1))),
])
def test_the_second_left_counts_the_openings_on_the_left(target, expected):
    model = Model(EXACT.names)
    _, decision = evaluate(model, branching_corridor(), SDC(verb="turn left", ordinal=2, heading="left"))
    got = [column(decision, model, f"distance:{n}", target, landmark=None) for n in ("short", "long", "match")]
    np.testing.assert_allclose(got, expected, atol=1e-12)


def test_no_opening_on_the_right_is_counted_where_the_corridors_leave_on_the_left():
    model = Model(EXACT.names)
    _, decision = evaluate(model, branching_corridor(), SDC(verb="turn right", ordinal=1, heading="right"))
    for target in ("p2", "p4", "p6"):
        assert column(decision, model, "distance:short", target, landmark=None) == pytest.approx(0.5)


def test_a_weight_on_the_count_match_stops_at_the_commanded_opening():
    model = model_with(EXACT, distance__match=-2.0, m1__stop=1.0)
    for sdcs, target in (([SDC(verb="turn left", ordinal=1, heading="left")], "p2"),
                         ([SDC(verb="turn left", ordinal=2, heading="left")], "p4"),
                         ([SDC(verb="go", landmark="opening", ordinal=2), SDC(verb="turn left", heading="left")], "p4")):
        _, decision = evaluate(model, branching_corridor(), sdcs[0], sdcs=sdcs)
        assert decision.candidates[decision.chosen].target == target, sdcs


def test_extent_features_say_where_the_hall_ends_and_where_the_next_clause_can_turn():
    model = Model(EXACT.names)
    sdcs = [SDC(verb="go", relation="down", landmark="hall"), SDC(verb="turn left", heading="left")]
    _, decision = evaluate(model, branching_corridor(), sdcs[0], sdcs=sdcs)
    no_way_on = {t: column(decision, model, "extent:no_way_on", t, landmark=None) for t in ("p3", "p6", "q2")}
    assert no_way_on == {"p3": 0.0, "p6": 1.0, "q2": 1.0}         # q2: the branch's dead end, reached going +y
    turns = {t: column(decision, model, "extent:next_turn_opening", t, landmark=None) for t in ("p2", "p3", "p4")}
    assert turns == {"p2": 1.0, "p3": 0.0, "p4": 1.0}
    right = [SDC(verb="go", relation="down", landmark="hall"), SDC(verb="turn right", heading="right")]
    _, decision = evaluate(model, branching_corridor(), right[0], sdcs=right)
    assert not decision.features[:, model.layout.index("extent:next_turn_opening")].any()
    _, last = evaluate(model, branching_corridor(), sdcs[1], index=1, sdcs=sdcs)    # no clause after the last
    assert not last.features[:, model.layout.index("extent:next_turn_opening")].any()


def test_a_weight_on_the_next_turn_stops_a_hall_clause_where_the_turn_is():
    model = model_with(EXACT, extent__next_turn_opening=-2.0, m1__length=0.1)
    sdcs = [SDC(verb="go", relation="down", landmark="hall"), SDC(verb="turn left", heading="left")]
    _, decision = evaluate(model, branching_corridor(), sdcs[0], sdcs=sdcs)
    assert decision.candidates[decision.chosen].target == "p2"


# ------------------------------------------------------------------ constraints


def kitchen_corridor():
    """p0..p6 along +x; the kitchen's polygon holds p4; stairs stand beside p2."""
    kitchen = MapNode("k", "region", "kitchen", "observed", (4.0, 0.0), ((0.1, 0.0), (0.0, 0.1)),
                      extent=[(3.5, -1.0), (4.5, -1.0), (4.5, 1.0), (3.5, 1.0)])
    return distribution(line_places(7), [Particle(1.0, [kitchen, node("s", "stairs", 2, 2)])])


def test_inside_is_even_odd_over_the_polygon():
    square = np.array([(0, 0), (2, 0), (2, 2), (0, 2)], float)
    np.testing.assert_array_equal(inside(np.array([[1, 1], [3, 1], [1, -0.1]], float), square), [True, False, False])


def test_constraint_features_say_what_the_path_enters_and_comes_near(similarity):
    model = Model(similarity.names)
    sdc = SDC(verb="go", constraints=[PathConstraint("into", "kitchen", None, True),
                                      PathConstraint("near", "stairs", None, True)])
    _, decision = evaluate(model, kitchen_corridor(), sdc, similarity=similarity)
    enters = {t: column(decision, model, "m1:avoid:enters", t, landmark=None) for t in ("p3", "p4", "p6")}
    assert enters == {"p3": 0.0, "p4": 1.0, "p6": 1.0}
    # near: the stairs are 2 m from the path (within pass_radius 3 m) once it reaches x = 2
    assert column(decision, model, "m1:avoid:near", "p1", landmark=None) == pytest.approx(1.0)   # 2.24 m
    assert column(decision, model, "m1:avoid:near", "p4", landmark=None) == pytest.approx(2.0)   # stairs + kitchen
    visit = SDC(verb="go", constraints=[PathConstraint("through", "kitchen")])
    _, decision = evaluate(model, kitchen_corridor(), visit, similarity=similarity)
    assert column(decision, model, "m1:visit:enters", "p5", landmark=None) == 1.0
    assert column(decision, model, "m1:avoid:enters", "p5", landmark=None) == 0.0


def test_a_weight_on_avoidance_keeps_the_path_out_of_the_kitchen(similarity):
    model = model_with(similarity, m1__length=-1.0, m1__avoid__enters=5.0)
    free = SDC(verb="go")
    _, decision = evaluate(model, kitchen_corridor(), free, similarity=similarity)
    assert decision.candidates[decision.chosen].target == "p6"                # the longest path
    avoid = SDC(verb="go", constraints=[PathConstraint("into", "kitchen", None, True)])
    _, decision = evaluate(model, kitchen_corridor(), avoid, similarity=similarity)
    assert decision.candidates[decision.chosen].target == "p3"                # the longest that stays out


def test_staying_left_of_a_landmark_wants_it_on_the_paths_right(similarity):
    model = Model(similarity.names)
    for y, agreement in ((-1.5, 1.0), (1.5, -1.0)):
        d = distribution(line_places(7), [Particle(1.0, [node("b", "building", 3, y)])])
        for negated, sign in ((False, 1.0), (True, -1.0)):
            sdc = SDC(verb="go", constraints=[PathConstraint("left of", "building", "left", negated)])
            _, decision = evaluate(model, d, sdc, similarity=similarity)
            assert column(decision, model, "m1:keep_side:agreement", "p5", landmark=None) == pytest.approx(
                sign * agreement)


# ------------------------------------------------------------------ heading


def plus_places(visited="c"):
    """A crossing at c (0, 0) with arms n, s, e, w 1 m away and e2 (2, 0)."""
    nodes = [PlaceNode("c", 0, 0), PlaceNode("n", 0, 1), PlaceNode("s", 0, -1), PlaceNode("e", 1, 0),
             PlaceNode("w", -1, 0), PlaceNode("e2", 2, 0)]
    return Places(visited, nodes, [("c", "n"), ("c", "s"), ("c", "e"), ("c", "w"), ("e", "e2")])


def stop_liking_model(similarity):
    return model_with(similarity, m1__stop=-1.0)


@pytest.mark.parametrize("heading, theta, expected", [
    ("left", 0.3, 0.3 + math.pi / 2), ("right", 0.3, 0.3 - math.pi / 2), ("back", 3.0, 3.0 - math.pi),
    ("ahead", -1.0, -1.0), ("left", 3.0, 3.0 + math.pi / 2 - 2 * math.pi)])
def test_turn_alone_is_a_stop_that_turns_in_place(heading, theta, expected):
    model = stop_liking_model(EXACT)
    d = distribution(plus_places(), [Particle(1.0)], theta=theta)
    _, decision = evaluate(model, d, SDC(verb="turn", heading=heading))
    action = decision.action("c1", 0)
    assert action.kind == "stop" and wrap(action.final_heading - expected) == pytest.approx(0.0, abs=1e-12)
    assert abs(action.final_heading) <= math.pi
    assert column(decision, model, "heading:stop_turns", None, landmark=None, kind="stop") == 1.0


def test_a_clause_without_a_heading_keeps_the_heading():
    model = stop_liking_model(EXACT)
    _, decision = evaluate(model, distribution(plus_places(), [Particle(1.0)]), SDC(verb="go"))
    assert decision.action("c1", 0).final_heading is None
    assert not decision.features[:, model.layout.index("heading:stop_turns")].any()


def test_the_next_clause_starts_from_the_turned_heading():
    model = stop_liking_model(EXACT)
    d = distribution(plus_places(), [Particle(1.0)], theta=0.0)
    sdcs = [SDC(verb="turn", heading="left"), SDC(verb="go", relation="straight")]
    policy = Policy(model, similarity=EXACT)
    turn = policy.evaluate(sdcs, 0, d)
    assert turn.action("c1", 0).final_heading == pytest.approx(math.pi / 2)
    go = policy.evaluate(sdcs, 1, d)
    assert go.start.heading == pytest.approx(math.pi / 2)
    north = next(i for i, c in enumerate(go.candidates) if c.target == "n" and c.landmark is None)
    assert go.features[north, model.layout.index("m1:net_turn")] == pytest.approx(0.0)      # straight on
    fresh = Policy(model, similarity=EXACT).evaluate([SDC(verb="go")], 0, d)                # no turn before
    assert fresh.features[north, model.layout.index("m1:net_turn")] == pytest.approx(0.5)   # a left turn
    # a substituted action (DAgger's expert) decides: a move instead of the stop turns nothing
    policy.reset()
    turn = policy.evaluate(sdcs, 0, d)
    turn.chosen = next(i for i, c in enumerate(turn.candidates) if c.target == "e")
    assert policy.evaluate(sdcs, 1, d).start.heading == pytest.approx(0.0)


def test_turn_in_place_is_relative_to_the_turned_heading_until_the_robot_moves():
    model = stop_liking_model(EXACT)
    d = distribution(plus_places(), [Particle(1.0)], theta=0.0)
    sdcs = [SDC(verb="turn", heading="left"), SDC(verb="turn", heading="left")]
    policy = Policy(model, similarity=EXACT)
    policy.evaluate(sdcs, 0, d)
    assert abs(policy.evaluate(sdcs, 1, d).action("c1", 1).final_heading) == pytest.approx(math.pi)   # back
    moved = distribution(plus_places("n"), [Particle(1.0)], theta=math.pi / 2)
    moved.observation_seq = 3                                  # it moved north: its heading is the move's
    assert abs(policy.evaluate(sdcs, 1, moved).action("c1", 1).final_heading) == pytest.approx(math.pi)


def test_heading_path_agreement_is_the_moves_net_turn_against_the_commanded_turn():
    model = Model(EXACT.names)
    _, decision = evaluate(model, distribution(plus_places(), [Particle(1.0)]), SDC(verb="turn", heading="left"))
    assert column(decision, model, "heading:path_agreement", "n", landmark=None) == pytest.approx(1.0)
    assert column(decision, model, "heading:path_agreement", "s", landmark=None) == pytest.approx(-1.0)
    assert column(decision, model, "heading:path_agreement", "e", landmark=None) == pytest.approx(0.0, abs=1e-12)


def test_a_clause_that_only_turns_turns_in_place_whatever_the_weights():
    moving = model_with(EXACT, **{"m1:forward": -1.0, "m1:stop": 10.0})
    d = distribution(plus_places(), [Particle(1.0)], theta=0.0)
    _, decision = evaluate(moving, d, SDC(verb="turn left", heading="left"))
    action = decision.action("c1", 0)
    assert action.kind == "stop" and action.final_heading == pytest.approx(math.pi / 2)
    for counting in (SDC(verb="turn left", heading="left", ordinal=1),              # "take the first left"
                     SDC(verb="turn left", heading="left", distance=Distance(1.0, "block"))):
        _, decision = evaluate(moving, d, counting)
        assert decision.action("c1", 0).kind != "stop"


def test_facing_a_landmark_or_a_bare_turn_is_a_stop_whatever_the_weights():
    moving = model_with(EXACT, **{"m1:forward": -1.0, "m1:stop": 10.0})
    d = distribution(plus_places(), [Particle(1.0, [node("a", "easel", 0, 2)])], theta=0.0)
    for sdc in (SDC(verb="face", landmark="easel"), SDC(verb="turn", relation="towards", landmark="easel"),
                SDC(verb="turn")):
        _, decision = evaluate(moving, d, sdc)
        action = decision.action("c1", 0)
        assert action.kind == "stop", sdc
        if sdc.landmark is not None and action.landmark == "easel":
            assert action.final_heading == pytest.approx(math.pi / 2)
    for moves in (SDC(verb="go", relation="towards", landmark="easel"), SDC(verb="turn", relation="at", landmark="easel"),
                  SDC(verb="face", landmark="easel", ordinal=2)):
        _, decision = evaluate(moving, d, moves)
        assert decision.action("c1", 0).kind != "stop", moves


def test_turning_towards_a_landmark_faces_it():
    model = stop_liking_model(EXACT)
    d = distribution(plus_places(), [Particle(1.0, [node("a", "easel", 0, 2)])])
    _, decision = evaluate(model, d, SDC(verb="turn", relation="towards", landmark="easel"))
    headings = {c.landmark: h for c, h in zip(decision.candidates, decision.final_headings) if c.kind == "stop"}
    assert headings["easel"] == pytest.approx(math.pi / 2)


def test_facing_a_landmark_turns_the_stop_toward_it():
    model = stop_liking_model(EXACT)
    d = distribution(plus_places(), [Particle(0.5, [node("a", "easel", 0, 2)]),
                                     Particle(0.5, [node("a", "easel", 0, 3)])])
    _, decision = evaluate(model, d, SDC(verb="face", landmark="easel"))
    headings = {c.landmark: h for c, h in zip(decision.candidates, decision.final_headings) if c.kind == "stop"}
    assert headings["easel"] == pytest.approx(math.pi / 2) and headings[None] is None


# ------------------------------------------------------------------ words


@pytest.mark.parametrize("phrase, label, expected", [
    ("the blue-tiled hall", "blue tile floor", 2 / 3), ("the blue-tiled hall", "red brick floor", 0.0),
    ("the hallway with the brick floor", "red brick floor", 2 / 3), ("the grassy hall", "grass floor", 0.5),
    ("the grassy hall", "blue tile floor", 0.0), ("door", "door", 1.0)])
def test_word_overlap_matches_modifiers_by_their_roots(phrase, label, expected):
    assert word_overlap(phrase, label) == pytest.approx(expected)


def test_a_weight_on_word_overlap_grounds_the_blue_tiled_hall_in_the_blue_tile_floor(similarity):
    regions = [MapNode("b", "region", "blue tile floor", "observed", (2.0, 0.0), ((0.1, 0), (0, 0.1))),
               MapNode("r", "region", "red brick floor", "observed", (5.0, 0.0), ((0.1, 0), (0, 0.1)))]
    d = distribution(line_places(7), [Particle(1.0, regions)])
    sdc = SDC(verb="go", relation="to", landmark="the blue-tiled hall")
    base = similarity(sdc.landmark, "blue tile floor") - similarity(sdc.landmark, "red brick floor")
    assert np.count_nonzero(base) <= 2              # the language similarity barely tells the floors apart
    model = model_with(similarity, **{"m1:closeness*sim_words:landmark": -2.0})
    _, decision = evaluate(model, d, sdc, similarity=similarity)
    chosen = decision.candidates[decision.chosen]
    assert (chosen.target, chosen.landmark) == ("p2", "blue tile floor")


# ------------------------------------------------------------------ the model file


def test_the_shipped_model_loads_with_zero_weight_on_the_clause_columns(similarity):
    stored = json.loads(DEFAULT_MODEL.read_text(encoding="utf-8"))["feature_layout"]
    model = Model.load(DEFAULT_MODEL, similarity.names)
    assert model.layout[:model.n_fixed] == stored
    assert model.layout[model.n_fixed:] == clause_layout(model.moments)
    assert not model.weights[:, model.n_fixed:].any()
    # its costs are the product over the stored columns alone, whatever the clause columns hold
    F = np.random.default_rng(0).normal(size=(5, len(model.layout)))
    blocks = [0]
    expected = (F[:, :model.n_fixed] * model.mask[:model.n_fixed]) @ model.effective(blocks)[:model.n_fixed]
    np.testing.assert_array_equal(model.costs(F, blocks), expected)


def test_a_model_with_clause_weights_round_trips_and_costs_them(tmp_path, similarity):
    model = model_with(similarity, m1__ordinal__at=-5.0)
    model.save(tmp_path / "m.json")
    back = Model.load(tmp_path / "m.json", similarity.names)
    np.testing.assert_array_equal(back.weights, model.weights)
    F = np.zeros((1, len(model.layout)))
    F[0, model.layout.index("m1:ordinal:at")] = 1.0
    assert back.costs(F, [0])[0] == -5.0


def test_a_model_file_with_part_of_the_clause_columns_is_refused(tmp_path):
    partial = edited_default_model(tmp_path / "partial.json", extra=clause_layout(2)[:3])
    with pytest.raises(ModelError, match="feature layout"):
        Model.load(partial)


def test_ablating_the_clauses_masks_exactly_their_columns(similarity):
    model = Model(similarity.names, ablate=["clauses"])
    assert [n for n, m in zip(model.layout, model.mask) if m == 0] == clause_layout(2)
