"""The compact gold format: the thesis' five fields by position, what people add as keyed parts."""

import pytest

from bridge.messages import SDC, Distance, PathConstraint, Verification
from language.gold import ALL_FIELDS, FIELDS, GOLD_DIR, UTTERANCES, load_gold, load_utterances, sdc_from_gold


def test_a_five_field_line_reads_as_before():
    assert sdc_from_gold("go | to | door | after | water fountain") == SDC("go", "to", "door", "after", "water fountain")
    assert sdc_from_gold("turn left") == SDC("turn left")
    assert sdc_from_gold("go |  | door") == SDC("go", None, "door")


def test_keyed_parts_fill_the_new_fields():
    sdc = sdc_from_gold("go | to | door | ordinal=2 | side=left | mode=carefully | heading=back")
    assert (sdc.landmark, sdc.ordinal, sdc.side, sdc.mode, sdc.heading) == ("door", 2, "left", "carefully", "back")
    assert sdc_from_gold("go | to | door | ordinal=last").ordinal == -1
    assert sdc_from_gold("go straight | distance=3.05 m").distance == Distance(3.05, "m")
    assert sdc_from_gold("go | distance=2 block").distance == Distance(2.0, "block")


def test_constraints_are_repeatable_parts_with_negation_and_side():
    sdc = sdc_from_gold("go | to | car | constraint=left of, building, left | constraint=not into, kitchen")
    assert sdc.constraints == [PathConstraint("left of", "building", "left", False),
                               PathConstraint("into", "kitchen", None, True)]


def test_verifications_are_repeatable_parts_with_an_optional_side():
    sdc = sdc_from_gold("go | to | easel | verify=past, couch, right | verify=in, concrete floor")
    assert sdc.verifications == [Verification("past", "couch", "right"), Verification("in", "concrete floor")]
    assert sdc.constraints == []


@pytest.mark.parametrize("line, named", [
    ("go | to | door | after | fountain | extra", "more than 5 fields"),
    ("go | to | door | colour=red", "'colour=red' is not one of"),
    ("go | side=up", "sdc.side"),
    ("go | distance=3 miles", "sdc.distance.unit"),
    ("go | distance=far m", "distance='far m'"),
    ("go | ordinal=0", "sdc.ordinal"),
    ("go | ordinal=two", "ordinal='two'"),
    ("go | to | door | ordinal=2 | ordinal=3", "ordinal given twice"),
    ("go | constraint=", "constraint=''"),
    ("go | constraint=near, a, left, b", "constraint="),
    ("go | verify=couch", "verify='couch'"),
    ("go | verify=near, couch", "sdc.verifications[0].relation"),
    ("go | verify=past, couch, up", "sdc.verifications[0].side"),
])
def test_a_malformed_line_is_refused_naming_the_part(line, named):
    with pytest.raises(ValueError) as err:
        sdc_from_gold(line)
    assert named in str(err.value) and line in str(err.value)


def test_a_file_annotates_five_fields_unless_it_says_all(tmp_path):
    five, every = tmp_path / "five.yaml", tmp_path / "all.yaml"
    five.write_text('basic:\n  - text: "go to the door"\n    sdcs: ["go | to | door"]\n')
    every.write_text('annotates: all\ndirections:\n  - text: "turn left"\n    sdcs: ["turn left | heading=left"]\n')
    assert load_gold(five)[0].fields == FIELDS
    loaded = load_gold(every)
    assert loaded[0].fields == ALL_FIELDS and loaded[0].sdcs == (SDC("turn left", heading="left"),)
    every.write_text('annotates: some\ndirections: []\n')
    with pytest.raises(ValueError, match="annotates"):
        load_gold(every)


def test_a_five_field_gold_ignores_the_new_fields_and_an_all_field_gold_does_not():
    five = load_gold(GOLD_DIR / "user.yaml")[0]
    parsed = [SDC(s.verb, s.relation, s.landmark, s.nav_relation, s.nav_landmark, heading="left") for s in five.sdcs]
    assert five.matches(parsed)
    every = load_gold(GOLD_DIR / "heldout_people.yaml")[0]
    assert every.matches(list(every.sdcs))
    assert not every.matches([SDC(s.verb, s.relation, s.landmark) for s in every.sdcs])


def test_every_shipped_gold_file_loads():
    files = sorted(GOLD_DIR.glob("*.yaml"))
    assert {f.name for f in files} >= {"corpus.yaml", "user.yaml", "heldout.yaml", "heldout_late.yaml",
                                       "heldout_people.yaml", "sail.yaml", "heldout_sail.yaml",
                                       "heldout_routes.yaml"}
    for f in files:
        assert (load_utterances(f)[1] if f.name == UTTERANCES else load_gold(f)), f
