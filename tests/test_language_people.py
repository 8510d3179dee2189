"""What people add to directions: ordinals, distances, sides, path constraints, modes, headings
(docs/contracts.md, "What a clause carries"; thesis Ch. 8 Table 8.1 and Fig. 8.3)."""

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bridge.messages import SDC, Distance, Parse, PathConstraint
from bridge.schema import WireError
from language import parse, read
from language.gold import GOLD_DIR, load_gold

PEOPLE = load_gold(GOLD_DIR / "people.yaml")  # the development set; heldout_people.yaml is only benchmarked


def one(text: str) -> SDC:
    sdcs = parse(text)
    assert len(sdcs) == 1, sdcs
    return sdcs[0]


@pytest.mark.parametrize("gold", PEOPLE, ids=[f"{g.group}-{i}" for i, g in enumerate(PEOPLE)])
def test_people_direction_parses_to_its_gold(gold):
    assert gold.view(parse(gold.text)) == gold.view(gold.sdcs)


@pytest.mark.parametrize("text, ordinal", [
    ("go to the second door", 2), ("go to the 2nd door", 2), ("enter the third room", 3), ("go to the 10th door", 10),
    ("go to the last door", -1), ("go to the final door", -1), ("go to the next door", 1),
    ("go to the first door", 1), ("go past three doors", 3), ("walk past the first two offices", 2),
])
def test_ordinals_count_the_landmark(text, ordinal):
    sdc = one(text)
    assert sdc.ordinal == ordinal and sdc.landmark in ("door", "room", "office")


def test_an_ordinal_on_its_own_stands_for_the_last_landmark():
    sdcs = parse("go past the first intersection and turn right at the second one")
    assert [(s.landmark, s.ordinal) for s in sdcs] == [("intersection", 1), ("intersection", 2), (None, None)]
    assert parse("walk past the first two offices and enter the third")[1] == SDC("go", "to", "office", ordinal=3)


@pytest.mark.parametrize("text, verb, ordinal", [
    ("take the second left", "turn left", 2), ("take your next right", "turn right", 1),
    ("make the first right", "turn right", 1),
])
def test_an_ordinal_turn_is_a_turn_not_a_landmark(text, verb, ordinal):
    assert one(text) == SDC(verb, ordinal=ordinal, heading=verb.split()[1])


@pytest.mark.parametrize("text, distance", [
    ("walk 5 meters forward", Distance(5.0, "m")), ("go forward 5m", Distance(5.0, "m")),
    ("go five metres", Distance(5.0, "m")), ("go 2.5 meters", Distance(2.5, "m")),
    ("go ten feet", Distance(3.05, "m")), ("go forward 10ft", Distance(3.05, "m")),
    ("go twenty five feet", Distance(7.62, "m")), ("go 20 yards", Distance(18.29, "m")),
    ("go straight two blocks", Distance(2.0, "block")), ("go forward a block", Distance(1.0, "block")),
    ("go forward one segment", Distance(1.0, "segment")), ("walk three intersections", Distance(3.0, "intersection")),
    ("go two doors down", Distance(2.0, "door")), ("go down two halls", Distance(2.0, "hall")),
    ("go for about 10 feet", Distance(3.05, "m")), ("continue for another 2 segments", Distance(2.0, "segment")),
])
def test_distances_in_metres_or_counted(text, distance):
    sdc = one(text)
    assert sdc.distance == distance and sdc.landmark is None and sdc.relation is None


@pytest.mark.parametrize("text", ["go forward one segment", "go two blocks", "walk 5 meters", "go down a block",
                                  "move three segments forward", "go 2 blocks and then 3 segments"])
def test_distances_never_become_landmarks(text):
    parse_ = read(text, "c")
    assert all(s.landmark is None and s.distance is not None for s in parse_.sdcs)
    assert parse_.annotations.entities == []


def test_a_distance_keeps_the_landmark_it_leads_to():
    assert one("go forward one segment to the grassy hall") == SDC(
        "go straight", "to", "grassy hall", distance=Distance(1.0, "segment"))
    assert one("go down the hall about 30 feet") == SDC("go", "down", "hall", distance=Distance(9.14, "m"))


@pytest.mark.parametrize("text, side", [
    ("go to the door on your left", "left"), ("go to the door on the right side", "right"),
    ("go through the door to your right", "right"), ("enter the office on your left hand side", "left"),
    ("walk towards the left door", "left"), ("the bathroom is on your right", "right"),
    ("on your left you will see the kitchen", "left"),
])
def test_sides_are_the_side_of_the_path_the_landmark_is_on(text, side):
    sdc = one(text)
    assert sdc.side == side and sdc.landmark in ("door", "office", "bathroom", "kitchen")


def test_a_side_phrase_gives_way_to_a_longer_relation():
    assert one("go to the box to the left of the door") == SDC("go", "to", "box", "left of", "door")


@pytest.mark.parametrize("text, constraint", [
    ("don't go into the kitchen", PathConstraint("into", "kitchen", None, True)),
    ("do not go through the kitchen", PathConstraint("through", "kitchen", None, True)),
    ("never pass the elevator", PathConstraint("past", "elevator", None, True)),
    ("never enter the server room", PathConstraint("into", "server room", None, True)),
    ("avoid the stairs", PathConstraint("near", "stair", None, True)),
    ("avoid going through the lobby", PathConstraint("through", "lobby", None, True)),
    ("stay out of the garden", PathConstraint("into", "garden", None, True)),
    ("keep away from the windows", PathConstraint("near", "window", None, True)),
    ("stay to the left of the building", PathConstraint("left of", "building", "left", False)),
    ("keep right of the car", PathConstraint("right of", "car", "right", False)),
    ("keep the building on your left", PathConstraint("right of", "building", "right", False)),
    ("go around the truck", PathConstraint("around", "truck", None, False)),
    ("walk along the wall", PathConstraint("along", "wall", None, False)),
    ("hug the fence", PathConstraint("along", "fence", None, False)),
])
def test_a_constraint_alone_is_one_clause_that_carries_it(text, constraint):
    assert one(text) == SDC("go", constraints=[constraint])


def test_along_a_region_is_down_it_not_a_constraint():
    assert one("walk along the corridor") == SDC("go", "down", "corridor")


@pytest.mark.parametrize("text, goal", [
    ("stay left of the building; go to the car", "car"),               # the next clause
    ("don't go into the kitchen, go to the lab", "lab"),
    ("go to the lab. don't go into the kitchen", "lab"),               # last: the one before
    ("go to the lab, but don't go into the kitchen", "lab"),           # "but": the one before
    ("go to the lab without going into the kitchen", "lab"),           # said with it
    ("without going into the kitchen, go to the lab", "lab"),
])
def test_a_constraint_joins_a_clause_that_moves(text, goal):
    sdc = one(text)
    assert sdc.landmark == goal and len(sdc.constraints) == 1 and sdc.constraints[0].landmark in ("building", "kitchen")


def test_a_constraint_said_with_a_clause_stays_in_its_sentence():
    sdcs = parse("go to the door. walk to the lab, staying left of the desk")
    assert sdcs[0].constraints == [] and sdcs[1].constraints == [PathConstraint("left of", "desk", "left")]
    sdcs = parse("go to the door, but avoid the stairs, then go to the lab")
    assert sdcs[0].constraints == [PathConstraint("near", "stair", None, True)] and sdcs[1].constraints == []


@pytest.mark.parametrize("text, mode", [
    ("go quickly to the car", "quickly"), ("go to the car fast", "quickly"), ("hurry to the car", "quickly"),
    ("go to the car as fast as you can", "quickly"), ("rush over to the car", "quickly"),
    ("navigate covertly to the car", "covertly"), ("sneak over to the car", "covertly"),
    ("move stealthily to the car", "covertly"), ("go to the car without being seen", "covertly"),
    ("carefully approach the car", "carefully"), ("go slowly to the car", "carefully"),
    ("quickly, go to the car", "quickly"),
])
def test_modes(text, mode):
    assert one(text) == SDC("go", "to", "car", mode=mode)


def test_two_modes_in_a_clause_keep_the_first_and_say_so():
    parse_ = read("quickly sneak to the car", "c")
    assert parse_.sdcs[0].mode == "quickly" and any("'covertly'" in w or "'sneak'" in w for w in parse_.warnings)


@pytest.mark.parametrize("text, sdc", [
    ("turn left", SDC("turn left", heading="left")), ("take a right", SDC("turn right", heading="right")),
    ("go left", SDC("turn left", heading="left")), ("turn around", SDC("turn around", heading="back")),
    ("make a u-turn", SDC("turn around", heading="back")), ("turn 180 degrees", SDC("turn around", heading="back")),
    ("turn 90 degrees to the left", SDC("turn left", heading="left")),
    ("turn left to the sofa", SDC("turn left", "to", "sofa")),
    ("face the easel", SDC("face", "towards", "easel")), ("turn to face the easel", SDC("face", "towards", "easel")),
])
def test_headings_of_turns_without_a_landmark(text, sdc):
    assert one(text) == sdc


def test_turn_at_the_end_of_the_hall_goes_there_first():
    assert parse("turn left at the end of the hall") == [SDC("go", "at the end of", "hall"),
                                                        SDC("turn left", heading="left")]
    assert parse("turn right when the corridor ends") == [SDC("go", "at the end of", "corridor"),
                                                         SDC("turn right", heading="right")]


@pytest.mark.parametrize("text, landmark, nav", [
    ("go down the blue-tiled hall", "blue tiled hall", None), ("go to the hall with the fish picture", "hall", "fish picture"),
    ("go down the hallway with the brick floor", "hallway", "brick floor"),
    ("stop at the picture of the eiffel tower", "eiffel tower picture", None),
    ("go to the grassy hall", "grassy hall", None),
])
def test_floors_and_pictures_keep_their_modifiers(text, landmark, nav):
    sdc = one(text)
    assert (sdc.landmark, sdc.nav_landmark) == (landmark, nav)


def test_floors_and_carpets_are_regions():
    kinds = {e.label: e.kind for e in read("go down the hallway with the brick floor to the green carpet", "c")
             .annotations.entities}
    assert kinds == {"hallway": "region", "brick floor": "region", "green carpet": "region"}


TABLE_8_1 = [  # thesis Table 8.1, and Fig. 8.3's sentence
    "Navigate quickly to a car that is near the fire hydrant.",
    "Navigate quickly to the building that is near the traffic barrel.",
    "Stay to the left of the building; navigate quickly to a traffic barrel that is to the back of the building.",
    "Stay to the right of the car; navigate quickly to a traffic barrel that is behind the car.",
    "Stay to the left of the building; navigate quickly to a fire hydrant that is to the left of the building",
    "Stay to the right of the car; navigate covertly to the right of the building that is behind the car.",
    "navigate covertly to a traffic barrel behind the building while staying left of the building",
]


@pytest.mark.parametrize("text", TABLE_8_1)
def test_table_8_1_commands_give_goal_goal_constraint_action_constraint_and_mode(text):
    """One clause each: the goal landmark with its goal constraint as navigation relation, the
    action constraints, the mode (the gold of each is in people.yaml)."""
    gold = {g.text: g for g in PEOPLE}[text]
    [sdc] = parse(text)
    assert gold.matches([sdc])
    assert sdc.landmark and sdc.nav_relation and sdc.mode
    assert all(c.side == c.relation.split()[0] and not c.negated for c in sdc.constraints)


@pytest.mark.parametrize("text, sdc", [
    ("keep left of the car", SDC("go", constraints=[PathConstraint("left of", "car", "left")])),
    ("sneak over to the barrel", SDC("go", "to", "barrel", mode="covertly")),
    ("hurry to the hydrant near the gas pump", SDC("go", "to", "hydrant", "near", "gas pump", mode="quickly")),
    ("go around the building to the car", SDC("go", "to", "car", constraints=[PathConstraint("around", "building")])),
])
def test_chapter_8_paraphrases(text, sdc):
    assert parse(text) == [sdc]


def test_an_avoided_landmark_is_no_entity_and_a_kept_one_is_no_goal():
    ann = read("don't go into the kitchen, go to the lab", "c").annotations
    assert [e.label for e in ann.entities] == ["lab"] and [(r.relation, r.ground) for r in ann.relations] == [("to", None)]
    ann = read("stay left of the building and go to the car", "c").annotations
    labels = {e.ref: e.label for e in ann.entities}
    assert sorted(labels.values()) == ["building", "car"]
    assert [labels[r.figure] for r in ann.relations] == ["car"]      # only the car is a goal
    ann = read("navigate to a barrel behind the building while staying left of the building", "c").annotations
    assert [e.label for e in ann.entities] == ["barrel", "building"]  # the building is named once


@pytest.mark.parametrize("text, named", [
    ("go to the door and then frobnicate the widget", "frobnicate the widget"),
    ("do not turn left", "do not turn left"),
    ("go 20000 meters", "20000 meters"),
    ("go to the 150th door", "150"),
    ("go to the end", "'the end'"),
    ("go to the door after the second fountain", "ordinal 2 of the navigation landmark 'fountain'"),
    ("go 5 meters and 3 meters", None),
])
def test_what_cannot_be_placed_is_named_in_a_warning(text, named):
    parse_ = read(text, "c")
    if named is None:
        assert parse_.warnings == [] and parse_.sdcs
    else:
        assert any(named in w for w in parse_.warnings), parse_.warnings


def test_a_distance_alone_is_a_move_and_a_second_one_in_a_clause_is_named():
    assert parse("turn left, then two more blocks") == [SDC("turn left", heading="left"),
                                                       SDC("go", distance=Distance(2.0, "block"))]
    parse_ = read("go 5 meters for 3 meters", "c")
    assert parse_.sdcs == [SDC("go", distance=Distance(5.0, "m"))]
    assert any("second distance '3 meters'" in w for w in parse_.warnings)


def test_misspelt_keywords_are_corrected_and_said_but_landmarks_are_not():
    parse_ = read("trun left at teh secnd door", "c")
    assert parse_.sdcs == [SDC("go", "to", "door", ordinal=2), SDC("turn left", heading="left")]
    assert {"read 'trun' as 'turn'", "read 'teh' as 'the'", "read 'secnd' as 'second'"} <= set(parse_.warnings)
    assert one("go to the flurbometer near the trashcan") == SDC("go", "to", "flurbometer", "near", "trashcan")


def test_a_long_text_is_refused_and_changes_nothing():
    with pytest.raises(WireError) as err:
        read("go to the second door on your left and " * 80, "c")
    assert err.value.field == "text" and "more than" in err.value.reason
    assert parse("go to the second door on your left") == [SDC("go", "to", "door", ordinal=2, side="left")]


WORDS = ("go to the door near turn left right , and that is past kitchen at twice two until you see please "
         "don't avoid without staying keep stay left of around along wall the second last next one it is are on "
         "your 5 meters feet blocks segment 180 degrees end ends hall with picture of fish quickly sneak covertly "
         "face 3rd first . ; but while take a couple of there you will be when till hallway through intersection "
         "never enter pass by 20000 150th with having hug via").split()


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(WORDS), min_size=1, max_size=25))
def test_any_mix_of_the_new_phrases_parses_to_valid_clauses(words):
    parse_ = read(" ".join(words), "fuzz")
    assert Parse.from_json(parse_.to_json()) == parse_
    assert parse_.sdcs or parse_.warnings
    for sdc in parse_.sdcs:
        assert sdc.verb is not None
        assert (sdc.relation is None) == (sdc.landmark is None)
        assert (sdc.nav_relation is None) == (sdc.nav_landmark is None)
        assert sdc.heading is None or sdc.landmark is None


# ------------------------------------------------------------------ how people say where a hall goes


@pytest.mark.parametrize("text, sdcs", [
    ("go all the way down the grassy hall", [SDC("go", "down", "grassy hall")]),
    ("go all the way up the wood floor, then turn right",
     [SDC("go", "down", "wood floor"), SDC("turn right", heading="right")]),
    ("walk all the way to the kitchen", [SDC("go", "to", "kitchen")]),
])
def test_all_the_way_only_stresses_wherever_it_stands(text, sdcs):
    assert parse(text) == sdcs


@pytest.mark.parametrize("text, landmark, ordinal", [
    ("The chair is position 4", "chair", 4), ("the lab is number 3", "lab", 3), ("the office is number 12.", "office", 12),
])
def test_a_described_landmark_at_a_numbered_position_is_the_nth_one(text, landmark, ordinal):
    assert one(text) == SDC("go", "to", landmark, ordinal=ordinal)


def test_what_ends_is_the_hall_followed_not_the_crossing_after_it():
    sdcs = parse("Head down the grassy hall, cross the intersection, and keep going until it dead-ends.")
    assert sdcs == [SDC("go", "down", "grassy hall"), SDC("go", "through", "intersection"),
                    SDC("go", "at the end of", "grassy hall")]
    assert parse("follow the brick hallway until it ends")[-1] == SDC("go", "at the end of", "brick hallway")


@pytest.mark.parametrize("text, sdcs", [
    ("Keep going until you can't go any further. Hang a right.", [SDC("go"), SDC("turn right", heading="right")]),
    ("follow the flowers as far as it goes", [SDC("go", "down", "flower")]),
])
def test_going_as_far_as_it_goes_is_going_to_the_end(text, sdcs):
    parse_ = read(text, "c")
    assert parse_.sdcs == sdcs and not any("further" in w or "can" in w.split("'")[1] for w in parse_.warnings)


def test_a_floor_that_turns_to_brick_is_the_brick_floor():
    assert parse("go straight until the floor turns to brick") == [SDC("go straight", "to", "brick floor")]
    assert one("walk on until the carpet changes to blue tiles").landmark == "blue tile"


def test_a_letter_junction_is_named_as_people_say_it():
    assert one("Go straight until you reach a T.") == SDC("go straight", "to", "t intersection")


@pytest.mark.parametrize("text, sdc", [
    ("Continue east to the coat rack.", SDC("go", "to", "coat rack")),
    ("head north down the blue hall", SDC("go", "down", "blue hall")),
])
def test_a_compass_direction_after_the_verb_is_dropped_and_said(text, sdc):
    parse_ = read(text, "c")
    assert parse_.sdcs == [sdc] and any("compass direction" in w for w in parse_.warnings)
    assert one("go to the east stairwell").landmark == "east stairwell"


@pytest.mark.parametrize("text, sdcs", [
    ("follow the brick floor around the corner", [SDC("go", "down", "brick floor")]),
    ("the bathroom is around the corner", [SDC("go", "to", "bathroom")]),
    ("go along the wood floor, around the bend, to the sofa", [SDC("go", "down", "wood floor"), SDC("go", "to", "sofa")]),
])
def test_around_the_corner_is_a_bend_in_the_path_not_a_constraint(text, sdcs):
    parse_ = read(text, "c")
    assert parse_.sdcs == sdcs and any("says how the path bends" in w for w in parse_.warnings)
    assert one("go around the building to the car").constraints == [PathConstraint("around", "building")]


def test_a_right_turn_with_an_ordinal_is_a_turn_not_a_landmark():
    assert one("Take the first right turn.") == SDC("turn right", ordinal=1, heading="right")


@pytest.mark.parametrize("text, landmark", [
    ("orient yourself towards the hall with the green carpet", "hall"),
    ("look down the blue hall", "blue hall"), ("you are looking at the easel", "easel"),
])
def test_looking_down_a_hall_or_orienting_towards_it_faces_it(text, landmark):
    sdc = one(text)
    assert (sdc.verb, sdc.relation, sdc.landmark) == ("face", "towards", landmark)


@pytest.mark.parametrize("text, landmark, nav", [
    ("go to the copy room, which is across from the stairwell", "copy room", ("across from", "stairwell")),
    ("go to the kitchen, which is down the hall", "kitchen", ("down", "hall")),
    ("walk to the lab, located next to the elevators", "lab", ("next to", "elevator")),
])
def test_a_relative_clause_after_a_comma_still_describes_its_landmark(text, landmark, nav):
    sdc = one(text)
    assert (sdc.landmark, (sdc.nav_relation, sdc.nav_landmark)) == (landmark, nav)


@pytest.mark.parametrize("text", ["keep going till you hit the windows", "go until you come to the windows",
                                  "walk till you get to the windows", "go on till the windows"])
def test_till_and_until_phrasings_go_to_their_landmark(text):
    sdc = one(text)
    assert (sdc.relation, sdc.landmark) == ("to", "window")


@pytest.mark.parametrize("text, landmark", [("head towards the kitchen but don't go in", "kitchen"),
                                            ("go past the lab but do not enter", "lab")])
def test_do_not_go_in_said_after_a_landmark_keeps_the_path_out_of_it(text, landmark):
    sdc = one(text)
    assert sdc.landmark == landmark and sdc.constraints == [PathConstraint("into", landmark, None, True)]


@pytest.mark.parametrize("text, landmarks", [
    ("walk until you reach the end of the corridor, where you'll find the lab", ["corridor", "lab"]),
    ("walk down the hall and you will see the kitchen on your left", ["hall", "kitchen"]),
])
def test_what_you_will_find_there_is_where_to_go(text, landmarks):
    sdcs = parse(text)
    assert [s.landmark for s in sdcs] == landmarks and sdcs[-1].relation == "to"


def test_what_the_listener_does_after_a_landmark_is_not_part_of_it():
    sdc = one("go through the first door you see")
    assert (sdc.relation, sdc.landmark, sdc.ordinal) == ("through", "door", 1)
