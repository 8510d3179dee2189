"""`langmap parse`: the table for people and the JSON of the issue's example."""

import json

from bridge.cli import main

EXAMPLE = "go to the door after the water fountain, turn right, go straight to the cabinet"


def test_json_has_three_sdcs_the_first_with_its_navigation_landmark(capsys):
    assert main(["parse", EXAMPLE, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["sdcs"]) == 3
    assert out["sdcs"][0] == {"verb": "go", "relation": "to", "landmark": "door",
                              "nav_relation": "after", "nav_landmark": "water fountain",
                              "ordinal": None, "distance": None, "side": None, "constraints": [],
                              "mode": None, "heading": None, "verifications": []}
    assert [e["label"] for e in out["annotations"]["entities"]] == ["door", "water fountain", "cabinet"]


def test_the_table_shows_one_row_per_sdc(capsys):
    assert main(["parse", "go", "past", "the", "kitchen", "that", "is", "down", "the", "hall"]) == 0
    out = capsys.readouterr().out
    assert "0  go    past      kitchen   down          hall" in out
    assert "e0 kitchen (region)" in out


def test_bad_input_exits_2_with_the_reason(capsys):
    assert main(["parse", "   "]) == 2
    assert "empty" in capsys.readouterr().err


def test_nonsense_exits_1_and_says_why(capsys):
    assert main(["parse", "blah blah"]) == 1
    assert "no direction recognized" in capsys.readouterr().out


def test_a_3000_character_direction_exits_2_naming_its_length(capsys):
    assert main(["parse", "go to the second door on your left " * 86]) == 2
    assert "3010 characters, more than the 2000 allowed" in capsys.readouterr().err


def test_the_table_shows_the_new_fields(capsys):
    assert main(["parse", "don't go into the kitchen, hurry to the second door on your left"]) == 0
    out = capsys.readouterr().out
    row = next(line for line in out.splitlines() if line.startswith("0 "))
    assert row.split() == ["0", "go", "to", "door", "-", "-", "2", "-", "left", "quickly", "-", "not", "into", "kitchen"]
