"""The thesis' simulated experiments: trials, statistics, tables and the Fig 7.9 plot."""

import json
from types import SimpleNamespace

from bridge.cli import main
from bridge.messages import Action
from policy.experiments.table7 import (THESIS_TABLE_7_4, Crash, format_7_4, hydrant_trials, make_world, plot_sweep,
                                       run_trial, summarize)
from policy.runs.record import Run, Step, goal_error, reached


def test_runs_cycle_over_ten_environments_with_their_own_noise_seeds():
    args = SimpleNamespace(seed=5, model=None, max_steps=None)
    trials = hydrant_trials("2H1C", 5.0, "nearest", 23, False, args)
    assert [t.env_seed for t in trials[:12]] == [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 5, 6]
    assert len({t.run_seed for t in trials}) == 23
    assert trials[0].text == "go to the hydrant nearest to the cone"
    world = make_world(trials[0])
    assert world.sensor.range == 5.0 and world.goal.object.startswith("hydrant")
    assert make_world(trials[10]).raw == world.raw  # same environment, another run


def test_a_trial_is_scored_against_the_intended_hydrant():
    args = SimpleNamespace(seed=0, model=None, max_steps=None)
    known, = hydrant_trials("1H1C", 10.0, "behind", 1, True, args)
    result = run_trial(known)
    hydrant = next(o for o in make_world(known).objects if o.id == make_world(known).goal.object)
    assert result.goal == (hydrant.x, hydrant.y) and result.goal_region is None
    assert result.end_event == "arrived" and reached(result) is (goal_error(result) <= 1.5)
    assert result.distance > 0 and result.decisions >= 2
    assert all(s.distribution is None for s in result.steps)  # what crosses the pool is light


def finished(end_event, distance, decisions, end=(0.0, 0.0, 0.0)):
    """A scored run that ended at `end`, its goal at the origin."""
    steps = [Step(Action("c", 0, "explore", target="p", path=["p"])) for _ in range(decisions - 1)]
    return Run("go", "c", steps=steps + [Step(Action("c", 0, "stop"))], end_event=end_event, end_pose=end,
               distance=distance, goal=(0.0, 0.0))


def test_summaries_and_the_table_put_ours_beside_the_thesis(tmp_path):
    runs = [finished("arrived", 10.0, 4), finished("gave_up", 20.0, 8)]
    s = summarize(runs)
    assert s == {"runs": 2, "success": 50.0, "distance": [15.0, 5.0], "decisions": [6.0, 2.0], "crashed": []}
    row = THESIS_TABLE_7_4[-1]
    result = {"runs": 2, "rows": [{"world": row.world, "range": row.range, "relation": row.relation, "ours": s,
                                   "known": s, "thesis": {"success_known": 100.0, "success_ours": 46.2,
                                                          "distance_known": [9.2, 1.5], "distance_ours": [12.1, 5.8]}}]}
    table = format_7_4(result)
    assert "2H1C" in table and "nearest" in table and "46.2" in table and "15.0 ± 5.0" in table
    crashed = summarize(runs + [Crash("w run seed 3", "ValueError: boom")])
    assert crashed["success"] == 33.3 and crashed["distance"] == [15.0, 5.0]  # a crash fails, and has no distance
    result["rows"][0]["ours"] = crashed
    assert "1 run(s) raised an error" in format_7_4(result) and "w run seed 3: ValueError: boom" in format_7_4(result)
    points = [{"world": w, "relation": r, "range": rng, "ours": s, "known": s}
              for w, r in (("1H1C", "behind"), ("2H1C", "nearest")) for rng in (2.0, 5.0)]
    plot_sweep(points, tmp_path / "sweep.png")
    assert (tmp_path / "sweep.png").read_bytes().startswith(b"\x89PNG")


def test_table_7_5_compares_known_map_with_and_without_language(capsys):
    assert main(["bench", "table7.5", "--runs", "1", "--jobs", "1", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert [r["algorithm"] for r in result["rows"]] == ["known map", "with language", "without language"]
    for r in result["rows"]:
        assert r["runs"] == 1 and r["distance"][0] > 0 and r["decisions"][0] >= 1
        assert r["thesis"]["distance"][0] > 0


def test_benches_refuse_nonsense_counts(capsys):
    assert main(["bench", "table7.4", "--runs", "0"]) == 2
    assert "--runs" in capsys.readouterr().err
