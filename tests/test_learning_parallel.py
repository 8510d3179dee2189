"""Training spread over workers gives the model a single process gives; replays equal runs; progress stays out of
machine output (policy/learning/rollouts.py, training.py, progress.py)."""

import json
import sys

import numpy as np
import pytest

from bridge.cli import main
from policy.learning import progress, rollouts
from policy.learning.corpus import load_corpus
from policy.learning.demonstrations import write_corpora
from policy.learning.training import RolloutItem, replay, run_rollout, train
from policy.model import Model


@pytest.fixture(scope="module")
def corpora(tmp_path_factory):
    out = tmp_path_factory.mktemp("corpora")
    return [str(p) for p in write_corpora(["hydrant-cone:1H1C:behind:2:3"], out, first_seed=500)]


def model_file(path):
    """The model file without its provenance (which records the command and its wall time)."""
    data = json.loads(open(path).read())
    data.pop("provenance")
    return data


def test_jobs_1_and_jobs_2_write_the_same_model(corpora, tmp_path):
    one, two = tmp_path / "one.json", tmp_path / "two.json"
    assert main(["train", "--corpus", *corpora, "--iterations", "3", "--jobs", "1", "--quiet", "--out", str(one)]) == 0
    assert main(["train", "--corpus", *corpora, "--iterations", "3", "--jobs", "2", "--quiet", "--out", str(two)]) == 0
    a, b = model_file(one), model_file(two)
    assert any(any(v != 0 for v in row) for row in a["weights"].values())   # it learned something
    assert a == b


def test_a_replayed_rollout_equals_running_it_again(corpora):
    from policy.learning.training import RolloutSetup, sdc_tasks
    import language
    from policy.features import Featurizer, Similarity
    from policy.learning.training import canonical_paths, vocabulary
    from policy.settings import settings

    tasks = sdc_tasks([load_corpus(p) for p in corpora], language.read)
    similarity = Similarity()
    features = settings("features")
    model = Model(similarity.names, vocabulary(tasks), canonical=canonical_paths(tasks, Featurizer(similarity, features)))
    model.weights[...] = np.random.default_rng(3).normal(size=model.weights.shape)
    setup = RolloutSetup(tasks, model, features, False, True, {"particles": 10}, 48, 6)
    item = RolloutItem(0, model.weights.copy(), False, (0, 2, 0))
    live, trace = run_rollout(setup, item)
    again = replay(trace, tasks[0], model, False, np.random.default_rng(item.seed), 48)
    assert again is not None and again.wrong == live.wrong and again.reached == live.reached
    assert len(again.examples) == len(live.examples) == len(trace.steps)
    for x, y in zip(again.examples, live.examples):
        assert x.expert == y.expert and x.blocks == y.blocks and np.array_equal(x.F, y.F)
    # a policy to which another action is cheaper at the first state is run, not replayed
    F = trace.steps[0].decision.features * model.mask
    executed = trace.steps[0].executed
    other = next(i for i in range(len(F)) if not np.array_equal(F[i], F[executed]))
    model.weights[...] = 0.0
    model.weights[0] = -(F[other] - F[executed])          # cost(other) − cost(executed) = −|ΔF|² < 0
    assert replay(trace, tasks[0], model, False, np.random.default_rng(item.seed), 48) is None


def test_training_on_a_local_ray_cluster_gives_the_serial_model(corpora):
    ray = pytest.importorskip("ray", reason="the cluster extra is not installed: pip install -e '.[cluster]'")
    loaded = [load_corpus(p) for p in corpora]
    serial = train(loaded, iterations=2)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        clustered = train(loaded, iterations=2, workers=rollouts.Workers(ray="auto"))
    finally:
        ray.shutdown()
    assert np.abs(serial.model.weights).sum() > 0
    assert np.array_equal(serial.model.weights, clustered.model.weights)


def test_ray_without_the_extra_says_how_to_install_it(corpora, tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "ray", None)           # import ray → ImportError
    out = tmp_path / "m.json"
    assert main(["train", "--corpus", *corpora, "--ray", "auto", "--out", str(out)]) == 2
    assert "pip install -e '.[cluster]'" in capsys.readouterr().err
    assert not out.exists()
    assert main(["eval", "--corpus", corpora[0], "--ray", "auto"]) == 2
    assert "pip install -e '.[cluster]'" in capsys.readouterr().err


def test_jobs_must_be_at_least_one(corpora, tmp_path, capsys):
    assert main(["train", "--corpus", *corpora, "--jobs", "0", "--out", str(tmp_path / "m.json")]) == 2
    assert "--jobs must be a whole number of at least 1" in capsys.readouterr().err


class Terminal:
    def __init__(self, stream, tty):
        self.stream, self.tty = stream, tty

    def isatty(self):
        return self.tty

    def __getattr__(self, name):
        return getattr(self.stream, name)


def test_the_progress_bar_is_for_terminals_only(monkeypatch):
    monkeypatch.setattr(sys, "stdout", Terminal(sys.stdout, True))
    monkeypatch.setattr(sys, "stderr", Terminal(sys.stderr, True))
    assert progress.wanted()
    assert not progress.wanted(quiet=True)
    assert not progress.wanted(json=True)
    monkeypatch.setattr(sys, "stdout", Terminal(sys.stdout, False))
    assert not progress.wanted()


def test_eval_json_on_a_terminal_prints_json_and_no_bar(corpora, monkeypatch, capsys):
    monkeypatch.setattr(sys, "stdout", Terminal(sys.stdout, True))
    monkeypatch.setattr(sys, "stderr", Terminal(sys.stderr, True))
    assert main(["eval", "--corpus", corpora[0], "--json", "--jobs", "1"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["summary"]["directions"] == 1
    assert "eval" not in captured.err and "run/s" not in captured.err


def test_eval_on_a_terminal_shows_the_bar(corpora, monkeypatch, capsys):
    monkeypatch.setattr(sys, "stdout", Terminal(sys.stdout, True))
    monkeypatch.setattr(sys, "stderr", Terminal(sys.stderr, True))
    assert main(["eval", "--corpus", corpora[0], "--jobs", "1"]) == 0
    assert "success" in capsys.readouterr().err                # the bar's running success rate
