"""The shipped default model on hand-made belief states for "go to the hydrant behind the cone".

It explores toward hypothesized hydrants, stops at an observed hydrant whose cone is
observed, and does not stop at an observed hydrant whose cone is only hypothesized (§7.3).
"""

import pytest

from bridge.messages import MapDistribution, MapNode, Particle, PlaceNode, Places, RobotEstimate
from policy import Policy

@pytest.fixture(scope="module")
def policy():
    return Policy()          # the shipped default model, real WordNet similarity


@pytest.fixture(scope="module")
def sdcs():
    import language
    return language.read("go to the hydrant behind the cone", "b1").sdcs


def room(robot, seen=3):
    """A 12 × 7 room of 1 m places; the robot has driven along y = 0 up to `robot` and knows
    the places up to `seen` m ahead of it."""
    rx, ry = robot
    known = [(x, y) for x in range(0, min(12, rx + seen + 1)) for y in range(-3, 4)]
    nodes = [PlaceNode(f"g{x}_{y}", float(x), float(y), frontier=not (y == 0 and x <= rx)) for x, y in known]
    edges = [(f"g{x}_{y}", f"g{x + dx}_{y + dy}") for x, y in known for dx, dy in ((1, 0), (0, 1))
             if (x + dx, y + dy) in known]
    return Places(visited=f"g{rx}_{ry}", nodes=nodes, edges=edges)


def obj(id, label, x, y, status, var=0.05):
    return MapNode(id, "object", label, status, (x, y), ((var, 0.0), (0.0, var)))


def belief(robot, particles):
    places = room(robot)
    return MapDistribution(seq=1, observation_seq=1, stamp=0.0, ess=float(len(particles)),
                           robot=RobotEstimate(float(robot[0]), float(robot[1]), 0.0), places=places,
                           particles=particles, command_id="b1")


def test_explores_toward_hypothesized_hydrants(policy, sdcs):
    parts = [Particle(0.5, [obj("h", "hydrant", 10.0, 1.0, "hypothesized", 1.0),
                            obj("c", "cone", 9.0, 1.0, "hypothesized", 1.0)], [("h", "c", "behind")]),
             Particle(0.5, [obj("h", "hydrant", 10.5, -1.0, "hypothesized", 1.0),
                            obj("c", "cone", 9.5, -1.0, "hypothesized", 1.0)], [("h", "c", "behind")])]
    policy.reset()
    action = policy.decide(sdcs, 0, belief((0, 0), parts))
    assert action.kind == "explore"
    x = int(action.target[1:].split("_")[0])
    assert x >= 2, f"explored away from the hypothesized hydrants: {action}"


def test_stops_at_the_observed_hydrant_behind_the_observed_cone(policy, sdcs):
    parts = [Particle(1.0, [obj("h", "hydrant", 6.3, 0.2, "observed"), obj("c", "cone", 5.0, 0.4, "observed")],
                      [("h", "c", "behind")])]
    policy.reset()
    d = belief((0, 0), parts)
    policy.sdc_start(d, 0)                          # the SDC began at the start place
    d_here = belief((6, 0), parts)
    action = policy.decide(sdcs, 0, d_here)
    assert (action.kind, action.landmark) == ("stop", "hydrant")


def test_does_not_stop_at_a_hydrant_whose_cone_is_only_hypothesized(policy, sdcs):
    parts = [Particle(1.0, [obj("h", "hydrant", 6.3, 0.2, "observed"), obj("c", "cone", 5.0, 0.4, "hypothesized", 1.0)],
                      [("h", "c", "behind")])]
    policy.reset()
    policy.sdc_start(belief((0, 0), parts), 0)
    action = policy.decide(sdcs, 0, belief((6, 0), parts))
    assert action.kind != "stop"


@pytest.mark.parametrize("run_seed", [1, 2])
def test_follows_a_two_hydrant_world_to_the_hydrant_behind_the_cone(policy, run_seed):
    """Thesis §7.3's failure, on a fixed seeded 2H1C world at 3 m: the other hydrant is seen first
    beside the cone (the old model stopped there); the policy must go on to the one behind it."""
    import math

    from bridge.sim.worlds import hydrant_cone
    from policy.runs.episode import run_episode
    from policy.runs.record import goal_error, reached, score_against

    world = hydrant_cone.generate("2H1C", seed=0, sensor_range=3.0, relation="behind")
    result = score_against(run_episode(world, "go to the hydrant behind the cone", policy, seed=run_seed), world)
    other = next(o for o in world.objects if o.label == "hydrant" and o.id != world.goal.object)
    assert result.end_event == "arrived" and reached(result), (result.end_pose, goal_error(result))
    assert math.dist(result.end_pose[:2], (other.x, other.y)) > 1.5
