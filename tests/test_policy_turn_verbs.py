"""A clause whose verb turns ("turn right onto the grass carpet") turns as "turn right" does (policy/turning.py)."""

import math

import numpy as np

from bridge.messages import SDC, MapDistribution, Particle, PlaceNode, Places, RobotEstimate
from policy import Policy
from policy.actions import PlaceGraph
from policy.distance import counted, goes_along
from policy.turning import named_heading, turned

ONTO = SDC(verb="turn right", relation="to", landmark="grass carpet")


def test_the_verb_names_the_turn_when_the_parse_gives_no_heading():
    assert named_heading(ONTO) == "right"
    assert named_heading(SDC(verb="turn around", relation="to", landmark="lamp")) == "back"
    assert named_heading(SDC(verb="go", relation="to", landmark="lamp")) is None
    assert named_heading(SDC(verb="turn left", heading="right")) == "right"       # a parsed heading wins
    assert math.isclose(turned(0.0, ONTO), -math.pi / 2)
    assert turned(0.0, SDC(verb="go", relation="down", landmark="hall")) is None


def test_a_counted_turn_into_a_hall_counts_openings_on_its_side_and_is_not_along():
    assert counted(SDC(verb="turn right", relation="to", landmark="hall", ordinal=2)) == (2.0, "opening:right")
    assert not goes_along(ONTO)                                   # it turns into the carpeted hall


def test_a_turn_after_going_a_place_too_far_and_back_turns_from_the_way_the_route_goes():
    """a - b - c east, the robot went a → c and came back to b (facing west): the route arrives at
    b heading east, so a right turn there faces south, not north."""
    xy = {"a": (0.0, 0.0), "b": (1.0, 0.0), "c": (2.0, 0.0), "s": (1.0, -1.0)}
    edges = [("a", "b"), ("b", "c"), ("b", "s")]

    def at(place, theta, seq):
        return MapDistribution(seq=seq, observation_seq=seq, stamp=0.0, ess=1.0,
                               robot=RobotEstimate(*xy[place], theta),
                               places=Places(visited=place, nodes=[PlaceNode(n, *p, frontier=False) for n, p in xy.items()],
                                             edges=edges), particles=[Particle(1.0, [])], command_id="back")

    policy = Policy()
    sdcs = [SDC(verb="go", relation="down", landmark="hall"), SDC(verb="turn right", heading="right")]
    policy.evaluate(sdcs, 0, at("a", 0.0, 0))                  # the clause starts at a facing east
    back = at("b", np.pi, 2)                                     # ... went on to c and came back west
    assert math.isclose(policy.heading_now(back, 0, PlaceGraph(back.places)), 0.0, abs_tol=1e-9)
    assert math.isclose(turned(policy.heading_now(back, 0, PlaceGraph(back.places)), sdcs[1]), -math.pi / 2)
