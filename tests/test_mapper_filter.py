"""The mapper core's filter properties: Dirichlet grounding, independent resampled copies,
determinism per seed, and bad input that changes nothing (thesis §5.3, Eq. 5.11–5.13)."""

import math

import gtsam
import numpy as np
import pytest

from bridge.messages import Annotations, Detection, Entity, Observation, Odometry, Relation
from bridge.schema import WireError
from mapper import Mapper
from mapper import filter as pf
from mapper.grounding import ground_annotations
from mapper.observe import negative_information
from mapper.scripted import ScriptedRobot, behind

CONES = [("cone", 4.0, 2.0), ("cone", 4.0, -2.0), ("hydrant", *behind((4.0, -2.0), 1.5))]
DOOR = Annotations(command_id="d", entities=[Entity(ref="e0", label="door")])
HYDRANT_BEHIND_CONE = Annotations(command_id="c1",
                                  entities=[Entity(ref="e0", label="hydrant"), Entity(ref="e1", label="cone")],
                                  relations=[Relation(relation="behind", figure="e0", ground="e1")])


def doors_per_particle(mapper, status):
    return [sum(1 for n in p.nodes.values() if n.label == "door" and n.status == status) for p in mapper.particles]


def test_door_with_no_door_known_creates_a_node_in_every_particle():
    mapper = Mapper({"particles": 40}, seed=0)
    mapper.fold_observation(ScriptedRobot([]).move((0, 0, 0)))
    mapper.fold_annotations(DOOR)
    assert doors_per_particle(mapper, "hypothesized") == [1] * 40


def test_dirichlet_share_of_new_doors_with_three_observed_is_a_quarter():
    n = 600
    mapper = Mapper({"particles": n, "alpha": 1.0}, seed=1)
    robot = ScriptedRobot([("door", 3.0, -2.0), ("door", 3.0, 0.0), ("door", 3.0, 2.0)])
    mapper.fold_observation(robot.move((0, 0, 0)))
    assert doors_per_particle(mapper, "observed") == [3] * n
    mapper.fold_annotations(DOOR)
    share = sum(doors_per_particle(mapper, "hypothesized")) / n
    assert abs(share - 0.25) < 4 * math.sqrt(0.25 * 0.75 / n), share   # 4 binomial standard deviations


def test_resampled_copies_are_independent():
    mapper = Mapper({"particles": 6}, seed=2)
    robot = ScriptedRobot(CONES)
    mapper.fold_observation(robot.move((0, 0, 0)))
    mapper.fold_annotations(HYDRANT_BEHIND_CONE)
    weights = np.zeros(6)
    weights[0] = 1.0
    copies = pf.resample(mapper.particles, weights, mapper.rng)
    a, b = copies[0], copies[1]
    assert a.track is b.track                          # structure is shared until one of them changes

    def snapshot(p):
        return ({k: (n.key, n.anchor, None if n.offset is None else tuple(n.offset), n.existence)
                 for k, n in p.nodes.items()}, list(p.edges), p.track.point(p.nodes["L0"].key).tolist(),
                p.track.poses)

    before_b, before_orig = snapshot(b), snapshot(mapper.particles[0])
    ctx = mapper._context()
    ground_annotations(a, DOOR, ctx)                   # topology change in a
    hydrant = next(n for n in a.nodes.values() if n.label == "hydrant")
    negative_information(a, pf.footprint_of(a.track, robot.move((4.0, 3.5, -0.3))),
                         None, None, set(), mapper.config)          # may lower or prune a's hydrant
    if hydrant.id in a.nodes:
        hydrant.offset = hydrant.offset + 1.0          # in-place edit of a's node
    obs = robot.move((2.0, 0.0, 0.0))
    (a2, _, _), = pf.update_metric(pf.propose([a], obs, mapper.config, mapper.rng), obs, mapper.config)
    assert a2.track is not b.track and a2.track.poses == b.track.poses + 1
    assert snapshot(b) == before_b and snapshot(mapper.particles[0]) == before_orig
    assert snapshot(a) != before_b


def run_scenario(seed, particles=20):
    mapper = Mapper({"particles": particles}, seed=seed)
    robot = ScriptedRobot(CONES)
    out = [mapper.fold_observation(robot.move((0, 0, 0))).to_json(), mapper.fold_annotations(HYDRANT_BEHIND_CONE).to_json()]
    for pose in [(2.0, 2.5, 0.3), (4.0, 3.5, -0.3), (5.5, 1.0, -1.57), (5.0, -0.5, -1.57)]:
        out.append(mapper.fold_observation(robot.move(pose)).to_json())
    return out


def test_same_seed_same_bytes_other_seed_other_maps():
    assert run_scenario(7) == run_scenario(7)
    assert run_scenario(7)[1] != run_scenario(8)[1]


def observation(seq, **changes):
    fields = dict(seq=seq, stamp=float(seq), odometry=Odometry(dx=0.5, dy=0.0, dtheta=0.0),
                  detections=[Detection(label="cone", x=3.0, y=0.5)])
    fields.update(changes)
    return Observation(**fields)


def test_bad_observations_are_refused_and_change_nothing():
    mapper = Mapper({"particles": 10}, seed=0)
    mapper.fold_observation(observation(0))
    mapper.fold_observation(observation(1))
    before = mapper.distribution().to_json()
    bad = [
        (observation(0), "out of order"),
        (observation(2, detections=[Detection(label="cone", x=0.0, y=0.0)]), "no bearing"),
        (observation(2, detections=[Detection(label="cone", x=1.0, y=1.0)] * 501), "exceed the limit"),
        (observation(2, odometry=Odometry(dx=1e4, dy=0.0, dtheta=0.0)), "exceeds"),
        (observation(2, detections=[Detection(label="cone", x=1.0, y=1.0, sigma=[0.1, -1.0])]), "positive"),
    ]
    for obs, reason in bad:
        with pytest.raises((WireError, ValueError), match=reason):
            mapper.fold_observation(obs)
        assert mapper.distribution().to_json() == before
    assert mapper.fold_observation(observation(1)).to_json() == before     # a repeated seq is ignored
    with pytest.raises(WireError, match="unknown entity ref"):
        mapper.fold_annotations(Annotations(command_id="x", entities=[Entity(ref="e0", label="door")],
                                            relations=[Relation(relation="near", figure="e0", ground="e9")]))
    assert mapper.distribution().to_json() == before


def test_a_refused_message_leaves_the_random_stream_untouched():
    """Rejection happens before sampling, and a fold that fails midway restores the generator."""
    clean, dirty = Mapper({"particles": 10}, seed=4), Mapper({"particles": 10}, seed=4)
    for m in (clean, dirty):
        m.fold_observation(observation(0))
    with pytest.raises(ValueError):
        dirty.fold_observation(observation(1, detections=[Detection(label="cone", x=0.01, y=0.0)]))
    original = pf.observe

    def failing(*args, **kwargs):
        dirty.rng.random(5)                   # consume randomness, then fail
        raise RuntimeError("solver failed")

    pf.observe = failing
    try:
        with pytest.raises(RuntimeError):
            dirty.fold_observation(observation(1))
    finally:
        pf.observe = original
    for m in (clean, dirty):
        m.fold_annotations(DOOR)
        m.fold_observation(observation(1))
    assert clean.distribution().to_json() == dirty.distribution().to_json()


def test_unknown_relation_word_and_any_label_are_accepted():
    mapper = Mapper({"particles": 10}, seed=0)
    mapper.fold_observation(observation(0))
    ann = Annotations(command_id="u", entities=[Entity(ref="a", label="Ünïcode thing 门"), Entity(ref="b", label="cone")],
                      relations=[Relation(relation="kitty-corner from", figure="a", ground="b")])
    dist = mapper.fold_annotations(ann)
    assert all(any(n.label == "Ünïcode thing 门" for n in p.nodes) for p in dist.particles)
    assert dist.command_id == "u"


def test_without_language_prior_annotations_only_set_the_command():
    mapper = Mapper({"particles": 10, "language_prior": False}, seed=0)
    first = mapper.fold_observation(observation(0))
    dist = mapper.fold_annotations(HYDRANT_BEHIND_CONE)
    assert dist.command_id == "c1"
    assert [len(p.nodes) for p in dist.particles] == [len(p.nodes) for p in first.particles]


def test_distribution_is_a_valid_wire_message_with_places_in_the_map_frame():
    from bridge.messages import MapDistribution, PlaceNode, Places
    mapper = Mapper({"particles": 10}, seed=0)
    mapper.fold_observation(observation(0, places=Places(visited="p0", nodes=[PlaceNode(id="p0", x=0, y=0),
                                                                                PlaceNode(id="p1", x=2, y=0, frontier=True)],
                                                       edges=[("p0", "p1")])))
    mapper.fold_annotations(HYDRANT_BEHIND_CONE)
    dist = MapDistribution.from_json(mapper.distribution().to_json())
    assert abs(sum(p.weight for p in dist.particles) - 1.0) < 1e-9
    assert dist.places.visited == "p0" and {n.id for n in dist.places.nodes} == {"p0", "p1"}
    p1 = next(n for n in dist.places.nodes if n.id == "p1")
    assert (p1.x, p1.y) == pytest.approx((2.0, 0.0), abs=0.05) and p1.frontier
    assert dist.robot.x == pytest.approx(0.5, abs=0.05)


def test_known_map_regions_all_become_observed_once():
    from bridge.messages import RegionObservation
    office = [(-3.0, -3.0), (3.0, -3.0), (3.0, 3.0), (-3.0, 3.0)]
    hallway = [(3.0, -1.0), (20.0, -1.0), (20.0, 1.0), (3.0, 1.0)]
    kitchen = [(20.0, -4.0), (26.0, -4.0), (26.0, 4.0), (20.0, 4.0)]
    mapper = Mapper({"particles": 10}, seed=0)
    obs = observation(0, odometry=Odometry(dx=0.0, dy=0.0, dtheta=0.0), detections=[],
                      region=RegionObservation(label="office", transition=True, extent=office),
                      regions=[RegionObservation(label=l, extent=e)
                               for l, e in (("office", office), ("hallway", hallway), ("kitchen", kitchen))])
    dist = mapper.fold_observation(obs)
    for p in dist.particles:
        regions = sorted((n.label, n.status) for n in p.nodes if n.kind == "region")
        assert regions == [("hallway", "observed"), ("kitchen", "observed"), ("office", "observed")]
        kitchen_node = next(n for n in p.nodes if n.label == "kitchen")
        assert kitchen_node.mean == pytest.approx((23.0, 0.0), abs=0.1) and len(kitchen_node.extent) == 4
    dist = mapper.fold_annotations(Annotations(
        command_id="k", entities=[Entity(ref="a", label="kitchen", kind="region"),
                                  Entity(ref="b", label="hallway", kind="region")],
        relations=[Relation(relation="down", figure="a", ground="b")]))
    def share(label):
        return sum(p.weight for p in dist.particles
                   if all(n.status == "observed" for n in p.nodes if n.label == label))
    # the ground is new only if necessary (ground_alpha); the figure keeps the CRP's chance of a new kitchen
    assert share("hallway") > 0.9 and 0.25 < share("kitchen") <= 0.5 + 0.1


def test_behind_is_the_far_side_as_seen_from_the_robot_at_utterance():
    cone = (4.0, 0.0)
    ann = Annotations(command_id="b", entities=[Entity(ref="h", label="hydrant"), Entity(ref="c", label="cone")],
                      relations=[Relation(relation="behind", figure="h", ground="c")])
    # said at the start (looking east at the cone), or after driving round to its south side
    for route, far_side in (([(0.0, 0.0, 0.0)], lambda x, y: x > 4.5 and abs(y) < 1.0),
                            ([(0.0, 0.0, 0.0), (4.0, -5.0, math.pi / 2)], lambda x, y: y > 0.5 and abs(x - 4.0) < 1.0)):
        robot = ScriptedRobot([("cone", *cone)], sensor_range=5.2, fov=math.radians(30))
        mapper = Mapper({"particles": 60}, seed=0)
        for pose in route:
            mapper.fold_observation(robot.move(pose))
        dist = mapper.fold_annotations(ann)
        hydrants = [n.mean for p in dist.particles for n in p.nodes if n.label == "hydrant"]
        assert sum(far_side(*m) for m in hydrants) / len(hydrants) > 0.8, (route, hydrants[:5])  # ~9 % hypothesize a new cone


def test_line_of_sight_a_hypothesis_behind_a_wall_is_not_missed():
    from mapper.footprint import Footprint
    wall = np.array([[3.0, -1.0, 3.0, 1.0]])                   # a wall across the view at x = 3
    fp = Footprint(0.0, 0.0, 0.0, 6.0, math.radians(120), wall)
    assert list(fp.contains(np.array([[4.0, 0.0], [4.0, 2.5], [2.0, 0.0], [7.0, 0.0], [-1.0, 0.0]]))) == \
        [False, True, True, False, False]                      # behind wall, beside it, before it, too far, behind robot


def test_region_cases_same_revisit_transition():
    office = [(-3.0, -3.0), (3.0, -3.0), (3.0, 3.0), (-3.0, 3.0)]
    hallway = [(3.0, -1.0), (12.0, -1.0), (12.0, 1.0), (3.0, 1.0)]
    robot = ScriptedRobot([])
    mapper = Mapper({"particles": 5}, seed=0)
    mapper.fold_observation(robot.move((0.0, 0.0, 0.0), region=("office", True, office)))
    mapper.fold_observation(robot.move((1.0, 0.0, 0.0), region=("office", False, office)))       # same region
    mapper.fold_observation(robot.move((5.0, 0.0, 0.0), region=("hallway", True, hallway)))      # transition
    dist = mapper.fold_observation(robot.move((1.0, 0.0, math.pi), region=("office", True, office)))  # revisit
    for p in dist.particles:
        regions = sorted(n.label for n in p.nodes if n.kind == "region")
        assert regions == ["hallway", "office"]
        ids = {n.label: n.id for n in p.nodes}
        assert (ids["hallway"], ids["office"], "connected") in p.edges
    assert mapper.particles[0].track.current_region == next(
        n.key for n in mapper.particles[0].nodes.values() if n.label == "office")


def test_a_fold_failing_after_its_solves_changes_nothing_and_the_handed_over_solvers_rebuild():
    """The last solve from a Track takes its ISAM2 (no copy); if the fold then fails, the old
    particles still show the same, and continue (solver rebuilt from their factors) as a clean run."""
    clean, dirty = Mapper({"particles": 8}, seed=5), Mapper({"particles": 8}, seed=5)
    robot = ScriptedRobot(CONES)
    first = [robot.move(pose) for pose in [(0, 0, 0), (1.0, 0.5, 0.2), (2.0, 1.0, 0.0)]]
    for m in (clean, dirty):
        for obs in first:
            m.fold_observation(obs)
        m.fold_annotations(HYDRANT_BEHIND_CONE)
    sigma = dirty.config["noise"]["hypothesis_sigma"]

    def shown(m):
        return [(p.log_weight, [(i, *map(np.ndarray.tolist, p.marginal(i, sigma))) for i in sorted(p.nodes)])
                for p in m.particles]

    before = shown(dirty)
    factors = [p.track.isam.getFactorsUnsafe().size() for p in dirty.particles]
    original = pf.negative_information

    def failing(*args, **kwargs):
        raise RuntimeError("failed after the solves")

    nxt = robot.move((3.0, 0.0, -0.3))
    pf.negative_information = failing
    try:
        with pytest.raises(RuntimeError):
            dirty.fold_observation(nxt)
    finally:
        pf.negative_information = original
    assert any(p.track._isam is None for p in dirty.particles)          # handed over, not copied
    assert shown(dirty) == before
    assert [p.track.isam.getFactorsUnsafe().size() for p in dirty.particles] == factors
    track = dirty.particles[0].track
    rebuilt = track.isam.calculateEstimate()
    assert all(np.allclose(rebuilt.atPose2(k).matrix(), track.estimate.atPose2(k).matrix(), atol=1e-6)
               for k in rebuilt.keys() if gtsam.Symbol(k).chr() == ord("x"))
    for m in (clean, dirty):
        m.fold_observation(nxt)
    for a, b in zip(clean.distribution().particles, dirty.distribution().particles):
        assert a.weight == pytest.approx(b.weight, rel=1e-6)
        assert [n.id for n in a.nodes] == [n.id for n in b.nodes]
        assert np.allclose([n.mean for n in a.nodes], [n.mean for n in b.nodes], atol=1e-6)
