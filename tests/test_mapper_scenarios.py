"""The thesis' scenarios on the mapper core, scripted observations, no policy (§7.3, Fig 7.6, 7.7)."""

import math

import numpy as np
import pytest

from bridge.messages import Annotations, Entity, Relation
from mapper import Mapper
from mapper.scripted import ScriptedRobot, behind

CONE_A, CONE_B = (4.0, 2.0), (4.0, -2.0)
HYDRANT = tuple(behind(CONE_B, 1.5))


def hydrant_behind_cone(command_id="c1", relation="behind"):
    return Annotations(command_id=command_id,
                       entities=[Entity(ref="e0", label="hydrant"), Entity(ref="e1", label="cone")],
                       relations=[Relation(relation=relation, figure="e0", ground="e1")])


def figure_mass(dist, relation, center, radius):
    """Weight of the particles whose figure of `relation` has its mean within `radius` of `center`."""
    total = 0.0
    for p in dist.particles:
        nodes = {n.id: n for n in p.nodes}
        figures = [nodes[f] for f, g, r in p.edges if r == relation and f in nodes]
        if any(math.dist(n.mean, center) <= radius for n in figures):
            total += p.weight
    return total


@pytest.fixture
def two_cones():
    robot = ScriptedRobot([("cone", *CONE_A), ("cone", *CONE_B), ("hydrant", *HYDRANT)])
    mapper = Mapper(seed=3)
    first = robot.move((0.0, 0.0, 0.0))
    assert sorted(d.label for d in first.detections) == ["cone", "cone"]   # the hydrant is out of range
    mapper.fold_observation(first)
    return robot, mapper


def test_fig_7_6_hydrant_mass_splits_then_moves_behind_the_other_cone_then_converges(two_cones):
    robot, mapper = two_cones
    dist = mapper.fold_annotations(hydrant_behind_cone())
    behind_a, behind_b = behind(CONE_A, 1.5), behind(CONE_B, 1.5)
    mass_a, mass_b = figure_mass(dist, "behind", behind_a, 1.5), figure_mass(dist, "behind", behind_b, 1.5)
    assert 0.25 <= mass_a <= 0.75 and 0.25 <= mass_b <= 0.75, (mass_a, mass_b)
    # no hypothesis sits in the space the robot has already seen
    for p in dist.particles:
        for n in p.nodes:
            if n.status == "hypothesized":
                assert not mapper.space.contains(np.array(n.mean))[0]

    for pose in [(2.0, 2.5, 0.3), (4.0, 3.5, -0.3)]:          # look behind cone A: no hydrant there
        obs = robot.move(pose)
        assert "hydrant" not in [d.label for d in obs.detections]
        dist = mapper.fold_observation(obs)
    assert figure_mass(dist, "behind", behind_b, 1.5) > 0.8

    for pose in [(5.5, 1.0, -1.57), (5.0, -0.5, -1.57)]:       # go round to cone B and see the hydrant
        dist = mapper.fold_observation(robot.move(pose))
    assert "hydrant" in [d.label for d in robot.visible(robot.pose)]
    assert figure_mass(dist, "behind", HYDRANT, 1.0) > 0.95
    statuses = {n.status for p in dist.particles for n in p.nodes if n.label == "hydrant"}
    assert "observed" in statuses


def test_hypothesized_hydrant_missed_in_the_footprint_is_downweighted_and_pruned():
    robot = ScriptedRobot([("cone", *CONE_A), ("cone", *CONE_B), ("hydrant", *HYDRANT)])
    mapper = Mapper({"resample_ess_fraction": 0.0}, seed=3)      # no resampling: particle i stays particle i
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
    mapper.fold_annotations(hydrant_behind_cone())
    ground_of = {}
    for i, p in enumerate(mapper.particles):
        (f, g, _), = p.edges
        ground_of[i] = (f, p.nodes[g].key)
    cone_key = {name: next(n.key for n in mapper.particles[0].nodes.values()
                           if n.label == "cone" and math.dist(mapper.particles[0].marginal(n.id, 0)[0], at) < 0.5)
                for name, at in (("A", CONE_A), ("B", CONE_B))}
    weights_before = mapper.weights()
    for pose in [(2.0, 2.5, 0.3), (4.0, 3.5, -0.3)]:
        mapper.fold_observation(robot.move(pose))
    weights = mapper.weights()
    miss = mapper.config["negative_information"]["miss_likelihood"]
    floor = mapper.config["negative_information"]["prune_floor"]
    behind_a = [i for i, (_, key) in ground_of.items() if key == cone_key["A"]]
    behind_b = [i for i, (_, key) in ground_of.items() if key == cone_key["B"]]
    assert behind_a and behind_b
    for i in behind_a:
        p = mapper.particles[i]
        hydrant = ground_of[i][0]
        if hydrant in p.nodes:      # missed once at most: still there, existence lowered
            assert p.nodes[hydrant].existence >= floor and p.nodes[hydrant].existence <= miss
        else:                       # missed until below the floor: pruned, with its relation edge
            assert all(e[0] != hydrant for e in p.edges)
        assert weights[i] / weights_before[i] <= miss * weights[behind_b[0]] / weights_before[behind_b[0]] + 1e-12
    for i in behind_b:
        assert ground_of[i][0] in mapper.particles[i].nodes


def test_hydrant_seen_before_any_cone_keeps_the_cone_hypothesized():
    """§7.3's failure: a consumer must be able to tell that the relation's ground was never observed."""
    robot = ScriptedRobot([("hydrant", 3.0, 0.0), ("cone", 8.0, 3.0)])
    mapper = Mapper(seed=5)
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
    dist = mapper.fold_annotations(hydrant_behind_cone())
    grounded_to_seen = 0.0
    for p in dist.particles:
        nodes = {n.id: n for n in p.nodes}
        (f, g, r), = [e for e in p.edges if e[2] == "behind"]
        assert nodes[g].label == "cone" and nodes[g].status == "hypothesized"
        assert not mapper.space.contains(np.array(nodes[g].mean))[0]
        if nodes[f].status == "observed":
            grounded_to_seen += p.weight
    # a cone in front of the seen hydrant would lie in observed space: that grounding is unlikely
    assert grounded_to_seen < 0.5


def test_nearest_grounds_the_figure_closest_to_the_ground():
    robot = ScriptedRobot([("cone", 3.0, 0.0), ("hydrant", 3.5, 1.0), ("hydrant", 2.0, -3.5)], sensor_range=6.0)
    mapper = Mapper(seed=2)
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
    dist = mapper.fold_annotations(hydrant_behind_cone(relation="nearest"))
    near = figure_mass(dist, "nearest", (3.5, 1.0), 0.5)
    far = figure_mass(dist, "nearest", (2.0, -3.5), 0.5)
    assert near > 0.6 and near > 5 * far, (near, far)


def kitchen_down_hallway():
    return Annotations(command_id="k1",
                       entities=[Entity(ref="e0", label="kitchen", kind="region"),
                                 Entity(ref="e1", label="hallway", kind="region")],
                       relations=[Relation(relation="down", figure="e0", ground="e1")])


def test_kitchen_down_the_hallway_moves_along_the_observed_hallway_axis():
    office = [(-3.0, -3.0), (3.0, -3.0), (3.0, 3.0), (-3.0, 3.0)]
    hallway_seen = [(3.5, -1.0), (5.5, -1.0), (5.5, 3.0), (3.5, 3.0)]   # runs along +y from x = 4.5
    robot = ScriptedRobot([], sensor_range=3.0)
    mapper = Mapper(seed=4)
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0), region=("office", True, office)))
    dist = mapper.fold_annotations(kitchen_down_hallway())

    def kitchen_on_axis(dist):
        mass = 0.0
        for p in dist.particles:
            for n in p.nodes:
                if n.label == "kitchen" and abs(n.mean[0] - 4.5) < 3.0 and n.mean[1] > 3.0:
                    mass += p.weight
        return mass

    for p in dist.particles:
        labels = {n.label: n for n in p.nodes}
        for name in ("kitchen", "hallway"):
            assert labels[name].status == "hypothesized" and labels[name].kind == "region"
            assert not mapper.space.contains(np.array(labels[name].mean), include_regions=True)[0]
        assert ("h1", "h0", "down") in p.edges or any(e[2] == "down" for e in p.edges)
    assert kitchen_on_axis(dist) < 0.5

    mapper.fold_observation(robot.move((4.5, 0.0, math.pi / 2), region=("hallway", True, hallway_seen)))
    dist = mapper.fold_observation(robot.move((4.5, 1.0, math.pi / 2), region=("hallway", False, hallway_seen)))
    for p in dist.particles:
        hallways = [n for n in p.nodes if n.label == "hallway"]
        assert [n.status for n in hallways] == ["observed"] and hallways[0].extent is not None
    assert kitchen_on_axis(dist) > 0.8
