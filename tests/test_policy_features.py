"""The batched feature computation against reference matrices of the per-end code it
replaced, plus the edge cases of the batching: no landmark nodes, a label in only some
particles, a path end at the SDC's start, a one-place graph, node objects shared across
particles.

tests/fixtures/features_reference.npz was recorded from the per-end implementation
(policy/features.py of commit 0ed6e78) on decisions of real follows (`policy.bench_loop.follow_row`, `Row(keep=True)`):
an office floor (known map, 1 and 100 particles; unknown map, 20 particles) and hydrant/cone
rooms ("behind" and "nearest" the cone, and no relation; 1 and 20 particles). Each entry
holds the decoded distribution as JSON, the SDC, its start, the similarity values used (so
the check does not depend on WordNet or on the shipped model), and F. Large decisions keep
every stop and a seeded subset of the ends and groundings. The F of the two decisions in
which a particle relates an observed instance (floor-known-100, hc-nearest-known-20) were
re-recorded when grounding began to prefer such instances (`features._prefer_related`); the
per-end code grounded at the nearest instance there.
"""

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from bridge.messages import SDC, MapDistribution, MapNode, Particle, PlaceNode, Places, RobotEstimate
from policy.actions import PlaceGraph, enumerate_actions
from policy.belief import moment_layout
from policy.features import Featurizer, SdcStart, Similarity, feature_layout
from policy.geometry import PathTree
from policy.settings import settings

REFERENCE = Path(__file__).parent / "fixtures" / "features_reference.npz"
EXACT = Similarity(lambda phrase, label: [float(phrase == label), float(phrase[:3] == label[:3])],
                   names=["exact", "prefix"])
NAMES = moment_layout(feature_layout(EXACT.names), 2)


def reference_decisions():
    data = np.load(REFERENCE)
    config = json.loads(bytes(data["config"]))
    i = 0
    while f"d{i}_F" in data:
        meta = json.loads(bytes(data[f"d{i}_meta"]))
        yield config, meta, MapDistribution.from_json(bytes(data[f"d{i}_dist"])), data[f"d{i}_F"]
        i += 1


REFERENCES = list(reference_decisions())


@pytest.mark.parametrize("config, meta, dist, expected", REFERENCES,
                         ids=[f"{m['name']}-{i}" for i, (_, m, _, _) in enumerate(REFERENCES)])
def test_batched_features_reproduce_the_per_end_reference(config, meta, dist, expected):
    table = meta["similarity"]
    similarity = Similarity(lambda phrase, label: table[f"{phrase}|{label}"], names=config["names"])
    featurizer = Featurizer(similarity, config["features"], config["canonical"])
    graph = PlaceGraph(dist.places)
    candidates = enumerate_actions(dist, graph)
    if meta["subset"] is not None:
        candidates = [c for c in candidates if c.landmark is None or c.landmark in meta["subset"]]
    if meta["ends"] is not None:
        candidates = [c for c in candidates if c.target is None or c.target in meta["ends"]]
    assert len(candidates) == meta["actions"] == len(expected)
    F = featurizer(candidates, dist, graph, SDC(**meta["sdc"]), SdcStart(*meta["start"]), config["moments"])
    np.testing.assert_allclose(F, expected, rtol=0, atol=1e-9)


def test_the_reference_covers_the_cases_it_claims():
    names = {m["name"] for _, m, _, _ in REFERENCES}
    assert {"floor-known-1", "floor-known-100", "floor-unknown-20", "hc-behind-unknown-20",
            "hc-nearest-known-20", "hc-null-unknown-20"} <= names
    assert {m["nav"] for _, m, _, _ in REFERENCES} >= {"behind", "nearest", None}
    assert any(m["start"][0] != d.places.visited for _, m, d, _ in REFERENCES)       # measured from an earlier place
    partial = False
    for _, _, d, _ in REFERENCES:
        held = [{n.label for n in p.nodes} for p in d.particles]
        partial |= any(lab not in h for h in held for lab in set().union(*held))
    assert partial                                                                   # a label only some particles have


def node(id, label, x, y, status="observed", var=0.01):
    return MapNode(id=id, kind="object", label=label, status=status, mean=(x, y), cov=((var, 0.0), (0.0, var)))


def corridor(n=5, visited="p0"):
    nodes = [PlaceNode(f"p{i}", float(i), 0.0, frontier=i == n - 1) for i in range(n)]
    return Places(visited=visited, nodes=nodes, edges=[(f"p{i}", f"p{i + 1}") for i in range(n - 1)])


def dist_of(places, particles):
    at = next(p for p in places.nodes if p.id == places.visited)
    return MapDistribution(seq=1, observation_seq=0, stamp=0.0, ess=1.0, robot=RobotEstimate(at.x, at.y, 0.0),
                           places=places, particles=particles, command_id="c")


def features(d, sdc=SDC(verb="go", landmark="cone"), start=None, canonical=None):
    graph = PlaceGraph(d.places)
    acts = enumerate_actions(d, graph)
    start = start or SdcStart(d.places.visited, 0.0)
    return acts, Featurizer(EXACT, settings("features"), canonical)(acts, d, graph, sdc, start, 2)


def row_of(acts, F, target, landmark=None, kind=None):
    i = next(i for i, c in enumerate(acts) if c.target == target and c.landmark == landmark
             and (kind is None or c.kind == kind))
    return dict(zip(NAMES, F[i]))


def test_no_landmark_nodes_gives_path_features_and_no_grounding():
    scale = settings("features")["length_scale"]
    for particles in ([], [Particle(1.0)], [Particle(0.5), Particle(0.5)]):
        acts, F = features(dist_of(corridor(), particles))
        assert F.shape == (5, len(NAMES)) and all(c.landmark is None for c in acts)
        far = row_of(acts, F, "p4")
        assert far["m1:length"] * scale == pytest.approx(4.0) and far["m1:explore"] == 1.0
        assert far["m1:has_landmark"] == 0.0 and far["m1:missing_landmark"] == 0.0
        landmark_cols = [i for i, n in enumerate(NAMES) if "landmark" in n or "observed" in n]
        assert not F[:, landmark_cols].any()


def test_a_label_in_only_some_particles_is_missing_in_the_others_by_weight():
    scale = settings("features")["length_scale"]
    d = dist_of(corridor(), [Particle(0.25, [node("h", "hydrant", 1, 1)]),
                             Particle(0.75, [node("h", "hydrant", 1, 1), node("c", "cone", 3, 0)])])
    acts, F = features(d)
    r = row_of(acts, F, "p4", "cone")
    assert r["m1:has_landmark"] == pytest.approx(0.75) and r["m1:missing_landmark"] == pytest.approx(0.25)
    assert r["m2:has_landmark"] == pytest.approx(0.25 * 0.75 ** 2 + 0.75 * 0.25 ** 2)
    assert r["m1:end_distance"] * scale == pytest.approx(0.75 * 1.0)
    assert r["m2:end_distance"] * scale ** 2 == pytest.approx(0.25 * 0.75 ** 2 + 0.75 * 0.25 ** 2)
    assert r["m1:passes"] == pytest.approx(0.75)                   # the cone at x=3 lies inside the path to p4
    h = row_of(acts, F, "p4", "hydrant")
    assert h["m1:has_landmark"] == 1.0 and h["m2:end_distance"] == pytest.approx(0.0)


def test_a_path_end_at_the_sdc_start_is_a_one_point_path():
    # the robot has moved on to p3; the SDC began at p0, so going back to p0 is the empty path
    d = dist_of(corridor(visited="p3"), [Particle(1.0, [node("c", "cone", 0.5, 0.5)])])
    acts, F = features(d, start=SdcStart("p0", 0.3), canonical={"*": [0.1] * 9})
    back = row_of(acts, F, "p0", "cone")
    for name in ("length", "total_turn", "net_turn", "forward", "left", "displacement", "passes", "through"):
        assert back["m1:" + name] == 0.0, name
    assert back["m1:cos_net_turn"] == 1.0
    assert back["m1:start_distance"] == back["m1:end_distance"] == pytest.approx(np.hypot(0.5, 0.5) / 10.0)
    assert back["m1:ends_facing"] == pytest.approx(np.cos(np.pi / 4 - 0.3))   # the start heading is kept
    stop = row_of(acts, F, None, "cone", kind="stop")             # the stop is measured p0 → p3
    assert stop["m1:length"] == pytest.approx(0.3) and stop["m1:stop"] == 1.0
    assert stop["m1:stop*canonical_diff:length"] == pytest.approx(0.2)


def test_a_single_place_graph_has_only_stop_actions():
    places = Places(visited="p0", nodes=[PlaceNode("p0", 2.0, 1.0)], edges=[("p0", "p0")])
    d = dist_of(places, [Particle(1.0, [node("c", "cone", 2.0, 2.0)])])
    acts, F = features(d, canonical={"*": [0.5] * 9})
    assert [c.kind for c in acts] == ["stop", "stop"]
    stop = row_of(acts, F, None, "cone")
    assert stop["m1:length"] == 0.0 and stop["m1:end_distance"] == pytest.approx(0.1)
    assert stop["m1:stop*canonical_distance"] == pytest.approx(np.linalg.norm(
        np.abs(np.array([0, 0, 0, 0, 0, 1, 0, 0, 0]) - 0.5)))
    assert stop["m1:stop*all_observed"] == 1.0 and stop["m1:ends_near"] == 1.0


def test_shared_node_objects_give_the_features_of_separate_copies():
    # one MapNode object held by three particles, related to an observed ground in only one of
    # them: sharing the object must not share the per-particle relation flags
    cone, hydrant = node("c", "cone", 2, 1), node("h", "hydrant", 3, -1, "hypothesized")
    shared = [Particle(0.2, [cone, hydrant], edges=[("h", "c", "behind")]),
              Particle(0.3, [cone, node("h", "hydrant", 1, -1)]),
              Particle(0.5, [cone, hydrant])]
    copies = [dataclasses.replace(p, nodes=[dataclasses.replace(n) for n in p.nodes]) for p in shared]
    sdc = SDC(verb="go", landmark="hydrant", nav_relation="behind", nav_landmark="cone")
    _, F_shared = features(dist_of(corridor(), shared), sdc)
    acts, F_copies = features(dist_of(corridor(), copies), sdc)
    np.testing.assert_array_equal(F_shared, F_copies)
    r = row_of(acts, F_copies, "p2", "hydrant")
    assert r["m1:relation_exists"] == pytest.approx(0.2) and r["m1:observed"] == pytest.approx(0.3)


def test_particle_landmarks_are_each_particles_nearest_instance():
    scale = settings("features")["length_scale"]
    d = dist_of(corridor(), [Particle(0.5, [node("a", "cone", 4, 0), node("b", "cone", 1, 0)]),
                             Particle(0.5, [node("a", "cone", 4, 0)]),
                             Particle(0.0, [node("h", "hydrant", 0, 0)])])
    graph = PlaceGraph(d.places)
    featurizer = Featurizer(EXACT, settings("features"))
    labels, block = featurizer.particle_landmarks(d, graph, SDC(landmark="cone"), SdcStart("p0", 0.0), "p2")
    assert labels == ["cone", "hydrant"] and block.shape[:2] == (3, 2)
    np.testing.assert_allclose(block[:, 0, 4] * scale, [1.0, 2.0, 0.0])             # end_distance
    np.testing.assert_array_equal(block[:, 1, 1], [1.0, 1.0, 0.0])                  # missing_landmark


def test_zero_total_weight_is_refused():
    d = dist_of(corridor(), [Particle(0.0, [node("c", "cone", 1, 0)])])
    with pytest.raises(ValueError, match="positive sum"):
        features(d)


def test_path_tree_projection_prefers_the_first_closest_segment():
    # a U-turn path 0 → 1 → 2 back over the same line: a point equally near both legs projects
    # onto the first one, as along one polyline
    xy = np.array([[0.0, 0.0], [2.0, 0.0], [0.0, 0.0], [5.0, 5.0]])
    tree = PathTree(xy, np.array([-9999, 0, 1, -9999]), 0, 0.0)
    assert [lv.tolist() for lv in tree.levels] == [[1], [2]]
    arc, lateral = tree.project(np.array([[1.0, 1.0]]))
    assert arc[2, 0] == pytest.approx(1.0) and lateral[2, 0] == pytest.approx(1.0)
    assert tree.length[2] == pytest.approx(4.0) and tree.total_turn[2] == pytest.approx(np.pi)
    assert tree.origin[3] == 3 and lateral[3, 0] == pytest.approx(np.hypot(4, 4)) and arc[3, 0] == 0.0


def test_unique_rows_is_numpys_unique_over_rows():
    from policy.features import _unique_rows
    rng = np.random.default_rng(3)
    for shape in [(0, 3), (1, 3), (50, 2), (200, 4)]:
        a = rng.integers(0, 3, shape).astype(float)
        distinct, inverse = _unique_rows(a)
        expected, expected_inverse = np.unique(a, axis=0, return_inverse=True)
        np.testing.assert_array_equal(distinct, expected)
        np.testing.assert_array_equal(inverse, expected_inverse.reshape(-1))
        np.testing.assert_array_equal(distinct[inverse], a)


def test_an_observed_instance_the_map_relates_grounds_the_label_before_a_nearer_one():
    # "the hydrant nearest the cone": the particle relates hydrant h2 to the cone; h1 is nearer the path end
    scale = settings("features")["length_scale"]
    sdc = SDC(verb="go", relation="to", landmark="hydrant", nav_relation="nearest", nav_landmark="cone")
    for status, grounded_x in (("observed", 4.0), ("hypothesized", 1.0)):
        nodes = [node("h1", "hydrant", 1, 1), node("h2", "hydrant", 4, 1, status=status), node("c", "cone", 4, 2)]
        d = dist_of(corridor(), [Particle(1.0, nodes, edges=[("h2", "c", "nearest")])])
        acts, F = features(d, sdc=sdc)
        r = row_of(acts, F, "p1", "hydrant")
        # a related hypothesis does not hide the hydrant in sight: then the nearest instance grounds it
        assert r["m1:end_distance"] * scale == pytest.approx(np.hypot(grounded_x - 1, 1)), status
        assert r["m1:relation_exists"] == (1.0 if status == "observed" else 0.0)
