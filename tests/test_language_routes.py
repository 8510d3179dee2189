"""Route instructions as people write them in buildings and outdoors: facing down a hall, moving
away from a thing, turning so a thing is behind you, clock positions, texting, "you've gone too
far", counts "down" a hall, "the one with", going back the way you came."""

import pytest

from bridge.messages import SDC, Distance, PathConstraint, Verification
from bridge.schema import WireError
from language import parse, read
from language.gold import GOLD_DIR, load_gold
from language.sdc import read_sdcs

ROUTES = load_gold(GOLD_DIR / "routes.yaml")  # the development set; heldout_routes.yaml is only benchmarked


@pytest.mark.parametrize("gold", ROUTES, ids=[f"{g.group}-{i}" for i, g in enumerate(ROUTES)])
def test_route_direction_parses_to_its_gold(gold):
    assert gold.view(parse(gold.text)) == gold.view(gold.sdcs)


@pytest.mark.parametrize("text", ["face down the hall", "Face along the hall.", "look down the hall"])
def test_facing_down_a_hall_faces_the_hall(text):
    assert parse(text) == [SDC("face", "towards", "hall")]


def test_going_down_a_hall_still_goes_down_it():
    assert parse("go down the hall") == [SDC("go", "down", "hall")]


@pytest.mark.parametrize("text, sdcs", [
    ("go away from the lamp", [SDC("go", constraints=[PathConstraint("near", "lamp", None, True)])]),
    ("walk away from the sofa to the chair",
     [SDC("go", "to", "chair", constraints=[PathConstraint("near", "sofa", None, True)])]),
    ("Go away from the easel and turn left",
     [SDC("go", constraints=[PathConstraint("near", "easel", None, True)]), SDC("turn left", heading="left")]),
    ("face away from the window", [SDC("face", "away from", "window")]),
])
def test_away_from_a_thing_avoids_it_when_moving_and_faces_off_it_when_facing(text, sdcs):
    assert parse(text) == sdcs


def test_away_from_nothing_warns_and_is_no_landmark():
    reading = read_sdcs("go away from")
    assert reading.sdcs == [SDC("go")]
    assert any("away from" in w for w in reading.warnings)


@pytest.mark.parametrize("text", ["Turn so that the easel is behind you.", "turn so the easel is at your back"])
def test_turning_so_a_thing_is_behind_you_faces_away_from_it(text):
    assert parse(text) == [SDC("face", "away from", "easel")]


def test_being_told_what_you_face_with_nothing_before_is_a_face_and_after_a_move_confirms_it():
    assert parse("You should be facing the sofa.") == [SDC("face", "towards", "sofa")]
    assert parse("Go to the end of the hall. You should be facing the sofa.") == [
        SDC("go", "at the end of", "hall", verifications=[Verification("see", "sofa")])]


@pytest.mark.parametrize("clock, side", [("1", "right"), ("3", "right"), ("five", "right"), ("7", "left"),
                                         ("9", "left"), ("eleven", "left")])
def test_a_clock_position_is_a_side(clock, side):
    assert parse(f"the printer is on your {clock} o'clock") == [SDC("go", "to", "printer", side=side)]


def test_twelve_o_clock_is_ahead_and_never_a_landmark():
    assert parse("the desk is at your 12 o'clock") == [SDC("go", "to", "desk")]
    assert all("clock" not in (s.landmark or "") + (s.nav_landmark or "") for s in parse("go to your 12 o'clock"))


def test_texting_u_and_ur_are_you_and_your_and_a_u_turn_turns_around():
    assert parse("u go past the kitchen") == [SDC("go", "past", "kitchen")]
    assert parse("the copier is on ur left") == [SDC("go", "to", "copier", side="left")]
    assert parse("make a u turn") == [SDC("turn around", heading="back")]


@pytest.mark.parametrize("text", ["Walk down the corridor. If you reach the exit you've gone too far.",
                                  "walk down the corridor, if u hit the exit u went too far"])
def test_gone_too_far_keeps_the_clause_before_short_of_it(text):
    assert parse(text) == [SDC("go", "down", "corridor", constraints=[PathConstraint("past", "exit", None, True)])]


def test_an_if_clause_that_is_not_too_far_is_not_a_constraint():
    assert all(not s.constraints for s in parse("go down the hall, if you reach the exit turn left"))


@pytest.mark.parametrize("text, sdc", [
    ("Go to the third door down.", SDC("go", "to", "door", ordinal=3)),
    ("The lab is the second door down on the left.", SDC("go", "to", "door", ordinal=2, side="left")),
    ("go to the second door down the hall", SDC("go", "to", "door", "down", "hall", ordinal=2)),
])
def test_a_count_down_the_hall_is_an_ordinal_and_down_a_named_hall_stays(text, sdc):
    assert parse(text) == [sdc]


def test_the_one_with_a_thing_confirms_where_the_clause_goes():
    assert parse("Make your way to the cafe. It's the one with the green door.") == [
        SDC("go", "to", "cafe", verifications=[Verification("at", "green door")])]
    labels = [e.label for e in read("Go to the cafe. It's the one with the green door.", "c").annotations.entities]
    assert labels == ["cafe"]


@pytest.mark.parametrize("text, sdcs", [
    ("go back the way you came", [SDC("turn around", heading="back")]),
    ("Go back the way you came to the lobby.", [SDC("turn around", heading="back"), SDC("go", "to", "lobby")]),
    ("Turn around and go back the way you came to the lobby.",
     [SDC("turn around", heading="back"), SDC("go", "to", "lobby")]),
    ("go back the way you came for 10 meters",
     [SDC("turn around", heading="back"), SDC("go", distance=Distance(10.0, "m"))]),
])
def test_going_back_the_way_you_came_turns_around_once_then_moves(text, sdcs):
    assert parse(text) == sdcs


def test_nonsense_keeps_its_clear_error_and_nothing_to_follow():
    with pytest.raises(WireError):
        parse("   ")
    reading = read_sdcs("u ur o'clock")
    assert reading.sdcs == [] and any("nothing to follow" in w for w in reading.warnings)


def test_a_time_is_no_distance_and_never_a_landmark():
    reading = read_sdcs("go straight for about 5 minutes")
    assert reading.sdcs == [SDC("go straight")]
    assert any("5 minutes" in w for w in reading.warnings)
    assert parse("walk 5 meters") == [SDC("go", distance=Distance(5.0, "m"))]


@pytest.mark.parametrize("text, sdc", [
    ("You'll see the restrooms straight ahead.", SDC("go", "to", "restroom")),
    ("go to the door right after the fountain", SDC("go", "to", "door", "after", "fountain")),
    ("It's the last door on the left.", SDC("go", "to", "door", ordinal=-1, side="left")),
    ("The room you're looking for is at the very end of the hall.", SDC("go", "to", "room", "at the end of", "hall")),
])
def test_what_only_says_where_a_landmark_is_is_not_part_of_its_name(text, sdc):
    assert parse(text) == [sdc]


@pytest.mark.parametrize("text, constraint", [
    ("go down the hall, if you reach the gym, you've gone too far", PathConstraint("past", "gym", None, True)),
    ("go down the hall, if you reach the gym then you've gone too far", PathConstraint("past", "gym", None, True)),
    ("go down the hall. If you see the pool you went the wrong way.", PathConstraint("near", "pool", None, True)),
])
def test_a_bound_said_across_a_comma_or_then_is_one_clause(text, constraint):
    assert parse(text) == [SDC("go", "down", "hall", constraints=[constraint])]


def test_a_verb_after_a_landmark_with_no_comma_starts_a_clause():
    assert parse("after the bathrooms take your 1st right") == [
        SDC("go", "past", "bathroom"), SDC("turn right", ordinal=1, heading="right")]


def test_a_street_is_walked_on_and_turned_onto():
    assert parse("walk on Main Street for two blocks, then make a right on Oak Ave") == [
        SDC("go", "down", "main street", distance=Distance(2.0, "block")), SDC("turn right", "to", "oak ave")]


@pytest.mark.parametrize("text", ["bear slightly left", "make a sharp left", "take a slight left", "hang a hard left"])
def test_how_sharp_a_turn_is_leaves_the_turn(text):
    assert parse(text) == [SDC("turn left", heading="left")]


def test_a_landmark_alone_after_and_is_passed_as_the_one_before_but_a_verb_after_and_is_its_own_clause():
    assert parse("go past the big tree and the bench") == [SDC("go", "past", "big tree"), SDC("go", "past", "bench")]
    assert parse("go past the big tree and turn left") == [SDC("go", "past", "big tree"),
                                                             SDC("turn left", heading="left")]
    assert [s.landmark for s in parse("go to the big tree and the bench")] == ["big tree"]   # one goal, not two


def test_coming_out_of_a_place_is_a_precondition_and_that_is_it_closes_quietly():
    assert parse("When you come out of the elevator, go left") == [SDC("go", "out of", "elevator"),
                                                                 SDC("turn left", heading="left")]
    reading = read_sdcs("Keep walking till you see a red door on your left, thats it.")
    assert reading.sdcs == [SDC("go", "to", "red door", side="left")]
    assert not any("that is it" in w for w in reading.warnings)


def test_across_a_place_goes_through_it_and_across_from_stays_a_relation():
    assert parse("Go diagonally across the lobby to the elevators.") == [SDC("go", "through", "lobby"),
                                                                       SDC("go", "to", "elevator")]
    assert parse("the meeting room is across from the kitchen") == [SDC("go", "to", "meeting room", "across from",
                                                                        "kitchen")]
    assert parse("take the stairs using the elevator")[0].constraints == [PathConstraint("through", "elevator")]


@pytest.mark.parametrize("text, sdcs", [
    ("go straight 2 blocks turn left", [SDC("go straight", distance=Distance(2.0, "block")),
                                        SDC("turn left", heading="left")]),
    ("Walk a few steps forward", [SDC("go straight", distance=Distance(2.25, "m"))]),
    ("walk a block", [SDC("go", distance=Distance(1.0, "block"))]),
    ("Follow this road for about a mile.", [SDC("go", "down", "road", distance=Distance(1609.34, "m"))]),
    ("The lounge is to the left of the elevators as you come out.", [SDC("go", "to", "lounge", "left of",
                                                                         "elevator")]),
    ("Go out the back door and the shed is straight ahead of you.", [SDC("go", "out of", "back door"),
                                                                     SDC("go", "to", "shed")]),
])
def test_what_is_not_a_thing_never_becomes_part_of_a_landmark(text, sdcs):
    assert parse(text) == sdcs


def test_its_said_for_it_is_and_a_u_ey_turns_around():
    assert parse("hang a u-ey, and its the first door") == [SDC("turn around", heading="back"),
                                                            SDC("go", "to", "door", ordinal=1)]
    assert parse("go to its door") == [SDC("go", "to", "door")]


def test_getting_off_and_looking_out_for():
    assert parse("Go right when you get off the elevator.") == [SDC("go", "out of", "elevator"),
                                                              SDC("turn right", heading="right")]
    assert parse("keep an eye out for the blue door") == [SDC("go", "to", "blue door")]
    assert read_sdcs("Go straight, you can't miss it.").warnings == []


@pytest.mark.parametrize("amount", ["5 minutes", "a minute", "a few minutes"])
def test_a_time_is_no_distance_and_no_landmark_however_it_is_counted(amount):
    p = read(f"go straight for {amount}", "t")
    assert p.sdcs == [SDC("go straight")]
    assert any(f"time '{amount}'" in w for w in p.warnings)
