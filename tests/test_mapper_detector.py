"""The mapper under a detector that errs (mapper/observe.py, bridge/detection.py): its likelihoods
on hand-computed cases, a missed look that does not kill a hypothesis, a false detection that
makes no certain object and fades when looked at again, a mislabel as a soft association,
observed space that still hides what a look missed, a hypothesis looked through placed again,
and §5.3's overlap likelihood for new regions."""

import math

import numpy as np
import pytest

from bridge.detection import DetectorModel
from mapper import Mapper
from mapper import grounding
from mapper.footprint import Footprint, ObservedSpace
from mapper.observe import (FALSE, NEW, OBSERVED, Expected, associate, expectations, miss_factor,
                            negative_information, overlap_likelihood, region_cases, relative_cov)
from mapper.particles import HYPOTHESIZED, Node, Placement
from mapper.scripted import ScriptedRobot

FOV = math.radians(120)
MODEL = {"miss_rate": 0.2, "range_gain": 1.0, "edge_gain": 1.0, "min_range": 0.3, "false_rate": 0.05,
         "false_labels": ["cone", "hydrant"]}


def mapper_with(detector=None, particles=20, seed=1, **config):
    return Mapper({"particles": particles, "resample_ess_fraction": 0.0, **config,
                   **({"detector": detector} if detector else {})}, seed=seed)


def test_expectations_hand_computed():
    robot = ScriptedRobot([("cone", 1.5, 0.0)], sensor_range=3.0, fov=FOV)
    obs = robot.move((0.0, 0.0, 0.0))
    (e,) = expectations(obs, DetectorModel.from_dict(MODEL))
    # p_miss = 0.2 · (1 + (1.5/3)²) · (1 + 0) / ((1 + 1/2)(1 + 1/5)) = 0.2 · 1.25 / 1.8
    assert e.detect == pytest.approx(1 - 0.2 * 1.25 / 1.8)
    # a cone is one of two labels: 0.025 per observation over the sector (π/3)(3² - 0.3²) m²
    assert e.false_density == pytest.approx(0.025 / (math.pi / 3 * (9 - 0.09)))
    assert expectations(obs, DetectorModel()) is None            # a perfect detector weighs nothing


def test_a_detection_with_nothing_mapped_is_a_new_object_or_a_false_one():
    mapper = mapper_with(MODEL)
    p = mapper.particles[0]
    z = np.array([2.0, 0.0])
    expected = [Expected(0.9, 0.003)]
    model = DetectorModel.from_dict(MODEL)
    kinds = []
    for seed in range(400):
        (a,), log_lik = associate(p, [("hydrant", z, 0.01 * np.eye(2))], [[]], mapper.config,
                                  np.random.default_rng(seed), model, expected)
        kinds.append(a.kind)
        assert log_lik == pytest.approx(math.log(0.9 * 0.01 + 0.003))    # new_object_density 0.01 per m²
    share = kinds.count(FALSE) / len(kinds)
    assert abs(share - 0.003 / 0.012) < 4 * math.sqrt(0.25 * 0.75 / 400)
    assert set(kinds) == {NEW, FALSE}
    (a,), log_lik = associate(p, [("hydrant", z, 0.01 * np.eye(2))], [[]], mapper.config,
                              np.random.default_rng(0), DetectorModel(), None)
    assert a.kind == NEW and log_lik == pytest.approx(math.log(0.01))   # a perfect detector: today's


def test_miss_factor_composes_the_footprint_test_and_the_detector():
    footprint = Footprint(1.0, 0.0, math.pi / 2, 3.0, FOV, np.zeros((0, 4)))
    model = DetectorModel.from_dict(MODEL)
    # the object 1.5 m straight ahead of a robot at (1, 0) facing +y
    p_miss = 0.2 * 1.25 / 1.8
    assert miss_factor(0.08, footprint, np.array([1.0, 1.5]), model) == pytest.approx(0.08 + 0.92 * p_miss)
    assert miss_factor(0.08, footprint, np.array([1.0, 0.2]), model) == 1.0     # under its nose: no miss
    assert miss_factor(0.08, footprint, np.array([1.0, 1.5]), DetectorModel()) == 0.08


def test_the_miss_of_an_uncertain_place_is_expected_over_where_it_may_be():
    """3-point Gauss-Hermite along each axis: an object 2.5 m ahead with sd 0.3 m along the view
    has nodes at 2.5 ∓ 0.52 m (weight 1/6 each, the far one beyond the 3 m range: missed) and
    2.5 m (2/3); no spread across it. At the robot's feet every node is under the minimum range."""
    footprint = Footprint(0.0, 0.0, 0.0, 3.0, FOV, np.zeros((0, 4)))
    model = DetectorModel.from_dict(MODEL)
    cov = np.diag([0.3 ** 2, 0.0])
    p = lambda r: 0.2 * (1 + (r / 3) ** 2) / 1.8                     # p_miss straight ahead at r
    near = 2.5 - math.sqrt(3) * 0.3
    expected = 1 / 6 * p(near) + 2 / 3 * p(2.5) + 1 / 6 * 1.0
    assert miss_factor(0.08, footprint, np.array([2.5, 0.0]), model, cov) == pytest.approx(0.08 + 0.92 * expected)
    assert miss_factor(0.08, footprint, np.array([2.0, 0.0]), model, np.zeros((2, 2))) == \
        pytest.approx(miss_factor(0.08, footprint, np.array([2.0, 0.0]), model))
    assert miss_factor(0.08, footprint, np.array([0.1, 0.0]), model, np.diag([0.05 ** 2, 0.05 ** 2])) == pytest.approx(1.0)


def test_an_object_seen_from_an_uncertain_pose_is_uncertain_with_it_not_relative_to_it():
    """After 16.5 m of noisy odometry, a cone seen 2 m ahead (sd 0.1 m each way): its map-frame
    marginal carries the pose's error, its place relative to the robot only the sensor's."""
    mapper = mapper_with(None, particles=1)
    robot = ScriptedRobot([], sensor_range=3.0, fov=FOV)
    for i in range(11):
        mapper.fold_observation(robot.move((1.5 * i, 0.0, 0.0)))
    robot.objects = [("cone", 18.5, 0.0)]
    mapper.fold_observation(robot.move((16.5, 0.0, 0.0)))                     # a new keyframe, the robot on it
    p = mapper.particles[0]
    (key,) = p.track.objects
    relative = relative_cov(p, key)
    assert relative == pytest.approx(0.01 * np.eye(2), abs=1e-3)
    assert np.trace(p.track.point_cov(key)) > 5 * np.trace(relative)


def hydrant_hypothesis(mapper, at, every=1):
    """A hypothesized hydrant at `at` in every `every`-th particle; returns its id."""
    for p in mapper.particles[::every]:
        node = Node(p.hypothesis_id(), "object", "hydrant", anchor="X0", offset=np.asarray(at, dtype=float))
        p.nodes[node.id] = node
    return node.id


def test_a_single_missed_look_does_not_kill_a_hypothesis():
    """A hypothesized hydrant 2 m ahead, not seen: its existence and the particle's weight take
    p(no detection) = 0.08 + 0.92 · p_miss(2 m, straight ahead) once, not today's 0.08."""
    for detector, expected in ((None, 0.08), (MODEL, 0.08 + 0.92 * 0.2 * (1 + 4 / 9) / 1.8)):
        mapper = mapper_with(detector)
        robot = ScriptedRobot([], sensor_range=3.0, fov=FOV)
        mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
        node_id = hydrant_hypothesis(mapper, (2.0, 0.0), every=2)     # in the even particles only
        mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
        w = mapper.weights()
        for i, p in enumerate(mapper.particles[::2]):
            assert p.nodes[node_id].existence == pytest.approx(expected, rel=1e-3)
            assert w[2 * i] / w[2 * i + 1] == pytest.approx(expected, rel=1e-3)


def observed_share(mapper, spot, label="hydrant"):
    w = mapper.weights()
    return sum(wi for wi, p in zip(w, mapper.particles)
               if any(n.status == OBSERVED and n.label == label and
                      np.hypot(*(p.marginal(n.id, 0.5)[0] - spot)) < 0.5 for n in p.nodes.values()))


def test_a_false_detection_is_no_certain_object_and_fades_when_looked_at_again():
    spot = np.array([2.0, 0.0])
    mapper = mapper_with(MODEL, particles=60)
    robot = ScriptedRobot([("hydrant", *spot)], sensor_range=3.0, fov=FOV)
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))            # the detector reports a hydrant there
    first = observed_share(mapper, spot)
    assert 0.5 < first < 1.0                                         # most particles take it, not all
    robot.objects = []                                               # there was nothing
    mapper.fold_observation(robot.move((0.2, 0.0, 0.0)))             # looked at it again: not seen
    second = observed_share(mapper, spot)
    assert second < first - 0.2
    perfect = mapper_with(None)
    robot = ScriptedRobot([("hydrant", *spot)], sensor_range=3.0, fov=FOV)
    perfect.fold_observation(robot.move((0.0, 0.0, 0.0)))
    robot.objects = []
    perfect.fold_observation(robot.move((0.2, 0.0, 0.0)))
    assert observed_share(perfect, spot) == pytest.approx(1.0)       # a perfect detector's object stays


def test_an_observed_object_missed_lowers_its_particle_only_when_false_detections_happen():
    mapper = mapper_with({**MODEL}, particles=1)
    robot = ScriptedRobot([("cone", 2.0, 0.0)], sensor_range=3.0, fov=FOV)
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
    p = mapper.particles[0]
    if not any(n.status == OBSERVED for n in p.nodes.values()):     # this particle took it for a false one
        pytest.skip("seeded particle made no object")
    footprint = Footprint(0.0, 0.0, 0.0, 3.0, FOV, np.zeros((0, 4)))
    node = next(n for n in p.nodes.values() if n.status == OBSERVED)
    mean, cov = p.marginal(node.id, 0.5)[0], relative_cov(p, node.key)
    log_lik = negative_information(p.copy(), footprint, None, None, set(), mapper.config)
    assert log_lik == pytest.approx(math.log(miss_factor(0.08, footprint, mean, DetectorModel.from_dict(MODEL), cov)))
    assert log_lik > math.log(miss_factor(0.08, footprint, mean, DetectorModel.from_dict(MODEL)))   # not sure where
    no_false = {**mapper.config, "detector": {**MODEL, "false_rate": 0.0}}
    assert negative_information(p.copy(), footprint, None, None, set(), no_false) == 0.0


def test_a_mislabel_is_a_soft_association():
    """A cone observed; then a "barrel" where it stands. With cone → barrel confusions the detection
    is the cone (density × p(barrel | cone)); without, it is a new barrel."""
    for confusion, kind in (({"cone": {"barrel": 0.2}}, OBSERVED), ({}, NEW)):
        detector = {**MODEL, "false_rate": 0.0, "miss_rate": 0.0, "confusion": confusion} if confusion else None
        mapper = mapper_with(detector, particles=5)
        robot = ScriptedRobot([("cone", 2.0, 0.0)], sensor_range=3.0, fov=FOV)
        mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
        robot.objects = [("barrel", 2.0, 0.0)]
        mapper.fold_observation(robot.move((0.1, 0.0, 0.0)))
        for p in mapper.particles:
            labels = sorted(n.label for n in p.nodes.values() if n.status == OBSERVED)
            assert labels == (["cone"] if kind == OBSERVED else ["barrel", "cone"])


def test_a_new_region_over_regions_already_traversed_is_unlikely():
    """§5.3: a hallway entered where the robot already saw a kitchen costs region_overlap_likelihood;
    one beside it (sharing an edge, as neighbours do) costs nothing."""
    mapper = mapper_with(None, particles=1)
    kitchen = [(-1.0, -2.0), (3.0, -2.0), (3.0, 2.0), (-1.0, 2.0)]
    robot = ScriptedRobot([], sensor_range=3.0, fov=FOV)
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0), region=("kitchen", True, kitchen)))
    track = mapper.particles[0].track
    for polygon, expected in (([(0.0, -1.5), (2.5, -1.5), (2.5, 1.5), (0.0, 1.5)], math.log(0.1)),
                              ([(3.0, -2.0), (6.0, -2.0), (6.0, 2.0), (3.0, 2.0)], 0.0)):
        obs = ScriptedRobot([], sensor_range=3.0, fov=FOV).move((0.0, 0.0, 0.0), region=("hallway", True, polygon))
        cases = region_cases(track, track.pose(), obs)
        assert cases[0][1] == ("new",)
        assert overlap_likelihood(track, track.pose(), obs, cases, mapper.config) == pytest.approx(expected)


def test_observed_space_still_hides_what_every_look_there_could_have_missed():
    """Π p_miss over the footprints holding a point; 1 where nothing looked; 0/1 for a perfect
    detector, as `contains` says; 0 in a traversed region, for a region."""
    model = DetectorModel.from_dict(MODEL)
    ahead = Footprint(0.0, 0.0, 0.0, 3.0, FOV, np.zeros((0, 4)))
    left = Footprint(1.5, -1.5, math.pi / 2, 3.0, math.radians(60), np.zeros((0, 4)))
    space = ObservedSpace((ahead, left), (np.array([[1.0, -1.0], [2.0, -1.0], [2.0, 1.0], [1.0, 1.0]]),))
    points = np.array([[1.5, 0.0], [0.1, 0.0], [-2.0, 0.0]])
    # (1.5, 0): 1.5 m straight ahead of both looks, p_miss 0.2 · 1.25 / 1.8 each;
    # (0.1, 0): under the first look's nose (missed for sure), outside the second; (-2, 0): behind both
    p = 0.2 * 1.25 / 1.8
    assert space.unseen(points, model) == pytest.approx([p * p, 1.0, 1.0])
    assert space.unseen(points, model, include_regions=True) == pytest.approx([0.0, 1.0, 1.0])
    perfect = space.unseen(points, DetectorModel())
    assert perfect.tolist() == (~space.contains(points)).astype(float).tolist() == [0.0, 0.0, 1.0]


def test_a_sample_is_accepted_with_its_probability_of_being_unseen():
    rng = np.random.default_rng(3)
    state = rng.bit_generator.state
    hard = np.array([0.0, 1.0, 0.0, 1.0])
    assert grounding.accepted(hard, rng).tolist() == [False, True, False, True]
    assert rng.bit_generator.state == state                        # a hard observed space draws nothing
    kept = grounding.accepted(np.full(4000, 0.3), rng)
    assert abs(kept.mean() - 0.3) < 4 * math.sqrt(0.3 * 0.7 / 4000)


def lost_hydrant(mapper, existence):
    """A hypothesized hydrant hung from the start pose as an unanchored entity is, in particle 0,
    with `existence` left after misses; returns the particle and the node."""
    p = mapper.particles[0]
    node = Node(p.hypothesis_id(), "object", "hydrant", anchor="X0", offset=np.array([2.0, 0.0]),
                placement=Placement("unanchored", "X0", (0.0, 0.0, 0.0)), existence=existence)
    p.nodes[node.id] = node
    return p, node


def test_a_hypothesis_looked_through_is_placed_again_where_it_may_be_unseen():
    """Below the prune floor under a detector that misses, the hydrant is drawn again from its
    placement; the particle's weight for it becomes the mean unseen probability of the draws
    instead of its existence (the misses it paid). A perfect detector's is pruned."""
    mapper = mapper_with(MODEL)
    p, node = lost_hydrant(mapper, 0.004)
    ctx = mapper._context()
    ctx.space = ObservedSpace()                                    # nothing looked at: every draw unseen
    assert grounding.rehypothesize(p, ctx) == pytest.approx(-math.log(0.004))
    assert node.existence == 1.0 and node.status == HYPOTHESIZED and node.id in p.nodes

    look = Footprint(0.0, 0.0, 0.0, 50.0, 2 * math.pi, np.zeros((0, 4)))  # everything seen once
    node.existence = 0.004
    ctx.space = ObservedSpace((look,))
    ctx.rng = np.random.default_rng(11)
    offsets, unseen = grounding.draw(p, "object", node.placement, ctx.unanchored["object"], ctx, None, node.id)
    expected = (p.mean("X0") + offsets)
    x, y = look.local(expected)
    assert unseen == pytest.approx(DetectorModel.from_dict(MODEL).miss(x, y, 50.0, 2 * math.pi))
    ctx.rng = np.random.default_rng(11)
    assert grounding.rehypothesize(p, ctx) == pytest.approx(math.log(unseen.mean()) - math.log(0.004))
    assert any(np.allclose(node.offset, o) for o in offsets)

    for perfect in (mapper_with(None), mapper_with({**MODEL, "miss_rate": 0.0})):   # nothing missed: pruned
        robot = ScriptedRobot([], sensor_range=3.0, fov=FOV)
        perfect.fold_observation(robot.move((0.0, 0.0, 0.0)))
        q, gone = lost_hydrant(perfect, 1.0)
        for _ in range(3):
            perfect.fold_observation(robot.move((0.0, 0.0, 0.0)))
        assert gone.id not in perfect.particles[0].nodes


def test_a_hypothesis_looked_through_may_be_the_hydrant_already_observed():
    """With a hydrant observed, the lost one is it (pruned) with weight 1 against α · mean unseen
    for one still unseen (placed again): 1/2 with α = 1 and nothing looked at, 1/4 with α = 3."""
    mapper = mapper_with(None, particles=1)
    mapper.fold_observation(ScriptedRobot([("hydrant", 2.0, 0.0)], sensor_range=3.0, fov=FOV).move((0.0, 0.0, 0.0)))
    base, node = lost_hydrant(mapper, 0.004)
    for alpha, share in ((1.0, 0.5), (3.0, 0.25)):
        ctx = mapper._context()
        ctx.space, ctx.config = ObservedSpace(), {**mapper.config, "alpha": alpha}
        pruned = 0
        for seed in range(400):
            p = base.copy()
            ctx.rng = np.random.default_rng(seed)
            grounding.rehypothesize(p, ctx)
            pruned += node.id not in p.nodes
        assert abs(pruned / 400 - share) < 4 * math.sqrt(share * (1 - share) / 400)


def test_a_missing_detector_keeps_a_hydrant_to_find_after_looking_through_it():
    """Looked at four times from 2 m, a hypothesized hydrant falls below the floor; with misses it
    stays in the particle, placed again, and no longer where the robot looked."""
    mapper = mapper_with(MODEL, particles=4)
    robot = ScriptedRobot([], sensor_range=3.0, fov=FOV)
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
    p, node = lost_hydrant(mapper, 1.0)
    for _ in range(6):
        mapper.fold_observation(robot.move((0.0, 0.0, 0.0)))
    p = mapper.particles[0]
    assert node.id in p.nodes
    assert not np.allclose(p.mean(node.id), [2.0, 0.0])


def test_bad_detector_config_is_refused_naming_the_field():
    with pytest.raises(ValueError, match="detector.false_labels"):
        Mapper({"detector": {"false_rate": 0.1}})
    with pytest.raises(ValueError, match="detector.miss_rate"):
        Mapper({"detector": {"miss_rate": -0.1}})
    with pytest.raises(ValueError, match="region_overlap_likelihood"):
        Mapper({"negative_information": {"region_overlap_likelihood": 0.0}})
