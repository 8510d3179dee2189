"""Policy core on hand-made map distributions: actions, features, belief moments, cost, model file."""

import json
import math

import numpy as np
import pytest

from bridge.messages import (SDC, Annotations, Entity, MapDistribution, MapNode, Parse, Particle, PlaceNode, Places,
                             RobotEstimate)
from policy.actions import PlaceGraph, enumerate_actions
from policy.belief import central_moments, moment_layout
from policy.decision import Policy
from policy.features import LANDMARK_FEATURES, Featurizer, SdcStart, Similarity, feature_layout
from policy.model import Model, ModelError
from policy.settings import settings

EXACT = Similarity(lambda phrase, label: [float(phrase == label), float(phrase[:3] == label[:3])],
                   names=["exact", "prefix"])


def node(id, label, x, y, status="observed", var=0.01):
    return MapNode(id=id, kind="object", label=label, status=status, mean=(x, y), cov=((var, 0.0), (0.0, var)))


def line_places(n=6, spacing=1.0, visited="p0", frontier_from=None):
    """A corridor p0..p{n-1} along +x; places from `frontier_from` on are frontiers."""
    frontier_from = n if frontier_from is None else frontier_from
    nodes = [PlaceNode(f"p{i}", i * spacing, 0.0, frontier=i >= frontier_from) for i in range(n)]
    return Places(visited=visited, nodes=nodes, edges=[(f"p{i}", f"p{i + 1}") for i in range(n - 1)])


def distribution(places, particles, command_id="c1", theta=0.0):
    at = next(p for p in places.nodes if p.id == places.visited)
    return MapDistribution(seq=1, observation_seq=0, stamp=0.0, ess=float(len(particles)),
                           robot=RobotEstimate(at.x, at.y, theta), places=places, particles=particles,
                           command_id=command_id)


def test_actions_pair_every_reachable_place_with_every_label_and_none_plus_stop():
    places = line_places(4, frontier_from=3)
    places.nodes.append(PlaceNode("island", 9.0, 9.0))          # not connected: not an action
    d = distribution(places, [Particle(1.0, [node("h", "hydrant", 3, 1), node("c", "cone", 2, 1)])])
    acts = enumerate_actions(d)
    groundings = [None, "cone", "hydrant"]
    assert [(a.kind, a.landmark) for a in acts[:3]] == [("stop", g) for g in groundings]
    moves = acts[3:]
    assert sorted({a.target for a in moves}) == ["p1", "p2", "p3"]
    assert len(moves) == 3 * len(groundings)
    far = next(a for a in moves if a.target == "p3")
    assert far.kind == "explore" and far.path == ("p0", "p1", "p2", "p3")
    assert next(a for a in moves if a.target == "p1").kind == "backtrack"


def test_actions_need_a_current_place():
    places = line_places(3)
    d = distribution(places, [Particle(1.0)])
    d.places.visited = None
    with pytest.raises(ValueError, match="visited"):
        enumerate_actions(d)


def test_belief_moments_match_a_hand_computed_two_particle_case():
    # two particles with weights 0.25 / 0.75 and known 2-entry features for two actions
    phi = np.array([[[2.0, 0.0], [6.0, 4.0]],
                    [[1.0, 1.0], [1.0, 1.0]]])
    w = np.array([0.25, 0.75])[None, :, None]
    raw = np.stack([(w * phi).sum(axis=1), (w * phi ** 2).sum(axis=1)])      # Σ w φ, Σ w φ²
    F = central_moments(raw)                                                 # K × actions × 2
    # action 0: mean = (0.25*2 + 0.75*6, 0.25*0 + 0.75*4) = (5, 3)
    #           var  = (0.25*9 + 0.75*1, 0.25*9 + 0.75*1) = (3, 3)
    np.testing.assert_allclose(F[:, 0].ravel(), [5.0, 3.0, 3.0, 3.0])
    np.testing.assert_allclose(F[:, 1].ravel(), [1.0, 1.0, 0.0, 0.0], atol=1e-12)


def test_belief_features_use_each_particles_landmark_position():
    # the hydrant is hypothesized at p4 in one particle and at p1 in the other
    places = line_places(6)
    parts = [Particle(0.5, [node("h", "hydrant", 4, 0, "hypothesized")]),
             Particle(0.5, [node("h", "hydrant", 1, 0, "hypothesized")])]
    d = distribution(places, parts)
    graph = PlaceGraph(d.places)
    acts = enumerate_actions(d, graph)
    feat = Featurizer(EXACT, settings("features"))
    sdc = SDC(verb="go", relation="to", landmark="hydrant")
    scale = settings("features")["length_scale"]
    labels, block = feat.particle_landmarks(d, graph, sdc, SdcStart("p0", 0.0), "p4")
    end = LANDMARK_FEATURES.index("end_distance")
    np.testing.assert_allclose(block[:, labels.index("hydrant"), end] * scale, [0.0, 3.0], atol=1e-9)
    F = feat(acts, d, graph, sdc, SdcStart("p0", 0.0), k=2)
    names = moment_layout(feature_layout(EXACT.names), 2)
    a = next(i for i, c in enumerate(acts) if c.target == "p4" and c.landmark == "hydrant")
    np.testing.assert_allclose(F[a, names.index("m1:end_distance")] * scale, 1.5)
    np.testing.assert_allclose(F[a, names.index("m2:end_distance")] * scale ** 2, 2.25)   # variance of {0, 3}
    # a combination's moments: the similarity (1 for "hydrant") times the landmark feature's
    np.testing.assert_allclose(F[a, names.index("m2:closeness*sim_landmark:exact")],
                               F[a, names.index("m2:closeness")])
    none = next(i for i, c in enumerate(acts) if c.target == "p4" and c.landmark is None)
    assert F[none, names.index("m1:has_landmark")] == 0.0


def feature(row, name):
    return row[moment_layout(feature_layout(EXACT.names), 2).index("m1:" + name)]


def test_geometric_features_right_turn_passing_and_ending_near():
    # an L-shaped graph: straight along +x to (2, 0) then right (−y) to (2, −2)
    nodes = [PlaceNode("a", 0, 0), PlaceNode("b", 1, 0), PlaceNode("c", 2, 0), PlaceNode("d", 2, -1),
             PlaceNode("e", 2, -2)]
    places = Places("a", nodes, [("a", "b"), ("b", "c"), ("c", "d"), ("d", "e")])
    d = distribution(places, [Particle(1.0, [node("s", "stairs", 1, 0.5), node("x", "exit", 2, -2.5)])])
    graph = PlaceGraph(d.places)
    acts = enumerate_actions(d, graph)
    F = Featurizer(EXACT, settings("features"))(acts, d, graph, SDC(verb="turn right", landmark="exit"),
                                                SdcStart("a", 0.0))
    to_e_exit = next(i for i, c in enumerate(acts) if c.target == "e" and c.landmark == "exit")
    to_e_stairs = next(i for i, c in enumerate(acts) if c.target == "e" and c.landmark == "stairs")
    row = F[to_e_exit]
    assert feature(row, "net_turn") == pytest.approx(-0.5)           # −π/2 over π
    assert feature(row, "sin_net_turn") == pytest.approx(-1.0)
    assert feature(row, "ends_near") == 1.0
    assert feature(row, "ends_facing") == pytest.approx(1.0)         # heading −y, exit further −y
    assert feature(row, "sim_landmark:exact") == 1.0
    assert feature(row, "ends_near*sim_landmark:exact") == 1.0
    assert feature(row, "explore") == 0.0 and feature(row, "backtrack") == 1.0
    stairs = F[to_e_stairs]
    assert feature(stairs, "passes") == 1.0 and feature(stairs, "ends_near") == 0.0
    assert feature(stairs, "sim_landmark:exact") == 0.0
    assert feature(row, "stop") == 0.0 and feature(row, "stop*near_all_observed") == 0.0


def test_stop_features_need_the_relation_ground_observed():
    """Thesis §7.3: an observed hydrant whose cone is only hypothesized is not 'all observed'."""
    places = line_places(3, visited="p2")
    hyp_cone = Particle(1.0, [node("h", "hydrant", 2, 0.5), node("c", "cone", 4, 0, "hypothesized")],
                        edges=[("h", "c", "behind")])
    seen_cone = Particle(1.0, [node("h", "hydrant", 2, 0.5), node("c", "cone", 1, 0)],
                         edges=[("h", "c", "behind")])
    sdc = SDC(verb="go", relation="to", landmark="hydrant", nav_relation="behind", nav_landmark="cone")
    values = []
    for particle in (hyp_cone, seen_cone):
        d = distribution(places, [particle])
        graph = PlaceGraph(d.places)
        acts = enumerate_actions(d, graph)
        F = Featurizer(EXACT, settings("features"))(acts, d, graph, sdc, SdcStart("p0", 0.0))
        stop = next(i for i, c in enumerate(acts) if c.kind == "stop" and c.landmark == "hydrant")
        move = next(i for i, c in enumerate(acts) if c.target == "p1" and c.landmark == "hydrant")
        values.append((feature(F[move], "observed"), feature(F[stop], "observed"),
                       feature(F[stop], "stop*all_observed"), feature(F[stop], "stop*closeness_all_observed") > 0))
    # a move still sees the observed hydrant; the stop grounds it only once the cone is observed too
    assert values == [(1.0, 0.0, 0.0, False), (1.0, 1.0, 1.0, True)]


def test_policy_argmin_and_sdc_start_tracking():
    model = Model(EXACT.names)
    k = model.layout.index("m1:closeness")
    model.weights[0, k] = -1.0                     # prefer ending near the grounded landmark
    policy = Policy(model, similarity=EXACT)
    places = line_places(6, frontier_from=5)
    d = distribution(places, [Particle(1.0, [node("h", "hydrant", 3, 0)])])
    sdcs = [SDC(verb="go", relation="to", landmark="hydrant")]
    act = policy.decide(sdcs, 0, d)
    assert (act.kind, act.target, act.landmark) == ("backtrack", "p3", "hydrant")
    assert act.path == ["p0", "p1", "p2", "p3"] and act.command_id == "c1"
    # the second decision, from p3, still measures features from the SDC's start p0
    d2 = distribution(line_places(6, visited="p3", frontier_from=5), d.particles)
    assert policy.sdc_start(d2, 0) == SdcStart("p0", 0.0)
    with pytest.raises(ValueError, match="sdc_index"):
        policy.decide(sdcs, 1, d)


def test_model_file_round_trip_and_refusals(tmp_path):
    model = Model(EXACT.names, vocabulary=["verb:go", "relation:to"], canonical={"*": [0.0] * 9})
    model.weights[1, 3] = 0.5
    path = tmp_path / "m.json"
    model.save(path)
    again = Model.load(path, EXACT.names)
    assert again.vocabulary == model.vocabulary
    np.testing.assert_array_equal(again.weights, model.weights)
    with pytest.raises(ModelError, match="similarity features"):
        Model.load(path, ["exact"])
    data = json.loads(path.read_text())
    data["version"] = 99
    (tmp_path / "v.json").write_text(json.dumps(data))
    with pytest.raises(ModelError, match="version 99"):
        Model.load(tmp_path / "v.json")
    data["version"] = 1
    data["feature_layout"] = data["feature_layout"][:-1]
    (tmp_path / "l.json").write_text(json.dumps(data))
    with pytest.raises(ModelError, match="feature layout"):
        Model.load(tmp_path / "l.json")
    with pytest.raises(ModelError, match="does not exist"):
        Model.load(tmp_path / "missing.json")


def test_word_blocks_fall_back_to_shared_weights_for_unseen_words():
    model = Model(EXACT.names, vocabulary=["verb:go"])
    assert model.active_blocks(SDC(verb="go")) == [0, 1]
    assert model.active_blocks(SDC(verb="saunter")) == [0]
    assert math.isclose(model.costs(np.ones((1, len(model.layout))), [0])[0], 0.0)


def test_a_stop_is_unconfirmed_until_the_landmark_and_its_ground_are_observed_near():
    """policy/confirmation.py: 1 − P(landmark observed near) on stops of an SDC with a landmark."""
    model = Model(EXACT.names)
    col = model.layout.index("evidence:stop_unconfirmed")
    policy = Policy(model, similarity=EXACT)
    places = line_places(3, visited="p2")
    sdc = SDC(verb="go", relation="to", landmark="hydrant", nav_relation="behind", nav_landmark="cone")
    hyp_cone = Particle(0.5, [node("h", "hydrant", 2, 0.5), node("c", "cone", 4, 0, "hypothesized")],
                        edges=[("h", "c", "behind")])
    seen_cone = Particle(0.5, [node("h", "hydrant", 2, 0.5), node("c", "cone", 1, 0)], edges=[("h", "c", "behind")])
    for particles, expected in (([hyp_cone], 1.0), ([seen_cone], 0.0), ([hyp_cone, seen_cone], 0.5)):
        policy.reset()
        decision = policy.evaluate([sdc], 0, distribution(places, particles))
        values = {(c.kind, c.landmark): decision.features[i, col] for i, c in enumerate(decision.candidates)}
        assert values[("stop", "hydrant")] == pytest.approx(expected)
        assert values[("stop", None)] == 1.0                     # a stop grounding nothing confirms nothing
        assert all(v == 0.0 for (kind, _), v in values.items() if kind != "stop")
    policy.reset()
    plain = policy.evaluate([SDC(verb="go")], 0, distribution(places, [hyp_cone]))
    assert not plain.features[:, col].any()                    # no landmark named: nothing to confirm


def test_prepare_computes_the_words_similarity_before_the_first_decision():
    asked = []

    def counting(phrase, label):
        asked.append((phrase, label))
        return [float(phrase == label), float(phrase[:3] == label[:3])]

    policy = Policy(Model(EXACT.names), similarity=Similarity(counting, names=EXACT.names))
    d = distribution(line_places(4), [Particle(1.0, [node("c", "cone", 2, 0)])])
    sdcs = [SDC(verb="go", relation="to", landmark="hydrant", nav_relation="past", nav_landmark="cone")]
    parse = Parse(command_id="c1", text="go past the cone to the hydrant", sdcs=sdcs,
                  annotations=Annotations(command_id="c1", entities=[Entity("e1", "hydrant", "object")]))
    policy.prepare(parse, d)
    assert sorted(asked) == [("cone", "cone"), ("cone", "hydrant"), ("hydrant", "cone"), ("hydrant", "hydrant")]
    asked.clear()
    policy.decide(sdcs, 0, d)
    assert asked == []                    # the decision found every pair it needed cached


def test_a_model_built_for_other_similarity_features_is_refused():
    with pytest.raises(ValueError, match="similarity features"):
        Policy(Model(["exact"]), similarity=EXACT)
