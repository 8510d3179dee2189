"""Route instructions in the style of MacMahon's SAIL corpus: remarks that confirm the way
(`verifications`), turns said with what they face, counted moves, parenthetical constraints
(docs/contracts.md, "What a clause carries")."""

import pytest

from bridge.messages import SDC, Distance, PathConstraint, Verification
from language import parse, read
from language.gold import GOLD_DIR, load_gold

SAIL = load_gold(GOLD_DIR / "sail.yaml")  # the development set; heldout_sail.yaml is only benchmarked


@pytest.mark.parametrize("gold", SAIL, ids=[f"{g.group}-{i}" for i, g in enumerate(SAIL)])
def test_sail_direction_parses_to_its_gold(gold):
    assert gold.view(parse(gold.text)) == gold.view(gold.sdcs)


@pytest.mark.parametrize("remark, verification", [
    ("You'll pass a couch on your right.", Verification("past", "couch", "right")),
    ("There is a bench on your left along the way.", Verification("past", "bench", "left")),
    ("You should see a fish picture.", Verification("see", "fish picture")),
    ("The lamp should be on your left.", Verification("at", "lamp", "left")),
    ("The floor there is black stones.", Verification("in", "black stone floor")),
    ("The floor there is brick floor.", Verification("in", "brick floor")),
    ("It's the hall with the flowered carpet.", Verification("in", "flowered carpet")),
    ("It's the hallway with the fish picture.", Verification("past", "fish picture")),
    ("That hall has bricks.", Verification("in", "brick")),
    ("You are at position 4.", Verification("at", "position 4")),
])
def test_a_remark_after_a_clause_that_ends_somewhere_confirms_it(remark, verification):
    sdcs = parse(f"Go to the end of the hall. {remark}")
    assert len(sdcs) == 1
    assert (sdcs[0].relation, sdcs[0].landmark) == ("at the end of", "hall")
    assert sdcs[0].verifications == [verification]


def test_a_remark_confirms_the_clause_just_before_it_not_the_next():
    sdcs = parse("Take the second left. You'll pass a lamp on your right. Then go to the easel.")
    assert [s.verifications for s in sdcs] == [[Verification("past", "lamp", "right")], []]
    assert sdcs[1] == SDC("go", "to", "easel")


@pytest.mark.parametrize("text, clause", [
    ("You will pass the elevators on your right.", SDC("go", "past", "elevator", side="right")),
    ("Go straight ahead. You'll pass a copier on your left.", SDC("go", "past", "copier", side="left")),
])
def test_a_remark_that_alone_says_how_far_is_a_clause(text, clause):
    assert parse(text)[-1] == clause


def test_what_is_there_without_being_on_the_way_is_where_to_go():
    assert parse("Go down the hall. There is a printer on your left.")[-1] == SDC("go", "to", "printer", side="left")
    assert parse("Go down the hall; you'll see the printer on your right.")[-1].landmark == "printer"


def test_remarks_are_not_annotated_as_things_to_go_to():
    labels = [e.label for e in read("Go to the easel. You'll pass a couch on your right.", "c").annotations.entities]
    assert labels == ["easel"]


@pytest.mark.parametrize("text, sdcs", [
    ("Turn so that the lamp is on your right.", [SDC("face", "towards", "lamp", side="right")]),
    ("turn so the easel is in front of you", [SDC("face", "towards", "easel")]),
    ("Turn so you are looking down the brick hall.", [SDC("face", "towards", "brick hall")]),
    ("Turn around so you face the other way.", [SDC("turn around", heading="back")]),
    ("Turn so that you face the other way.", [SDC("turn around", heading="back")]),
    ("Turn left, so that you are facing the elevators.", [SDC("turn left", heading="left"),
                                                          SDC("face", "towards", "elevator")]),
])
def test_a_turn_said_with_what_it_faces_is_one_face(text, sdcs):
    assert parse(text) == sdcs


def test_a_move_said_n_times_counts_segments_and_a_turn_said_twice_turns_twice():
    assert parse("walk forward twice") == [SDC("go straight", distance=Distance(2.0, "segment"))]
    assert parse("move forward once") == [SDC("go straight", distance=Distance(1.0, "segment"))]
    assert parse("turn left twice") == [SDC("turn left", heading="left")] * 2
    assert parse("go to the door twice") == [SDC("go", "to", "door")] * 2


def test_a_parenthesis_sets_off_a_constraint_and_the_end_is_described_not_named():
    sdc, = parse("Go to the end of the hall where it meets another hall (don't turn into the brick hall).")
    assert (sdc.relation, sdc.landmark) == ("at the end of", "hall")
    assert sdc.constraints == [PathConstraint("into", "brick hall", None, True)]


def test_look_at_faces():
    assert parse("Look at the sofa.") == [SDC("face", "towards", "sofa")]


def test_a_confirming_remark_warns_of_nothing_and_one_read_as_a_clause_keeps_its_warnings():
    from language.sdc import read_sdcs
    confirmed = read_sdcs("Go to the octagon carpet. This is position 6.")
    assert confirmed.sdcs[0].verifications == [Verification("at", "position 6")] and confirmed.warnings == []
    unplaced = read_sdcs("That hall has flowered carpet.")
    assert unplaced.sdcs == [] and any("that hall has flowered carpet" in w for w in unplaced.warnings)


def test_being_told_what_is_ahead_after_a_turn_confirms_it():
    sdcs = parse("Turn left. You should be facing the lamp.")
    assert sdcs == [SDC("turn left", heading="left", verifications=[Verification("see", "lamp")])]


@pytest.mark.parametrize("text", ["Go down the pink hallway until you get to the end.",
                                  "Go down the pink hallway. Keep going until you reach the end."])
def test_until_the_end_with_nothing_named_ends_what_was_gone_down(text):
    assert parse(text) == [SDC("go", "down", "pink hallway"), SDC("go", "at the end of", "pink hallway")]


def test_until_the_end_of_nothing_gone_down_names_no_landmark():
    assert parse("go straight until you reach the end") == [SDC("go straight")]
