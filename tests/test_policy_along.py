"""Clauses that go along the corridor ahead (policy/distance.py `goes_along`, `along_corridor`)."""

import numpy as np
import pytest

from bridge.messages import SDC, Distance, MapDistribution, Particle, PlaceNode, Places, RobotEstimate
from policy import Policy
from policy.distance import along_corridor, counted, goes_along
from policy.features import Similarity
from policy.geometry import PathTree
from policy.model import Model

# a - b - c - e, with d north of the junction c, and the hall turning south at the corner e to f
XY = {"a": (0.0, 0.0), "b": (1.0, 0.0), "c": (2.0, 0.0), "d": (2.0, 1.0), "e": (3.0, 0.0), "f": (3.0, -1.0)}
EDGES = [("a", "b"), ("b", "c"), ("c", "d"), ("c", "e"), ("e", "f")]
NAMES = list(XY)


def tree(heading: float) -> PathTree:
    parent = {"a": -1, "b": "a", "c": "b", "d": "c", "e": "c", "f": "e"}
    return PathTree(np.array([XY[n] for n in NAMES]), np.array([-1 if parent[n] == -1 else NAMES.index(parent[n])
                                                                 for n in NAMES]), 0, heading)


DEGREE = np.array([sum(n in e for e in EDGES) for n in NAMES])


def test_the_corridor_ahead_goes_on_at_junctions_and_round_corners():
    ahead = dict(zip(NAMES, along_corridor(tree(0.0), DEGREE)))
    assert ahead == {"a": False, "b": True, "c": True, "d": False, "e": True, "f": True}
    assert not along_corridor(tree(np.pi), DEGREE).any()          # facing the other way nothing is ahead


def test_which_clauses_go_along():
    assert goes_along(SDC(verb="go", relation="down", landmark="brick hall"))
    assert goes_along(SDC(verb="go", relation="past", landmark="lamp"))
    assert goes_along(SDC(verb="turn left", ordinal=2, heading="left"))                  # "the second left"
    assert goes_along(SDC(verb="go straight", distance=Distance(2.0, "block")))
    assert not goes_along(SDC(verb="turn left", heading="left"))                         # turns in place
    assert not goes_along(SDC(verb="go", relation="to", landmark="lamp"))                # may lie anywhere
    assert not goes_along(SDC(verb="turn right", relation="to", landmark="grass carpet"))


def belief(robot: str, seq: int) -> MapDistribution:
    nodes = [PlaceNode(n, x, y, frontier=False) for n, (x, y) in XY.items()]
    return MapDistribution(seq=seq, observation_seq=seq, stamp=0.0, ess=1.0,
                           robot=RobotEstimate(*XY[robot], 0.0), places=Places(visited=robot, nodes=nodes, edges=EDGES),
                           particles=[Particle(1.0, [])], command_id="along")


@pytest.fixture(scope="module")
def lefty():
    """A model that likes ends to the left of the clause's start and never stops."""
    similarity = Similarity()
    model = Model(similarity.names, moments=2)
    model.weights[0, model.layout.index("m1:left")] = -1.0
    model.weights[0, model.layout.index("m1:stop")] = 10.0
    return Policy(model, similarity=similarity)


def test_down_the_hall_in_a_route_direction_does_not_turn_into_a_side_hall(lefty):
    down = SDC(verb="go", relation="down", landmark="hall")
    lefty.reset()
    assert lefty.decide([down], 0, belief("a", 0)).target == "d"            # alone: the learned costs decide
    lefty.reset()
    route = [down, SDC(verb="turn left", heading="left")]
    assert lefty.decide(route, 0, belief("a", 0)).target in {"b", "c", "e", "f"}
    lefty.reset()
    to = [SDC(verb="go", relation="to", landmark="lamp"), SDC(verb="turn left", heading="left")]
    assert lefty.decide(to, 0, belief("a", 0)).target == "d"               # "to" names no way to go


def test_the_intersection_with_no_count_is_the_first_one_ahead():
    to = SDC(verb="go straight", relation="to", landmark="intersection")
    assert counted(to) == (1.0, "intersection") and goes_along(to)
    assert counted(SDC(verb="go", relation="to", landmark="intersection", nav_relation="with",
                       nav_landmark="mountain picture")) is None           # which one, the picture says
    assert counted(SDC(verb="go", relation="through", landmark="intersection")) is None
    assert counted(SDC(verb="go", relation="to", landmark="corner")) is None
