"""`langmap bench language`: scoring against gold, on known right and wrong fixtures."""

import json

from bridge.cli import main
from language.bench import score
from language.gold import ALL_FIELDS, GoldDirection, sdc_from_gold


def _gold(text, *sdcs):
    return GoldDirection("t", text, tuple(sdc_from_gold(s) for s in sdcs))


def test_scores_count_fields_and_exact_match():
    gold = [
        _gold("go to the door", "go | to | door"),                        # right
        _gold("go to the door", "go | to | window"),                      # landmark wrong
        _gold("turn left, turn right", "turn left", "turn right", "turn left"),  # one SDC missing
    ]
    s = score("t", gold, tuned=False)
    assert s.directions == 3 and s.sdcs == 5
    assert s.exact == 1 / 3 and s.count == 2 / 3
    # slots: 1 + 1 + 3; the missing third SDC is wrong in every field
    assert s.fields["verb"] == 4 / 5 and s.fields["landmark"] == 3 / 5 and s.fields["nav_landmark"] == 4 / 5
    assert [m["text"] for m in s.misses] == ["go to the door", "turn left, turn right"]


def test_extra_sdcs_count_against_every_field():
    s = score("t", [_gold("turn left, turn right", "turn left")], tuned=True)
    assert s.fields["verb"] == 0.5 and s.exact == 0.0 and s.count == 0.0


def test_bad_input_in_a_fixture_scores_as_no_sdcs():
    s = score("t", [_gold("   ")], tuned=True)
    assert s.exact == 1.0


def test_the_command_reports_every_set_including_held_out(capsys):
    assert main(["bench", "language", "--json"]) == 0
    sets = {s["name"]: s for s in json.loads(capsys.readouterr().out)["sets"]}
    assert set(sets) == {"corpus", "user", "held-out", "held-out-late", "people", "held-out-people", "sail",
                         "held-out-sail", "routes", "held-out-routes"}
    assert sets["held-out-sail"]["tuned"] is False and sets["sail"]["tuned"] is True
    assert sets["held-out-routes"]["tuned"] is False and sets["held-out-routes"]["directions"] >= 25
    assert sets["routes"]["tuned"] is True
    assert sets["sail"]["fields"]["verifications"] is not None
    assert sets["held-out"]["tuned"] is False and sets["corpus"]["directions"] == 65
    assert sets["held-out-people"]["tuned"] is False and sets["held-out-people"]["directions"] >= 40
    assert sets["people"]["tuned"] is True and sets["people"]["directions"] >= 80
    assert sets["corpus"]["exact"] == 1.0
    assert sets["corpus"]["fields"]["ordinal"] is None and sets["people"]["fields"]["ordinal"] is not None
    assert all(0.0 <= v <= 1.0 for s in sets.values() for v in s["fields"].values() if v is not None)


def test_only_annotated_fields_are_scored():
    five = GoldDirection("t", "go to the second door", (sdc_from_gold("go | to | door"),))
    every = GoldDirection("t", "go to the second door", (sdc_from_gold("go | to | door"),), ALL_FIELDS)
    assert score("t", [five], tuned=True).exact == 1.0
    wrong = score("t", [every], tuned=True)
    assert wrong.exact == 0.0 and wrong.fields["ordinal"] == 0.0 and wrong.fields["landmark"] == 1.0
    right = GoldDirection("t", "go to the second door", (sdc_from_gold("go | to | door | ordinal=2"),), ALL_FIELDS)
    assert score("t", [right], tuned=True).exact == 1.0
