"""language.read: annotations and behaviors (thesis §5.2) and refusal of bad input."""

import pytest

from bridge.messages import Annotations, Parse
from bridge.schema import WireError
from language import read


def _annotations(text):
    a = read(text, "c1").annotations
    return ([(e.ref, e.label, e.kind) for e in a.entities],
            [(r.relation, r.figure, r.ground) for r in a.relations])


def test_hydrant_behind_the_cone_exists_and_is_the_goal():
    assert _annotations("go to the hydrant behind the cone") == (
        [("e0", "hydrant", "object"), ("e1", "cone", "object")],
        [("behind", "e0", "e1"), ("to", "e0", None)])


def test_nearest_is_a_relation_between_hydrant_and_cone():
    assert _annotations("go to the hydrant nearest to the cone")[1] == [("nearest", "e0", "e1"), ("to", "e0", None)]


def test_kitchen_down_the_hallway_are_regions():
    assert _annotations("go to the kitchen that is down the hallway") == (
        [("e0", "kitchen", "region"), ("e1", "hallway", "region")],
        [("down", "e0", "e1"), ("to", "e0", None)])


def test_a_bare_goal_is_one_entity_and_its_goal_relation():
    assert _annotations("go to the hydrant") == ([("e0", "hydrant", "object")], [("to", "e0", None)])


def test_plain_turns_imply_no_entities():
    parse = read("turn right, then turn left", "c1")
    assert parse.annotations.entities == [] and parse.annotations.relations == []
    assert [b.action for b in parse.behaviors] == ["turn right", "turn left"]
    assert [(c.kind, c.relation) for c in parse.behaviors[0].constraints] == [("heading", "right")]


def test_every_landmark_mention_is_an_entity_in_order():
    ents, rels = _annotations("go past the kitchen that is down the hall and then turn right towards the doors")
    assert ents == [("e0", "kitchen", "region"), ("e1", "hall", "region"), ("e2", "door", "object")]
    assert rels == [("down", "e0", "e1"), ("past", "e0", None), ("towards", "e2", None)]


def test_behaviors_carry_the_relation_as_a_path_goal_or_heading_constraint():
    parse = read("go past the elevator, go straight towards the sofa, go to the desk", "c1")
    kinds = [[(c.kind, c.relation, c.landmark) for c in b.constraints] for b in parse.behaviors]
    assert kinds == [[("path", "past", "elevator")],
                     [("heading", "straight", None), ("heading", "towards", "sofa")],
                     [("goal", "to", "desk")]]


def test_the_parse_round_trips_the_wire():
    parse = read("go to the door after the water fountain, turn right", "abc")
    again = Parse.from_json(parse.to_json())
    assert again == parse and again.command_id == "abc" and again.annotations.command_id == "abc"
    assert Annotations.from_json(parse.annotations.to_json()) == parse.annotations


@pytest.mark.parametrize("text, reason", [
    ("", "empty"), ("   \n\t ", "empty"), ("go to the door" * 80_000, "more than"),
    ("go to the \x00door", "control character"), ("go\x1b[31m to the door", "control character"),
    (b"go to the \xff\xfe door", "not UTF-8"), (42, "must be a string"),
])
def test_bad_input_is_refused_with_a_reason(text, reason):
    with pytest.raises(WireError) as err:
        read(text, "c1")
    assert err.value.field == "text" and reason in err.value.reason


@pytest.mark.parametrize("text", ["blah blah", "asdf qwerty zxcv", "geh zur Tür", "日本語のテキスト", "the the the"])
def test_nonsense_gives_an_empty_parse_with_a_reason(text):
    parse = read(text, "c1")
    assert parse.sdcs == [] and parse.annotations.entities == []
    assert any("no direction recognized" in w for w in parse.warnings)


def test_a_command_id_is_required():
    with pytest.raises(ValueError):
        read("go to the door", "")
