"""Training starts each clause facing where the previous one left the robot, turns in place included
(policy/learning/training.py `clause_starts`, corpus `headings` and `goal.heading`)."""

import math

import pytest

import language
from policy.learning.corpus import CorpusError
from policy.learning.training import sdc_tasks
from tests.ell_world import corpus


def starts(loaded):
    return [(t.segment[0], t.world.robot[2]) for t in sdc_tasks([loaded], language.read)]


def test_a_turn_in_place_starts_the_next_clause_facing_its_way(tmp_path):
    loaded = corpus(tmp_path, id="t", text="Go to the end of the hall, then turn left. Then go to the chair.",
                    path=["a", "b", "c", "c", "d", "e"], segments=[[0, 2], [2, 3], [3, 5]])
    (p0, h0), (p1, h1), (p2, h2) = starts(loaded)
    assert (p0, p1, p2) == ("a", "c", "c")
    assert h0 == pytest.approx(0.0)
    assert h1 == pytest.approx(0.0)                  # "turn left" starts facing along the last move, east
    assert h2 == pytest.approx(math.pi / 2)          # the chair clause starts after the turn: north


def test_a_face_clause_ends_at_the_demonstrated_heading(tmp_path):
    loaded = corpus(tmp_path, id="t", text="Go to the end of the hall. Face the chair. Then turn right.",
                    path=["a", "b", "c", "c", "c"], segments=[[0, 2], [2, 3], [3, 4]],
                    headings=[0.0, 1.5707963, -0.0], goal={"x": 3, "y": 0, "heading": 0.0})
    assert [h for _, h in starts(loaded)] == pytest.approx([0.0, 0.0, math.pi / 2])
    assert loaded.directions[0].headings == pytest.approx([0.0, math.pi / 2, 0.0])
    assert loaded.directions[0].goal_heading == 0.0


@pytest.mark.parametrize("field, value, named", [
    ("headings", ["east"], "directions[0].headings"),
    ("goal", {"x": 3, "y": 0, "heading": "north"}, "directions[0].goal.heading"),
    ("goal", {"x": 3}, "directions[0].goal"),
])
def test_bad_headings_are_refused_naming_the_field(tmp_path, field, value, named):
    with pytest.raises(CorpusError, match=named.replace("[", r"\[").replace("]", r"\]")):
        corpus(tmp_path, id="t", text="go to the chair", path=["a", "b"], **{field: value})
