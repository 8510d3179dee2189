"""Every wire message round-trips, and invalid payloads are refused naming the field."""

import json
import math

import pytest
from hypothesis import given, settings

from bridge import messages as m
from bridge.schema import MAX_PAYLOAD_BYTES, WireError, parse_json

from strategies import ALL


@pytest.mark.parametrize("cls", list(ALL), ids=lambda c: c.__name__)
def test_round_trip(cls):
    @settings(max_examples=60, deadline=None)
    @given(ALL[cls])
    def check(message):
        assert cls.from_json(message.to_json()) == message

    check()


def test_every_top_level_message_has_a_strategy():
    tops = {c for c in vars(m).values() if isinstance(c, type) and issubclass(c, m.Message) and c is not m.Message}
    assert tops == set(ALL)


def observation(**changes):
    base = {"schema": "langmap.observation/1", "seq": 3, "stamp": 1.5,
            "odometry": {"dx": 1.0, "dy": 0.0, "dtheta": 0.1},
            "detections": [{"label": "cone", "x": 2.0, "y": -1.0}],
            "places": {"visited": "p1", "nodes": [{"id": "p1", "x": 0, "y": 0}, {"id": "p2", "x": 1, "y": 0, "frontier": True}],
                       "edges": [["p1", "p2"]]}}
    base.update(changes)
    return json.dumps(base)


@pytest.mark.parametrize("payload, field, words", [
    (observation(seq="three"), "seq", "integer"),
    (observation(seq=True), "seq", "integer"),
    (observation(detections=[{"label": "cone", "x": "far", "y": 0}]), "detections[0].x", "number"),
    (observation(detections=[{"label": "  ", "x": 1, "y": 0}]), "detections[0].label", "must be a label"),
    (observation(detections=[{"label": "cone", "x": 1, "y": 0, "sigma": [0.1, -1]}]), "detections[0].sigma[1]", "positive"),
    (observation(odometry={"dx": 1, "dy": 0}), "odometry.dtheta", "required"),
    (observation(schema="langmap.map/1"), "schema", "expected"),
    (observation(places={"visited": "p9", "nodes": [], "edges": []}), "places.visited", "p9"),
    (observation(places={"nodes": [{"id": "a", "x": 0, "y": 0}], "edges": [["a", "b"]]}), "places.edges[0]", "'b'"),
    (observation().replace('"dx": 1.0', '"dx": NaN'), "odometry.dx", "finite"),
    (observation().replace('"stamp": 1.5', '"stamp": Infinity'), "stamp", "finite"),
])
def test_invalid_observation_names_the_field(payload, field, words):
    with pytest.raises(WireError) as err:
        m.Observation.from_json(payload)
    assert err.value.field == field
    assert words in str(err.value)


def test_annotation_refs_must_exist():
    payload = {"schema": "langmap.annotations/1", "command_id": "c1",
               "entities": [{"ref": "e0", "label": "hydrant"}],
               "relations": [{"relation": "behind", "figure": "e0", "ground": "e7"}]}
    with pytest.raises(WireError, match="relations\\[0\\].ground"):
        m.Annotations.from_dict(payload)


def test_distribution_weights_must_sum_to_one():
    payload = {"schema": "langmap.map/1", "seq": 1, "observation_seq": 0, "stamp": 0, "ess": 1,
               "robot": {"x": 0, "y": 0, "theta": 0}, "particles": [{"weight": 0.3}, {"weight": 0.3}]}
    with pytest.raises(WireError, match="particles: weights must sum to 1"):
        m.MapDistribution.from_dict(payload)


@pytest.mark.parametrize("payload, words", [
    (b"\xff\xfe not utf-8", "UTF-8"),
    (b"{not json", "not JSON"),
    (b"[1, 2]", "JSON object"),
    (b"x" * (MAX_PAYLOAD_BYTES + 1), "exceeds"),
    (b"[" * 100_000, "nested too deeply"),
])
def test_garbage_payloads_are_refused(payload, words):
    with pytest.raises(WireError, match=words):
        m.Observation.from_json(payload)


def test_command_accepts_text_or_json():
    assert m.Command.from_payload(b"go to the hydrant") == m.Command(text="go to the hydrant")
    assert m.Command.from_payload('{"text": "go", "id": "c9"}') == m.Command(text="go", id="c9")
    with pytest.raises(WireError, match="text"):
        m.Command.from_payload(b"   ")
    with pytest.raises(WireError, match="text"):
        m.Command.from_payload("go " * 1000)


def test_unknown_fields_are_ignored_for_forward_compatibility():
    data = json.loads(observation())
    data["battery"] = 0.9
    assert m.Observation.from_dict(data).seq == 3


def test_encoding_refuses_non_finite_numbers():
    action = m.Action(command_id="c", sdc_index=0, kind="stop", cost=math.nan)
    with pytest.raises(WireError, match="non-finite"):
        action.to_json()


def test_parse_json_keeps_nan_for_the_decoder_to_name():
    assert math.isnan(parse_json('{"a": NaN}')["a"])


def test_wire_errors_survive_pickling_for_worker_pools():
    import pickle

    error = pickle.loads(pickle.dumps(WireError("detections[0].x", "must be a number")))
    assert (error.field, error.reason, str(error)) == ("detections[0].x", "must be a number", "detections[0].x: must be a number")


def parse_with(**sdc) -> dict:
    return {"schema": "langmap.parse/1", "command_id": "c1", "text": "go", "sdcs": [{"verb": "go", **sdc}],
            "annotations": {"schema": "langmap.annotations/1", "command_id": "c1"}}


def test_the_clause_fields_people_add_round_trip():
    payload = parse_with(landmark="door", ordinal=2, side="left", distance={"value": 5, "unit": "m"},
                         constraints=[{"relation": "into", "landmark": "kitchen", "negated": True}],
                         mode="covertly", heading="back",
                         verifications=[{"relation": "past", "landmark": "couch", "side": "right"},
                                        {"relation": "in", "landmark": "concrete floor"}])
    sdc = m.Parse.from_dict(payload).sdcs[0]
    assert (sdc.ordinal, sdc.side, sdc.distance, sdc.mode, sdc.heading) == (2, "left", m.Distance(5.0, "m"), "covertly", "back")
    assert sdc.constraints == [m.PathConstraint(relation="into", landmark="kitchen", negated=True)]
    assert sdc.verifications == [m.Verification("past", "couch", "right"), m.Verification("in", "concrete floor")]
    assert m.Parse.from_json(m.Parse.from_dict(payload).to_json()) == m.Parse.from_dict(payload)


@pytest.mark.parametrize("sdc, field", [
    ({"ordinal": 0}, "sdcs[0].ordinal"), ({"ordinal": 1.5}, "sdcs[0].ordinal"), ({"ordinal": True}, "sdcs[0].ordinal"),
    ({"side": "up"}, "sdcs[0].side"), ({"distance": {"value": -1, "unit": "m"}}, "sdcs[0].distance.value"),
    ({"distance": {"value": 2, "unit": "furlong"}}, "sdcs[0].distance.unit"),
    ({"distance": {"value": float("nan"), "unit": "m"}}, "sdcs[0].distance.value"),
    ({"mode": "slowly"}, "sdcs[0].mode"), ({"heading": "up"}, "sdcs[0].heading"),
    ({"constraints": [{"landmark": "kitchen"}]}, "sdcs[0].constraints[0].relation"),
    ({"constraints": [{"relation": "into", "negated": "yes"}]}, "sdcs[0].constraints[0].negated"),
    ({"verifications": [{"relation": "near", "landmark": "couch"}]}, "sdcs[0].verifications[0].relation"),
    ({"verifications": [{"relation": "past"}]}, "sdcs[0].verifications[0].landmark"),
    ({"verifications": [{"relation": "past", "landmark": "couch", "side": "up"}]}, "sdcs[0].verifications[0].side"),
    ({"verifications": [{"relation": "see", "landmark": "lamp"}] * 17}, "sdcs[0].verifications"),
])
def test_bad_clause_fields_are_refused_naming_the_field(sdc, field):
    with pytest.raises(WireError) as err:
        m.Parse.from_dict(parse_with(**sdc))
    assert err.value.field == field


@pytest.mark.parametrize("heading", [float("inf"), 7.0, "left"])
def test_a_final_heading_must_be_an_angle(heading):
    action = {"schema": "langmap.action/1", "command_id": "c1", "sdc_index": 0, "kind": "stop", "final_heading": heading}
    with pytest.raises(WireError) as err:
        m.Action.from_dict(action)
    assert err.value.field == "final_heading"
