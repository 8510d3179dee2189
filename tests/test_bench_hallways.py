"""`langmap bench hallways` (policy/experiments/hallways.py): its scoring, its baselines, its seeds, its run."""

import json
import math

import pytest
import yaml

from bridge.cli import main
from policy.experiments import hallways
from policy.learning.corpus import load_corpus

# a corridor of places 1.5 m apart along y = 0; the direction ends at "d" facing north
WORLD = {
    "name": "corridor",
    "robot": {"x": 0.0, "y": 0.0, "theta": 0.0},
    "objects": [{"id": "easel1", "label": "easel", "x": 4.5, "y": 1.0}],
    "places": {"nodes": {"a": [0, 0], "b": [1.5, 0], "c": [3, 0], "d": [4.5, 0], "e": [6, 0], "f": [7.5, 0]},
               "edges": [["a", "b"], ["b", "c"], ["c", "d"], ["d", "e"], ["e", "f"]]},
}


@pytest.fixture
def corpus(tmp_path):
    (tmp_path / "corridor.yaml").write_text(yaml.safe_dump(WORLD), encoding="utf-8")
    path = tmp_path / "corridor.corpus.yaml"
    directions = [{"id": "face", "text": "Go to the easel. Face it.", "path": ["a", "b", "c", "d"],
                   "goal": {"x": 4.5, "y": 0.0, "heading": math.pi / 2}},
                  {"id": "here", "text": "stop here", "path": ["a"]}]
    path.write_text(yaml.safe_dump({"world": "corridor.yaml", "directions": directions}), encoding="utf-8")
    return load_corpus(path)


def test_success_is_within_one_place_and_heading_counts_only_when_named(corpus):
    face, here = corpus.directions
    tolerance = math.radians(45)
    next_place = hallways.stopped_at(corpus, face, (6.0, 0.0, math.pi / 2))     # "e": 1.5 m, one place on
    assert next_place.near_last_place and hallways.faced(next_place, tolerance)
    two_on = hallways.stopped_at(corpus, face, (7.5, 0.0, math.pi / 2))         # "f": two places on, 3 m
    assert not hallways.succeeded(two_on) and two_on.error == pytest.approx(3.0)
    wrong_way = hallways.stopped_at(corpus, face, (4.5, 0.0, 0.0))
    assert hallways.succeeded(wrong_way) and not hallways.faced(wrong_way, tolerance)
    assert wrong_way.heading_error == pytest.approx(math.pi / 2)
    anyway = hallways.stopped_at(corpus, here, (0.0, 0.0, 2.0))                   # no goal heading: any will do
    assert anyway.heading_error is None and hallways.faced(anyway, tolerance)


def test_the_baselines_score_where_they_stop(corpus):
    face, here = hallways.stop_at_once([corpus])
    assert not hallways.succeeded(face) and face.error == pytest.approx(4.5)
    assert hallways.succeeded(here) and here.distance == 0.0
    table = hallways.row([[r] for r in (face, here)], math.radians(45))
    assert table["success_rate"] == 0.5 and table["multi_sentence"] == 1 and table["multi_sentence_success_rate"] == 0
    # random: 6 places × 4 headings; "face" succeeds at c, d, e (one place either side), facing north at one heading
    face_random, here_random = hallways.random_destination([corpus])
    assert len(face_random) == 24
    random_row = hallways.row([face_random], math.radians(45))
    assert random_row["success_rate"] == pytest.approx(3 / 6)
    assert random_row["heading_success_rate"] == pytest.approx(3 / 24)
    assert hallways.row([here_random], math.radians(45))["success_rate"] == pytest.approx(2 / 6)


def test_the_hand_written_draw_spreads_over_the_three_worlds():
    drawn = hallways.handwritten(6)
    assert [c.world.name for c in drawn] == ["hallways-s901", "hallways-s902", "hallways-s903"]
    assert sum(len(c.directions) for c in drawn) == 6
    assert sum(len(c.directions) for c in hallways.handwritten(100)) == 66


@pytest.mark.parametrize("flags, named", [
    (["--train-seed", "900", "--train-worlds", "3"], "hand-written"),
    (["--train-seed", "1100"], "--test-seed"),
    (["--test-seed", "902"], "hand-written"),
    (["--iterations", "0"], "--iterations"),
    (["--heading-tolerance", "0"], "--heading-tolerance"),
])
def test_seeds_that_meet_and_nonsense_counts_are_refused(flags, named, capsys):
    assert main(["bench", "hallways", *flags, "--quiet"]) == 2
    assert named in capsys.readouterr().err


def test_a_small_bench_trains_follows_and_reports_every_row(tmp_path, capsys):
    model = tmp_path / "halls.json"
    assert main(["bench", "hallways", "--train-worlds", "1", "--train-directions", "3", "--iterations", "1",
                 "--test-worlds", "1", "--test-directions", "1", "--handwritten", "1", "--max-decisions", "4",
                 "--particles", "5", "--jobs", "1", "--json", "--save-model", str(model),
                 "--configs", "ours", "known-map", "stop", "random"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["training"]["sdcs"] > 0 and model.exists()
    assert list(report["test_sets"]) == ["generated s1100-s1100", "hand-written (1 of 66)"]
    for rows in report["test_sets"].values():
        assert list(rows) == ["ours", "known-map", "stop", "random"]
        assert all(r["directions"] == 1 and 0 <= r["success_rate"] <= 1 for r in rows.values())
        assert rows["stop"]["success_rate"] == 0                   # no test direction ends where it starts
