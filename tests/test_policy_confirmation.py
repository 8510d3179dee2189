"""One more look before a stop at a landmark the map is not sure exists (policy/confirmation.py):
how much of the belief holds a seen object, when a stop looks first, when it is no arrival, and
the look on the wire; with a perfect detector (every object in every particle) nothing changes."""

import math

import numpy as np
import pytest

from bridge.messages import MapDistribution, MapNode, Particle, Places, RobotEstimate
from policy.actions import Candidate
from policy.confirmation import Looks, sightings
from policy.decision import Decision
from policy.features import SdcStart

CONFIG = {"existence": 0.98, "least": 0.5, "max_looks": 2, "same_object_m": 1.0, "look_within_m": 0.0}
COV = ((0.01, 0.0), (0.0, 0.01))
STOP = Candidate("stop", None, (), "hydrant")


def hydrant(node_id, x, y, status="observed"):
    return MapNode(node_id, "object", "hydrant", status, (x, y), COV)


def belief(holding, seq=3, command="c"):
    """Four particles of weight 1/4; the first `holding` see a hydrant near (1, 0) (a little apart,
    as particles' estimates are), the rest hold only a hypothesis far away."""
    particles = [Particle(0.25, [hydrant(f"L{i}", 1.0 + 0.05 * i, 0.0) if i < holding else
                                 hydrant(f"H{i}", 8.0, 8.0, "hypothesized")]) for i in range(4)]
    return MapDistribution(seq=seq, observation_seq=seq, stamp=0.0, ess=4.0, robot=RobotEstimate(0.0, 0.0, 0.0),
                           places=Places(visited="p0"), particles=particles, command_id=command)


def test_sightings_count_each_particle_once_and_merge_nearby_nodes():
    d = belief(3)
    d.particles[0].nodes.append(hydrant("L9", 1.3, 0.0))             # a second node of the same object
    (seen,) = sightings(d, "hydrant", 1.0)
    assert seen.mass == pytest.approx(0.75) and seen.particles == {0, 1, 2}
    assert seen.at[0] == pytest.approx((1.0 + 1.05 + 1.1) / 3)         # the particles' places, weighted
    assert [s.mass for s in sightings(d, "hydrant", 0.01)] == pytest.approx([0.25, 0.25, 0.25, 0.25])
    assert sightings(d, "cone", 1.0) == []
    d.particles = [Particle(0.0, p.nodes) for p in d.particles]
    with pytest.raises(ValueError, match="sum to 0"):
        sightings(d, "hydrant", 1.0)


def test_an_uncertain_landmark_is_looked_at_then_the_stop_is_taken_or_refused():
    looks = Looks(CONFIG, reach=1.5)
    first = looks.review(STOP, belief(3), 0)
    assert first.heading == pytest.approx(0.0) and not first.refused    # turn to it: straight ahead
    assert looks.review(STOP, belief(3, seq=4), 0).heading is not None
    assert looks.after_look(belief(3, seq=5)) and not looks.after_look(belief(3, seq=6))
    done = looks.review(STOP, belief(3, seq=5), 0)                      # two looks made here: stop on it
    assert done.heading is None and not done.refused
    assert looks.review(STOP, belief(1, seq=6), 0).refused              # a quarter of the belief: not there
    assert looks.review(STOP, belief(1, seq=6), 1).heading is not None  # the next clause looks afresh
    looks.reset()
    assert looks.review(STOP, belief(3), 0).heading is not None


def test_a_confirmed_or_unseen_landmark_and_moves_are_left_alone():
    looks = Looks(CONFIG, reach=1.5)
    assert looks.review(STOP, belief(4), 0).heading is None            # in every particle: a perfect detector's
    far = Looks(CONFIG, reach=0.5)
    assert far.review(STOP, belief(3), 0).heading is None              # not at it: nothing here to confirm
    assert looks.review(Candidate("stop", None, (), None), belief(3), 0).heading is None
    assert looks.review(Candidate("explore", "p1", ("p0", "p1"), "hydrant"), belief(3), 0).heading is None
    assert looks.review(STOP, belief(0), 0).heading is None            # only hypothesized


def test_an_uncertain_landmark_beyond_reach_but_within_the_look_distance_is_looked_at():
    """The hydrant 1 m off: beyond a 0.5 m reach, but a stop may take it for its landmark within 3 m."""
    assert Looks({**CONFIG, "look_within_m": 3.0}, reach=0.5).review(STOP, belief(3), 0).heading == pytest.approx(0.0)
    assert Looks({**CONFIG, "look_within_m": 0.9}, reach=0.5).review(STOP, belief(3), 0).heading is None


def test_bad_confirmation_config_is_refused():
    for bad in ({**CONFIG, "least": 0.99}, {**CONFIG, "max_looks": -1}, {**CONFIG, "same_object_m": 0.0},
                {**CONFIG, "look_within_m": -1.0}):
        with pytest.raises(ValueError, match="confirmation"):
            Looks(bad, reach=1.5)


def test_a_look_goes_on_the_wire_as_a_move_to_where_the_robot_stands():
    candidates = [STOP, Candidate("explore", "p1", ("p0", "p1"), "hydrant")]
    decision = Decision(candidates, np.zeros((2, 1)), [], np.array([0.5, 1.0]), 0, SdcStart("p0", 0.0),
                        look=(0, "p0", math.pi / 2))
    action = decision.action("c", 0)
    assert (action.kind, action.target, action.path, action.final_heading) == ("backtrack", "p0", ["p0"], math.pi / 2)
    assert action.landmark == "hydrant" and action.cost == 0.5
    decision.chosen = 1                                                 # another action executed instead: no look
    assert decision.action("c", 0).target == "p1"
    assert Decision(candidates, np.zeros((2, 1)), [], np.array([0.5, 1.0]), 0, SdcStart("p0", 0.0)
                    ).action("c", 0).kind == "stop"
