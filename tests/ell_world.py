"""An L of places for the training tests: east along y = 0 to (3, 0), then north to (3, 3),
with a chair at the top; and a one-direction corpus on it."""

import yaml

from policy.learning.corpus import load_corpus

WORLD = {
    "name": "ell",
    "robot": {"x": 0.0, "y": 0.0, "theta": 0.0},
    "objects": [{"id": "chair1", "label": "chair", "x": 3.0, "y": 3.5}],
    "places": {"nodes": {"a": [0, 0], "b": [1.5, 0], "c": [3, 0], "d": [3, 1.5], "e": [3, 3]},
               "edges": [["a", "b"], ["b", "c"], ["c", "d"], ["d", "e"]]},
}


def corpus(tmp_path, **direction):
    """The L world and one direction on it, written under `tmp_path` and loaded as a corpus."""
    (tmp_path / "ell.yaml").write_text(yaml.safe_dump(WORLD), encoding="utf-8")
    path = tmp_path / "ell.corpus.yaml"
    path.write_text(yaml.safe_dump({"world": "ell.yaml", "directions": [direction]}), encoding="utf-8")
    return load_corpus(path)
