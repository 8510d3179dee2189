"""`langmap bench corpus` (Table 4.1): the §4.5.1 split and the flags that decide what is run."""

import argparse
from types import SimpleNamespace

import numpy as np
import pytest

from policy.experiments import table4


def pool_of(xs):
    """(corpus, direction) pairs whose directions start at x = xs."""
    return [(f"corpus-{i % 3}", SimpleNamespace(id=str(i), start=(x, 0.0, 0.0))) for i, x in enumerate(xs)]


def test_the_fixed_split_trains_on_the_left_half_and_tests_on_the_rest():
    xs = np.random.default_rng(3).uniform(0, 40, size=40)
    pool = pool_of(xs)
    train, test = table4.split(pool, "fixed", np.random.default_rng(0))
    assert len(train) == len(test) == 20
    assert max(d.start[0] for _, d in train) <= min(d.start[0] for _, d in test)
    assert {d.id for _, d in train}.isdisjoint(d.id for _, d in test)
    assert [p for p in pool if p in train] == train            # in pool order, as the corpora list them


def test_starts_tied_at_the_cut_still_give_halves():
    pool = pool_of([1.0, 5.0, 5.0, 5.0, 5.0, 9.0])
    train, test = table4.split(pool, "fixed", np.random.default_rng(0))
    assert [d.id for _, d in train] == ["0", "1", "2"] and [d.id for _, d in test] == ["3", "4", "5"]


def test_the_random_split_depends_on_the_seed_and_covers_the_pool():
    pool = pool_of(range(40))
    a = table4.split(pool, "random", np.random.default_rng(1))
    b = table4.split(pool, "random", np.random.default_rng(2))
    assert a != b and all(len(a[0]) == len(a[1]) == 20 for a in (a, b))
    assert sorted(d.id for _, d in a[0] + a[1]) == sorted(d.id for _, d in pool)


def parse(*argv):
    parser = argparse.ArgumentParser()
    table4.configure(parser, "corpus")
    return parser.parse_args(list(argv))


def test_the_test_runs_use_the_particles_asked_for(monkeypatch):
    seen = {}
    monkeypatch.setattr(table4, "train", lambda *a, **k: SimpleNamespace(model="trained"))

    def evaluate(test, model, radius, known_map, prior, seed, **kw):
        seen.update(kw, model=model)
        return []

    monkeypatch.setattr(table4, "evaluate", evaluate)
    monkeypatch.setattr(table4, "summary", lambda results: {"results": results})
    args = parse("--particles", "7")
    table4.run_config("full", [], [], [], args, None, None)
    assert seen["mapper_config"] == {"particles": 7} and seen["model"] == "trained"


def test_the_default_particles_are_the_training_rollouts():
    from policy.settings import settings
    assert parse().particles == int(settings("learning")["rollout_particles"])


@pytest.mark.parametrize("flag", ["--particles", "--iterations", "--trials"])
def test_a_count_below_one_is_refused(flag, capsys):
    assert table4.run(parse(flag, "0")) == 2
    assert flag.lstrip("-") in capsys.readouterr().err


def test_the_table_prints_each_rows_wall_time_beside_the_thesis():
    row = {"mean_error_m": 3.0, "mean_error_sd": 0.0, "success_rate": 0.8, "success_sd": 0.0, "trials": 1,
           "wall_time_s": 123.4}
    report = {"regime": "fixed", "directions": 40, "train": 20, "test": 20, "iterations": 16, "particles": 10,
              "radius_m": 5.0, "table": {"full": row}, "wall_time_s": 130.0}
    text = table4.format_table(report)
    assert "20 train, 20 test" in text and "10 map particles" in text
    full = next(line for line in text.splitlines() if line.startswith("full"))
    assert full.split()[1:4] == ["3.00", "80", "123"] and "2.63 m, 85%" in full


def test_a_trace_over_the_budget_is_not_kept_for_replay():
    """A known-map decision holds ~23,000 candidates' features: such traces are run again, not kept."""
    from policy.learning.dagger import Outcome
    from policy.learning.training import Rollouts, Trace, TracedStep

    def trace(rows):
        step = TracedStep(SimpleNamespace(features=np.zeros((rows, 100))), 0, False, 0)
        return Trace([step, step], True)

    traces = {0: trace(10), 1: trace(2000)}           # 16 KB and 3.2 MB of features

    class Backend:
        def map(self, fn, items):
            return ((Outcome([], 0, True), traces[item.index]) for item in items)

    setup = SimpleNamespace(tasks=["small", "large"], cap=48)
    rollouts = Rollouts(setup, Backend(), seed=0, trace_budget=1 << 20)
    outcomes = list(rollouts(SimpleNamespace(weights=np.zeros(3)), 1, True))
    assert len(outcomes) == 2 and rollouts.ran == 2
    assert list(rollouts.traces) == [0] and traces[1].nbytes() == 2 * 2000 * 100 * 8
