"""Later utterances folded into the same distribution: an addition joins the command's annotations,
a correction takes mass off what the robot heads to in every particle (thesis §9.3)."""

import math

import pytest

from bridge.messages import OTHER_THAN, Annotations, Entity, PlaceNode, Places, Reject, Relation
from bridge.schema import WireError
from mapper import Mapper
from mapper.corrections import nearest_instance, reject_in
from mapper.scripted import ScriptedRobot
from policy.actions import landmark_labels
from policy.features import LandmarkNodes

# two hydrants in view, one straight ahead-left, one ahead-right behind a cone
OBJECTS = [("hydrant", 4.0, 2.0), ("hydrant", 4.0, -2.0), ("cone", 2.5, -1.25)]
PLACES = Places(visited="p0", nodes=[PlaceNode("p0", 0.0, 0.0), PlaceNode("left", 3.5, 2.0),
                                     PlaceNode("right", 3.5, -2.0)],
                edges=[("p0", "left"), ("p0", "right")])
COMMAND = Annotations(command_id="c1", entities=[Entity("e0", "hydrant")], relations=[Relation("to", "e0", None)])


def two_hydrants(particles=30, seed=0, **config) -> Mapper:
    mapper = Mapper({"particles": particles, **config}, seed=seed)
    obs = ScriptedRobot(OBJECTS, sensor_range=8.0).move((0.0, 0.0, 0.0))
    obs.places = PLACES
    mapper.fold_observation(obs)
    mapper.fold_annotations(COMMAND)
    return mapper


def observed_hydrant_at(particle, x, y):
    return next(n.id for n in particle.nodes.values() if n.label == "hydrant" and n.key is not None
                and math.hypot(*(particle.track.point(n.key) - (x, y))) < 0.5)


def grounding_share(distribution, x, y) -> float:
    """The weight of particles in which the policy may ground "hydrant" on the observed node near (x, y)."""
    labels = landmark_labels(distribution)
    nodes = LandmarkNodes(distribution, labels)
    weights = [p.weight for p in distribution.particles]
    group = nodes.group_of[:, labels.index("hydrant")]
    near = [any(u >= 0 and nodes.observed[u] and math.hypot(*(nodes.xy[u] - (x, y))) < 0.5 for u in nodes.groups[g])
            for g in group]
    return sum(w for w, ok in zip(weights, near) if ok)


def test_a_correction_rejects_the_target_in_every_particle_and_the_policy_no_longer_grounds_it():
    mapper = two_hydrants()
    assert grounding_share(mapper.distribution(), 4.0, 2.0) == pytest.approx(1.0)
    mapper.fold_annotations(Annotations(command_id="c1", seq=1, reject=Reject("hydrant", "left")))
    d = mapper.distribution()
    assert d.command_id == "c1" and d.annotation_seq == 1
    for particle in mapper.particles:
        target = observed_hydrant_at(particle, 4.0, 2.0)
        assert any(e[1] == target and e[2] == OTHER_THAN for e in particle.edges)
        assert all(e[0] != target for e in particle.edges)
    assert grounding_share(d, 4.0, 2.0) == 0.0
    assert grounding_share(d, 4.0, -2.0) == pytest.approx(1.0)


def test_a_particle_whose_only_instance_is_rejected_loses_weight_by_the_dirichlet_prior():
    alpha = 0.5
    mapper = two_hydrants(particles=2, alpha=alpha, ground_alpha=alpha)
    both, one = mapper.particles
    one.remove(observed_hydrant_at(one, 4.0, -2.0), 0.0)            # this map knows only the left hydrant
    one.nodes = {k: n for k, n in one.nodes.items() if not (n.label == "hydrant" and n.key is None)}
    both.nodes = {k: n for k, n in both.nodes.items() if not (n.label == "hydrant" and n.key is None)}
    ctx = mapper._context()
    at = (3.5, 2.0)
    gain_both = reject_in(both, "hydrant", at, ctx)
    gain_one = reject_in(one, "hydrant", at, ctx)
    assert gain_both == pytest.approx(math.log((1 + alpha) / (2 + alpha)))
    # α / (1 + α), times the rejection cost of a placement when no sample fell in unobserved space
    assert gain_one <= math.log(alpha / (1 + alpha)) + 1e-9 and gain_one < gain_both
    new_goal = [n for n in one.nodes.values() if n.label == "hydrant" and n.key is None]
    assert len(new_goal) == 1                                        # the goal is a hydrant not yet seen
    assert (new_goal[0].id, observed_hydrant_at(one, 4.0, 2.0), OTHER_THAN) in one.edges


def test_a_second_correction_keeps_the_first_rejection():
    mapper = two_hydrants()
    mapper.fold_annotations(Annotations(command_id="c1", seq=1, reject=Reject("hydrant", "left")))
    mapper.fold_annotations(Annotations(command_id="c1", seq=2, reject=Reject("hydrant", "right")))
    for particle in mapper.particles:
        grounds = {e[1] for e in particle.edges if e[2] == OTHER_THAN}
        assert {observed_hydrant_at(particle, 4.0, 2.0), observed_hydrant_at(particle, 4.0, -2.0)} <= grounds
    d = mapper.distribution()
    assert grounding_share(d, 4.0, 2.0) == 0.0 and grounding_share(d, 4.0, -2.0) == 0.0


def test_an_addition_joins_the_running_command_and_moves_mass_to_the_hydrant_it_describes():
    mapper = two_hydrants(particles=60, seed=3)
    mapper.fold_annotations(Annotations(command_id="c1", seq=1, entities=[Entity("e0", "hydrant"), Entity("e1", "cone")],
                                        relations=[Relation("behind", "e0", "e1")]))
    d = mapper.distribution()
    assert d.command_id == "c1" and d.annotation_seq == 1
    def behind_cone(x, y):
        return sum(p.weight for p, particle in zip(d.particles, mapper.particles)
                   if (observed_hydrant_at(particle, x, y), observed_cone(particle), "behind") in particle.edges)

    # the right hydrant is behind the cone as seen from where the robot stands, the left one is not
    assert behind_cone(4.0, -2.0) > 0.3 and behind_cone(4.0, 2.0) < 0.01
    assert all({"L0", "L1", "L2"} <= set(p.nodes) for p in mapper.particles)   # joined, nothing reset
    assert d.observation_seq == 0


def observed_cone(particle):
    return next(n.id for n in particle.nodes.values() if n.label == "cone" and n.key is not None)


def test_the_nearest_instance_is_what_the_robot_heads_to():
    mapper = two_hydrants()
    particle, ctx = mapper.particles[0], mapper._context()
    assert nearest_instance(particle, "hydrant", (3.5, -2.0), ctx) == observed_hydrant_at(particle, 4.0, -2.0)
    assert nearest_instance(particle, "bench", (3.5, -2.0), ctx) is None


@pytest.mark.parametrize("annotations, field", [
    (Annotations(command_id="someone-else", seq=1, reject=Reject("hydrant", "left")), "command_id"),
    (Annotations(command_id="c1", seq=1, reject=Reject("hydrant", "nowhere")), "reject.place"),
])
def test_an_utterance_for_another_command_or_an_unknown_place_changes_nothing(annotations, field):
    mapper = two_hydrants()
    before = mapper.payload()
    with pytest.raises(WireError) as err:
        mapper.fold_annotations(annotations)
    assert err.value.field == field
    assert mapper.payload() == before and mapper.annotation_seq == 0


def test_an_utterance_out_of_order_changes_nothing():
    mapper = two_hydrants()
    mapper.fold_annotations(Annotations(command_id="c1", seq=2, reject=Reject("hydrant", "left")))
    before = mapper.payload()
    with pytest.raises(WireError) as err:
        mapper.fold_annotations(Annotations(command_id="c1", seq=2, reject=Reject("hydrant", "right")))
    assert err.value.field == "seq" and mapper.payload() == before


def test_an_instance_seen_only_after_the_correction_near_its_place_is_rejected_too():
    mapper = Mapper({"particles": 20}, seed=4)
    robot = ScriptedRobot(OBJECTS, sensor_range=3.0)   # from the start nothing is in range
    obs = robot.move((0.0, 0.0, 0.0))
    obs.places = PLACES
    mapper.fold_observation(obs)
    mapper.fold_annotations(COMMAND)
    mapper.fold_annotations(Annotations(command_id="c1", seq=1, reject=Reject("hydrant", "left")))
    mapper.fold_observation(robot.move((2.0, 1.0, 0.5)))          # now the left hydrant is in view
    d = mapper.distribution()
    assert all(observed_hydrant_at(p, 4.0, 2.0) in {e[1] for e in p.edges if e[2] == OTHER_THAN}
               for p in mapper.particles)
    assert grounding_share(d, 4.0, 2.0) == 0.0


def test_a_particle_whose_goal_was_pruned_rejects_again_and_holds_another_goal():
    mapper = Mapper({"particles": 4}, seed=5)
    robot = ScriptedRobot(OBJECTS[:1], sensor_range=8.0)          # one hydrant, rejected: the goal is elsewhere
    obs = robot.move((0.0, 0.0, 0.0))
    obs.places = PLACES
    mapper.fold_observation(obs)
    mapper.fold_annotations(COMMAND)
    mapper.fold_annotations(Annotations(command_id="c1", seq=1, reject=Reject("hydrant", "left")))
    particle = mapper.particles[0]
    goal = next(e[0] for e in particle.edges if e[2] == OTHER_THAN)
    particle.remove(goal, 0.0)              # as negative information prunes a missed one, its edges with it
    mapper.fold_observation(robot.move((0.5, 0.0, 0.0)))
    for p in mapper.particles:
        goals = {e[0] for e in p.edges if e[2] == OTHER_THAN}
        assert len(goals) == 1 and p.nodes[goals.pop()].label == "hydrant"
        assert {e[1] for e in p.edges if e[2] == OTHER_THAN} == {observed_hydrant_at(p, 4.0, 2.0)}


def correction_goals(mapper) -> list:
    """Each particle's hypothesized goal left open by a correction, as a map-frame point."""
    return [p.mean(g) for p in mapper.particles for g in {e[0] for e in p.edges if e[2] == OTHER_THAN}
            if p.nodes[g].key is None]


WALL_AT_X = 5.0      # a wall across the room beyond the hydrants, seen from the start


def commanded_beside_one_hydrant(particles: int, seed: int):
    """A mapper that has seen one hydrant from the start and heard the command; and its robot."""
    mapper = Mapper({"particles": particles}, seed=seed)
    robot = ScriptedRobot(OBJECTS[:1], sensor_range=8.0)
    obs = robot.move((0.0, 0.0, 0.0))
    obs.places = PLACES
    mapper.fold_observation(obs)
    mapper.fold_annotations(COMMAND)
    return mapper, robot


def test_the_goal_a_correction_leaves_open_is_not_placed_behind_a_wall_seen():
    mapper, robot = commanded_beside_one_hydrant(30, seed=6)
    ahead = robot.move((1.5, 0.0, 0.0))                             # a new keyframe: its footprint counts
    ahead.occluders = [(WALL_AT_X - 1.5, -20.0, WALL_AT_X - 1.5, 20.0)]
    mapper.fold_observation(ahead)
    mapper.fold_annotations(Annotations(command_id="c1", seq=1, reject=Reject("hydrant", "left")))
    goals = correction_goals(mapper)
    assert len(goals) == 30
    assert all(x < WALL_AT_X for x, _ in goals)


def test_a_goal_that_a_wall_seen_later_hides_is_placed_again_on_this_side():
    mapper, robot = commanded_beside_one_hydrant(40, seed=7)
    mapper.fold_annotations(Annotations(command_id="c1", seq=1, reject=Reject("hydrant", "left")))
    assert any(y > 3.0 for _, y in correction_goals(mapper))       # some goals lie where the wall will be seen
    later = robot.move((0.0, 0.0, math.pi / 2))                     # facing the wall 3 m to the left
    later.occluders = [(3.0, 20.0, 3.0, -20.0)]                    # robot frame: y = 3 m in the map
    mapper.fold_observation(later)
    goals = correction_goals(mapper)
    assert goals and all(y < 3.0 for _, y in goals)
