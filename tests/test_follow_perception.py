"""`bench perception` and the detector flags of `bench table7.4`: a perfect detector gives the
runs it gave before the flags, whatever the mapper is told; the sweep's table and goal line."""

import argparse
import hashlib
import json

from bridge.cli import main
from policy.experiments import perception
from policy.experiments.table7 import hydrant_trials, run_trial
from policy.runs.record import reached


def flags(**kw):
    return argparse.Namespace(**{"seed": 0, "model": None, "max_steps": None, "miss_rate": None, "false_rate": None,
                                 "confusion": None, "no_detector_model": False, **kw})


def test_zero_rates_give_the_runs_of_a_perfect_detector_with_the_model_on_or_off():
    plain, = hydrant_trials("1H2C", 3.0, "behind", 1, False, argparse.Namespace(seed=2, model=None, max_steps=None))
    zero, = hydrant_trials("1H2C", 3.0, "behind", 1, False, flags(seed=2, miss_rate=0.0, false_rate=0.0))
    off, = hydrant_trials("1H2C", 3.0, "behind", 1, False, flags(seed=2, miss_rate=0.0, no_detector_model=True))
    assert zero.faults == (("false_rate", 0.0), ("miss_rate", 0.0)) and not off.detector_model
    def seen(run):  # what the run did, without its name (each episode gets its own command id) or wall time
        return (run.end_event, run.end_pose, run.distance, reached(run),
                [(s.action.kind, s.action.target, s.action.path, s.action.cost, s.pose) for s in run.steps])

    results = [seen(run_trial(t)) for t in (plain, zero, off)]
    assert results[0] == results[1] == results[2]


# perfect-detector runs (rates zero, model on) digested at 9ddf74b, before observed space went soft
# and looked-through hypotheses were placed again for a detector that misses
PINNED_PERFECT = {("2H1C", 5.0, "nearest", 1): "3b8e26bd488e65541e7097a55d0f02841dca5050d9c6cb6b8ff5e3f69d91c16c",
                  ("1H1C", 3.0, None, 0): "ca48eebdb384f67abbde4ddac8ec72ff209263d9a83febb4c3780782589c530b"}


def digest(run) -> str:
    """A run's actions, costs and poses, floats at 9 significant digits (round-off is no other run)."""
    def num(values):
        return [float(f"{x:.9g}") for x in values]

    seen = [run.end_event, num(run.end_pose), float(f"{run.distance:.9g}"), bool(reached(run)),
            [[s.action.kind, s.action.target, s.action.path, float(f"{s.action.cost:.9g}"), num(s.pose)]
             for s in run.steps]]
    return hashlib.sha256(json.dumps(seen).encode()).hexdigest()


def test_zero_rates_give_the_runs_they_gave_before_the_mapper_expected_misses():
    for (world, rng, relation, seed), pinned in PINNED_PERFECT.items():
        trial, = hydrant_trials(world, rng, relation, 1, False, flags(seed=seed, miss_rate=0.0, false_rate=0.0))
        assert digest(run_trial(trial)) == pinned, (world, relation)


def test_faults_reach_the_trials():
    trial, = hydrant_trials("1H1C", 3.0, None, 1, False, flags(miss_rate=0.3, false_rate=0.2))
    assert dict(trial.faults) == {"miss_rate": 0.3, "false_rate": 0.2} and trial.detector_model
    groups = perception.cell_trials(0.1, 0.05, False, flags(runs=2))
    assert list(groups) == perception.row_names()
    assert all(len(ts) == 2 and dict(t.faults) == {"miss_rate": 0.1, "false_rate": 0.05} and not t.detector_model
               for ts in groups.values() for t in ts)
    assert perception.cells([0.0, 0.2], [0.0, 0.05]) == [(0.0, 0.0, True), (0.0, 0.05, True), (0.0, 0.05, False),
                                                          (0.2, 0.0, True), (0.2, 0.0, False), (0.2, 0.05, True),
                                                          (0.2, 0.05, False)]


def summary(success, distance=10.0):
    return {"runs": 10, "success": success, "distance": [distance, 1.0], "decisions": [5.0, 1.0], "crashed": []}


def test_the_table_and_the_goal_line():
    names = perception.row_names()
    result = {"cells": [{"miss_rate": m, "false_rate": f, "detector_model": on,
                         "rows": {n: summary(s) for n in names}}
                        for m, f, on, s in ((0.0, 0.0, True, 90.0), (0.2, 0.05, True, 87.0),
                                            (0.2, 0.05, False, 70.0))]}
    result["cells"][1]["rows"][names[3]] = summary(80.0)
    args = flags(runs=10, miss_rates=[0.0, 0.2], false_rates=[0.05])
    result["cells"].append({"miss_rate": 0.0, "false_rate": 0.05, "detector_model": True,
                            "rows": {n: summary(None) for n in names}})
    result["cells"].append({"miss_rate": 0.0, "false_rate": 0.05, "detector_model": False,
                            "rows": {n: summary(None) for n in names}})
    text = perception.format_sweep(result, args)
    assert "87/70" in text and "80/70" in text
    assert f"largest drop from the perfect detector is 10.0 points ({names[3]})" in text
    assert "within 5 points: no" in text and "+17" in text


def test_the_perception_bench_refuses_nonsense(capsys):
    assert main(["bench", "perception", "--miss-rates", "1.5"]) == 2
    assert main(["bench", "table7.4", "--miss-rate", "-0.1"]) == 2
    assert "--miss-rate" in capsys.readouterr().err


def test_the_perception_bench_runs_a_cell(capsys):
    assert main(["bench", "perception", "--runs", "1", "--miss-rates", "0.3", "--false-rates", "0.2",
                 "--jobs", "1", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert [(c["miss_rate"], c["false_rate"], c["detector_model"]) for c in result["cells"]] == \
        [(0.3, 0.2, True), (0.3, 0.2, False)]
    assert all(set(c["rows"]) == set(perception.row_names()) for c in result["cells"])


def looks(run):
    """The steps that looked again from where the robot stood (policy/confirmation.py)."""
    return [s for s in run.steps if s.action.kind != "stop" and list(s.action.path) == [s.action.target]]


def test_a_perfect_detector_never_looks_again_and_a_false_hydrant_is_looked_at():
    perfect, = hydrant_trials("1H1C", 3.0, None, 1, False, flags(seed=7))
    assert not looks(run_trial(perfect))
    faulty, = hydrant_trials("1H1C", 3.0, None, 1, False, flags(seed=7, false_rate=0.05))
    run = run_trial(faulty)
    assert looks(run) and all(s.action.final_heading is not None for s in looks(run))


def test_the_picture_follows_a_run_with_a_miss_and_a_false_detection(tmp_path):
    from policy.experiments.perception_picture import draw
    path = tmp_path / "perception.png"
    said = draw(str(path))
    assert said.startswith("run seed ") and "false" in said and path.stat().st_size > 10_000
