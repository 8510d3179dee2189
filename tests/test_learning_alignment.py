"""Training aligns a direction's clauses to its demonstrated segments when the parse has another
count (policy/learning/training.py `aligned`): every direction trains, none is skipped."""

import math

import pytest

import language
from bridge.sim.worlds import hallway_directions, hallways
from bridge.sim.worlds.generate import write_pairs
from policy.learning.corpus import load_corpus
from policy.learning.training import aligned, sdc_tasks
from tests.ell_world import corpus

NORTH = math.pi / 2


def test_a_turn_at_the_end_of_a_move_shares_its_segment(tmp_path):
    loaded = corpus(tmp_path, id="t", text="Make a left at the next corner and go to the chair.",
                    path=["a", "b", "c", "d", "e"], segments=[[0, 2], [2, 4]], landmarks=[None, "chair1"],
                    headings=[NORTH, NORTH])
    tasks = sdc_tasks([loaded], language.read)
    assert [t.parse.sdcs[t.index].verb for t in tasks] == ["go", "turn left", "go"]
    assert [t.segment for t in tasks] == [["a", "b", "c"], ["c"], ["c", "d", "e"]]
    assert [t.world.robot[2] for t in tasks] == pytest.approx([0.0, 0.0, NORTH])   # the turn leaves it facing north
    assert [t.landmark for t in tasks] == [None, None, "chair"]


def test_one_clause_said_for_two_segments_spans_them(tmp_path):
    loaded = corpus(tmp_path, id="t", text="Go to the chair.", path=["a", "b", "c", "d", "e"],
                    segments=[[0, 2], [2, 4]], landmarks=[None, "chair1"])
    task, = sdc_tasks([loaded], language.read)
    assert task.segment == ["a", "b", "c", "d", "e"] and task.landmark == "chair"


def test_a_second_clause_about_the_same_move_stays_where_the_move_ends(tmp_path):
    loaded = corpus(tmp_path, id="t", text="Continue down the hall until it ends.", path=["a", "b", "c"],
                    segments=[[0, 2]], headings=[0.0])
    direction = loaded.directions[0]
    cut = aligned(direction, language.parse(direction.text), loaded.world)
    assert cut.segments == [(0, 2), (2, 2)] and cut.headings == [None, 0.0]


def test_a_direction_with_one_segment_per_clause_is_kept_as_demonstrated(tmp_path):
    loaded = corpus(tmp_path, id="t", text="Go to the end of the hall, then turn left.", path=["a", "b", "c", "c"],
                    segments=[[0, 2], [2, 3]])
    direction = loaded.directions[0]
    assert aligned(direction, language.parse(direction.text), loaded.world) is direction


def test_every_composed_hallway_direction_trains(tmp_path):
    corpora = [load_corpus(p) for p in write_pairs(tmp_path, [1000], 8, hallways, hallway_directions, quiet=True)]
    skipped: list[str] = []
    tasks = sdc_tasks(corpora, language.read, skipped)
    assert skipped == []
    assert len(tasks) == sum(len(language.parse(d.text)) for c in corpora for d in c.directions)
    for t in tasks:   # each clause's demonstration is a walk along the world's places
        assert all(b == a or b in t.world.places.neighbors[a] for a, b in zip(t.segment, t.segment[1:]))
