"""The map distribution codec: v1 and compact agree, equal nodes are shared, every fault is named."""

import base64
import copy
import dataclasses
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from bridge import messages as m
from bridge.schema import WireError, decode, dumps, encode, parse_json

from strategies import covariance, finite, ident, label, map_distribution, point

node_values = st.builds(m.MapNode, id=ident, kind=st.sampled_from(["object", "region"]), label=label,
                        status=st.sampled_from(["observed", "hypothesized"]), mean=point, cov=covariance(),
                        extent=st.none() | st.lists(point, min_size=0, max_size=5))


@st.composite
def shared_distribution(draw):
    """Particles drawing nodes from one pool: the same object, an equal copy, or their own."""
    pool = draw(st.lists(node_values, min_size=1, max_size=5))
    count = draw(st.integers(1, 5))
    particles = []
    for _ in range(count):
        nodes = []
        for _ in range(draw(st.integers(0, 6))):
            pick = draw(st.integers(0, 2))
            node = draw(st.sampled_from(pool))
            nodes.append(node if pick == 0 else dataclasses.replace(node) if pick == 1 else draw(node_values))
        particles.append(m.Particle(weight=1.0 / count, nodes=nodes,
                                    edges=draw(st.lists(st.tuples(ident, ident, label), max_size=2))))
    particles[-1].weight = 1.0 - sum(p.weight for p in particles[:-1])
    base = draw(map_distribution())
    return dataclasses.replace(base, particles=particles, ess=min(base.ess, count))


distributions = map_distribution() | shared_distribution()


@settings(max_examples=80, deadline=None)
@given(distributions)
def test_v1_and_compact_round_trip_to_the_same_distribution(dist):
    v1, compact = dist.to_json(), dist.to_compact_json()
    assert v1 == dumps(dist.to_dict()) == json.dumps(dist.to_dict(), separators=(",", ":"), allow_nan=False)
    assert m.MapDistribution.from_json(v1) == dist == m.MapDistribution.from_json(compact)
    assert m.MapDistribution.from_json(m.MapDistribution.from_json(v1).to_compact_json()) == dist   # after interning


@settings(max_examples=80, deadline=None)
@given(shared_distribution())
def test_equal_nodes_decode_to_one_shared_object_and_different_ones_stay_apart(dist):
    """v1 interns by value; compact keeps the sender's sharing (one table entry per node object)."""
    source = [n for p in dist.particles for n in p.nodes]
    v1 = [n for p in m.MapDistribution.from_json(dist.to_json()).particles for n in p.nodes]
    compact = [n for p in m.MapDistribution.from_json(dist.to_compact_json()).particles for n in p.nodes]
    for i, a in enumerate(source):
        for j, b in enumerate(source):
            assert (v1[i] is v1[j]) == (a == b)
            assert (compact[i] is compact[j]) == (a is b)


def test_interning_never_merges_a_bad_node_into_an_equal_looking_good_one():
    good = {"id": "o1", "kind": "object", "label": "cone", "status": "observed",
            "mean": [1, 0], "cov": [[1.0, 0.0], [0.0, 1.0]]}
    variants = [({"mean": [True, 0]}, "particles[1].nodes[0].mean[0]", "number"),
                ({"extent": ""}, "particles[1].nodes[0].extent", "list"),
                ({"extent": {}}, "particles[1].nodes[0].extent", "list"),
                ({"cov": [[1.0, False], [0.0, 1.0]]}, "particles[1].nodes[0].cov[0][1]", "number")]
    for change, field, words in variants:
        data = {"schema": "langmap.map/1", "seq": 1, "observation_seq": 0, "stamp": 0, "ess": 2,
                "robot": {"x": 0, "y": 0, "theta": 0},
                "particles": [{"weight": 0.5, "nodes": [good]}, {"weight": 0.5, "nodes": [{**good, **change}]}]}
        with pytest.raises(WireError) as err:
            m.MapDistribution.from_dict(data)
        assert err.value.field == field and words in err.value.reason


def test_extent_none_and_empty_are_different_nodes():
    base = m.MapNode("r1", "region", "kitchen", "observed", (0.0, 0.0), ((1.0, 0.0), (0.0, 1.0)))
    dist = m.MapDistribution(seq=1, observation_seq=0, stamp=0.0, ess=2.0, robot=m.RobotEstimate(0.0, 0.0, 0.0),
                             particles=[m.Particle(0.5, [base]), m.Particle(0.5, [dataclasses.replace(base, extent=[])])])
    for payload in (dist.to_json(), dist.to_compact_json()):
        a, b = (p.nodes[0] for p in m.MapDistribution.from_json(payload).particles)
        assert a.extent is None and b.extent == [] and a is not b


# ---------------------------------------------------------------- faults named in v1 as one node alone names them

def _v1(nodes_per_particle):
    return {"schema": "langmap.map/1", "seq": 1, "observation_seq": 0, "stamp": 0, "ess": 2,
            "robot": {"x": 0, "y": 0, "theta": 0},
            "particles": [{"weight": 1 / len(nodes_per_particle), "nodes": nodes} for nodes in nodes_per_particle]}


poison = st.sampled_from([math.nan, math.inf, -1.0, "x", None, True, [], {}, 10 ** 400, 1e300])


@settings(max_examples=150, deadline=None)
@given(node_values, st.integers(0, 2), st.sampled_from(["id", "kind", "label", "status", "mean", "cov", "extent"]),
       poison, st.integers(0, 3))
def test_a_poisoned_shared_node_is_named_as_the_generic_decoder_names_it(node, where, name, value, index):
    good = encode(node)
    bad = copy.deepcopy(good)
    target = bad
    if name in ("mean", "cov") or name == "extent" and bad["extent"]:
        target, key = (bad[name], index % len(bad[name])) if name != "cov" else (bad["cov"][index % 2], index // 2 % 2)
        if name == "extent":
            target, key = bad["extent"][index % len(bad["extent"])], index % 2
    else:
        key = name
    target[key] = value
    try:
        expected = decode(m.MapNode, bad, f"particles[{where}].nodes[1]")
    except (WireError, OverflowError) as exc:
        expected = exc
    nodes = [[good, good] for _ in range(3)]
    nodes[where][1] = bad
    data = parse_json(json.dumps(_v1(nodes)))      # each node its own JSON object, as on the wire
    if isinstance(expected, Exception):
        with pytest.raises(type(expected)) as err:
            m.MapDistribution.from_dict(data)
        assert str(err.value) == str(expected)
    else:
        decoded = m.MapDistribution.from_dict(data)
        assert decoded.particles[where].nodes[1] == expected


# ---------------------------------------------------------------- compact rejections

def _compact(dist=None) -> dict:
    node = m.MapNode("o1", "object", "cone", "observed", (1.0, 2.0), ((0.5, 0.1), (0.1, 0.4)))
    region = m.MapNode("r1", "region", "kitchen", "hypothesized", (3.0, 2.0), ((1.0, 0.0), (0.0, 1.0)),
                       extent=[(0.0, 0.0), (4.0, 0.0), (4.0, 3.0)])
    dist = dist or m.MapDistribution(seq=3, observation_seq=2, stamp=1.0, ess=2.0, robot=m.RobotEstimate(0.0, 0.0, 0.0),
                                     particles=[m.Particle(0.5, [node, region]), m.Particle(0.5, [region])])
    return json.loads(dist.to_compact_json())


def _floats(values) -> str:
    return base64.b64encode(np.asarray(values, dtype="<f8").tobytes()).decode()


def _with_column(name, index, value):
    def change(doc):
        col = np.frombuffer(base64.b64decode(doc["nodes"][name]), dtype="<f8").copy()
        col[index] = value
        doc["nodes"][name] = _floats(col)
    return change


def _set(path, value):
    def change(doc):
        target = doc
        for p in path[:-1]:
            target = target[p]
        target[path[-1]] = value
    return change


@pytest.mark.parametrize("change, field, words", [
    (_with_column("mean", 2, math.nan), "nodes[1].mean[0]", "finite"),
    (_with_column("mean", 1, math.inf), "nodes[0].mean[1]", "finite"),
    (_with_column("cov", 3, -0.2), "nodes[0].cov[1][1]", "negative"),
    (_with_column("cov", 2, 0.3), "nodes[0].cov[1][0]", "symmetric"),
    (_with_column("extent_points", 3, math.nan), "nodes[1].extent[1][1]", "finite"),
    (_set(("nodes", "kind", 1), "thing"), "nodes[1].kind", "one of"),
    (_set(("nodes", "status", 0), 7), "nodes[0].status", "one of"),
    (_set(("nodes", "label", 0), "x" * 5000), "nodes[0].label", "must be a label"),
    (_set(("nodes", "id", 1), None), "nodes[1].id", "string"),
    (_set(("nodes", "label"), ["cone"]), "nodes.label", "entries for 2 nodes"),
    (_set(("nodes", "mean"), _floats([1.0, 2.0])), "nodes.mean", "4 float64"),
    (_set(("nodes", "cov"), "not base64!"), "nodes.cov", "base64"),
    (_set(("nodes", "cov"), [0.5, 0.1]), "nodes.cov", "base64"),
    (_set(("nodes", "extent", 0), True), "nodes.extent[0]", "point count"),
    (_set(("nodes", "extent", 1), -3), "nodes.extent[1]", "point count"),
    (_set(("nodes",), [1, 2]), "nodes", "object of columns"),
    (_set(("particles", 1, "nodes", 0), 2), "particles[1].nodes[0]", "index into nodes"),
    (_set(("particles", 0, "nodes", 1), False), "particles[0].nodes[1]", "index into nodes"),
    (_set(("particles", 0, "nodes", 0), -1), "particles[0].nodes[0]", "index into nodes"),
    (_set(("particles", 0, "nodes"), "0"), "particles[0].nodes", "list"),
    (_set(("particles", 0, "weight"), math.nan), "particles[0].weight", "finite"),
    (_set(("particles", 0), 3), "particles[0]", "object"),
    (_set(("particles",), {}), "particles", "list"),
    (_set(("robot", "x"), "far"), "robot.x", "number"),
    (_set(("particles", 0, "weight"), 0.9), "particles", "sum to 1"),
])
def test_compact_faults_are_named(change, field, words):
    doc = _compact()
    change(doc)
    with pytest.raises(WireError) as err:
        m.MapDistribution.from_json(json.dumps(doc))
    assert err.value.field == field and words in err.value.reason


def test_compact_needs_its_node_table_and_ignores_unknown_fields():
    doc = _compact()
    doc["battery"] = 0.9
    doc["nodes"]["colour"] = ["red", "blue"]
    doc["particles"][0]["tint"] = 1
    assert m.MapDistribution.from_dict(doc) == m.MapDistribution.from_dict(_compact())
    del doc["nodes"]
    with pytest.raises(WireError, match="nodes: is required"):
        m.MapDistribution.from_dict(doc)


@pytest.mark.parametrize("payload, words", [
    (b'{"schema": "langmap.map.compact/1", "nodes": ' + b"[" * 100_000, "nested too deeply"),
    (b"x" * (9 * 1024 * 1024), "exceeds"),
    (b'{"schema": "langmap.map/1", "seq": 1' + b"0" * 5000 + b"}", "acceptable JSON"),
    (b"\xff not utf-8", "UTF-8"),
])
def test_huge_and_malformed_map_payloads_are_refused(payload, words):
    with pytest.raises(WireError, match=words):
        m.MapDistribution.from_json(payload)


def test_a_huge_integer_is_named_not_crashed_on():
    doc = json.loads(m.MapDistribution(seq=1, observation_seq=0, stamp=0.0, ess=1.0,
                                       robot=m.RobotEstimate(0.0, 0.0, 0.0)).to_json())
    doc["stamp"] = 10 ** 400
    with pytest.raises(WireError, match="stamp: is too large"):
        m.MapDistribution.from_dict(doc)


def test_encoding_refuses_non_finite_numbers_in_either_form():
    node = m.MapNode("o1", "object", "cone", "observed", (math.nan, 0.0), ((1.0, 0.0), (0.0, 1.0)))
    dist = m.MapDistribution(seq=1, observation_seq=0, stamp=0.0, ess=1.0, robot=m.RobotEstimate(0.0, 0.0, 0.0),
                             particles=[m.Particle(1.0, [node])])
    for encode_form in (dist.to_json, dist.to_compact_json):
        with pytest.raises(WireError, match="non-finite"):
            encode_form()


def test_node_texts_are_reused_while_their_node_lives_and_unpickle_empty():
    import pickle

    node = m.MapNode("o1", "object", "cone", "observed", (1.0, 0.0), ((1.0, 0.0), (0.0, 1.0)))
    texts = m.NodeTexts()
    assert texts(node) == dumps(encode(node))
    node.label = "hydrant"                  # a node is read-only once encoded: the text is kept
    renewed = texts.renewed()
    assert '"cone"' in renewed(node)
    assert '"hydrant"' in pickle.loads(pickle.dumps(renewed))(node)
    assert parse_json(renewed(node))["id"] == "o1"


def test_the_compact_columns_cover_every_node_field():
    """A field added to MapNode must get a column, or compact would drop it silently."""
    assert {f.name for f in dataclasses.fields(m.MapNode)} == set(m._TEXT_COLUMNS) | {"mean", "cov", "extent"}
