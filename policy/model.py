"""Cost weights and their file (thesis Eq. 6.6-6.9: c = W·F, with word-conditioned blocks).

W has one shared block and one block per word of the training vocabulary (the SDC's verb,
relation and navigation relation): an SDC's cost uses the shared block plus the blocks of
its words, so each word learns its own weights and an unseen word falls back to the shared
ones (§4.5.2 ablates verbs and relations). The file carries a version, the feature layout
and the vocabulary, and refuses to load when they do not match the code, except that a file
without the clause columns (policy/clauses.py) loads with zero weight on them.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from bridge.messages import SDC

from .belief import moment_layout
from .clauses import clause_layout
from .features import PATH_FEATURES, feature_layout
from .confirmation import CONFIRMATION_FEATURES
from .history import HISTORY_FEATURES

MODEL_VERSION = 1
MODEL_SCHEMA = "langmap.policy-model/1"
DEFAULT_MODEL = Path(__file__).resolve().parent / "models" / "default.json"
WORD_FIELDS = ("verb", "relation", "nav_relation")
SHARED = "shared"


def word_keys(sdc: SDC) -> list[str]:
    """The vocabulary entries an SDC activates: one per word field (None spelled <none>)."""
    return [f"{name}:{getattr(sdc, name) or '<none>'}" for name in WORD_FIELDS]



def read_model_file(path: Path, schema: str, what: str, error: type[Exception], hint: str = "") -> dict:
    """A model file's JSON object, its schema tag checked; `error` says what is wrong with it."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise error(f"{what} file {path} does not exist{hint}") from None
    except json.JSONDecodeError as exc:
        raise error(f"{what} file {path} is not JSON: {exc}") from None
    if not isinstance(data, dict) or data.get("schema") != schema:
        raise error(f"{path} is not a langmap {what} (schema {schema})")
    return data

class ModelError(ValueError):
    """A model file that this code cannot use (version, layout or vocabulary mismatch)."""


class Model:
    def __init__(self, similarity_names: Sequence[str], vocabulary: Sequence[str] = (), moments: int = 2,
                 weights: Optional[np.ndarray] = None, canonical: Optional[dict] = None,
                 provenance: Optional[dict] = None, ablate: Sequence[str] = ()):
        self.similarity_names = tuple(similarity_names)
        self.moments = int(moments)
        self.layout = (moment_layout(feature_layout(self.similarity_names), self.moments) + list(HISTORY_FEATURES)
                       + list(CONFIRMATION_FEATURES))   # appended columns: policy/history.py, policy/confirmation.py
        self.n_fixed = len(self.layout)                 # the columns every model file has
        self.layout += clause_layout(self.moments)      # and those a file may lack (policy/clauses.py)
        self.vocabulary = [SHARED, *[w for w in vocabulary if w != SHARED]]
        self.block = {w: i for i, w in enumerate(self.vocabulary)}
        shape = (len(self.vocabulary), len(self.layout))
        self.weights = np.zeros(shape) if weights is None else np.asarray(weights, float)
        if self.weights.shape != shape:
            raise ModelError(f"weights have shape {self.weights.shape}, the layout needs {shape}")
        self.canonical = {k: list(map(float, v)) for k, v in (canonical or {}).items()}
        self.provenance = dict(provenance or {})
        self.ablate = tuple(ablate)
        self.mask = self._mask(self.ablate)

    def _mask(self, ablate: Sequence[str]) -> np.ndarray:
        """1 for kept features, 0 for a named ablated group (thesis Table 4.2)."""
        groups = {
            "similarity": lambda n: "sim_" in n,
            "geometric": lambda n: "sim_" not in n and "stop" != n.split(":", 1)[1] and n not in HISTORY_FEATURES,
            "combinations": lambda n: "*sim_" in n,
            "stop": lambda n: n.split(":", 1)[1].startswith("stop"),
            "history": lambda n: n in HISTORY_FEATURES,
            "clauses": lambda n: n in self.layout[self.n_fixed:],
        }
        unknown = [a for a in ablate if a not in groups and a not in ("verbs", "relations")]
        if unknown:
            raise ModelError(f"unknown ablation(s) {unknown}; choose from {sorted(groups) + ['verbs', 'relations']}")
        mask = np.ones(len(self.layout))
        for a in ablate:
            if a in groups:
                mask *= np.array([0.0 if groups[a](n) else 1.0 for n in self.layout])
        return mask

    def active_blocks(self, sdc: SDC) -> list[int]:
        """Shared block plus the known words' blocks (unless verbs/relations are ablated)."""
        keys = word_keys(sdc)
        if "verbs" in self.ablate:
            keys = [k for k in keys if not k.startswith("verb:")]
        if "relations" in self.ablate:
            keys = [k for k in keys if k.startswith("verb:")]
        return [0] + [self.block[k] for k in keys if k in self.block]

    def effective(self, blocks: Sequence[int]) -> np.ndarray:
        return self.weights[list(blocks)].sum(axis=0)

    def costs(self, F: np.ndarray, blocks: Sequence[int]) -> np.ndarray:
        """c(x, a, S_t) = W·F_a for every action (Eq. 6.9). With no weight on the clause columns
        the product is taken over the other columns alone, the very sum a model file without
        them computed, so such a model's decisions are exactly what they were."""
        w = self.effective(blocks)
        n = self.n_fixed
        if not w[n:].any():
            return (F[:, :n] * self.mask[:n]) @ w[:n]
        return (F * self.mask) @ w

    # ------------------------------------------------------------------ file
    def to_dict(self) -> dict:
        return {
            "schema": MODEL_SCHEMA, "version": MODEL_VERSION, "moments": self.moments,
            "similarity_features": list(self.similarity_names), "feature_layout": self.layout,
            "canonical_layout": list(PATH_FEATURES), "canonical": self.canonical,
            "vocabulary": self.vocabulary, "ablate": list(self.ablate), "provenance": self.provenance,
            "weights": {w: [round(float(x), 8) for x in self.weights[i]] for w, i in self.block.items()},
        }

    def save(self, path: str | Path) -> None:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        Path(path).write_text(json.dumps(self.to_dict(), indent=1) + "\n", encoding="utf-8")

    @classmethod
    def load(cls, path: str | Path, similarity_names: Optional[Sequence[str]] = None) -> "Model":
        """Read a model file; raise ModelError naming what does not match this code."""
        path = Path(path)
        data = read_model_file(path, MODEL_SCHEMA, "policy model", ModelError)
        if data.get("version") != MODEL_VERSION:
            raise ModelError(f"{path} is model version {data.get('version')}, this code reads {MODEL_VERSION}; retrain it")
        if similarity_names is not None and list(similarity_names) != data.get("similarity_features"):
            raise ModelError(f"{path} was trained with similarity features {data.get('similarity_features')}, "
                             f"the language package now gives {list(similarity_names)}; retrain it")
        if data.get("canonical_layout") != list(PATH_FEATURES):
            raise ModelError(f"{path} has canonical path features {data.get('canonical_layout')}, "
                             f"the code computes {list(PATH_FEATURES)}; retrain it")
        model = cls(data["similarity_features"], data["vocabulary"], data["moments"],
                    canonical=data.get("canonical"), provenance=data.get("provenance"),
                    ablate=data.get("ablate", ()))
        stored = data.get("feature_layout") or []
        if stored == model.layout[:model.n_fixed]:
            stored = model.layout           # a file from before the clause columns: they weigh 0
        if stored != model.layout:
            missing = [n for n in model.layout if n not in stored]
            extra = [n for n in stored if n not in model.layout]
            raise ModelError(f"{path} has a feature layout of {len(stored)} entries that differs from the code's "
                             f"{len(model.layout)} (missing {missing[:4] or 'none'}, unknown {extra[:4] or 'none'}); "
                             "retrain it")
        weights = data.get("weights", {})
        if sorted(weights) != sorted(model.vocabulary):
            raise ModelError(f"{path}: weights do not cover the vocabulary")
        for word, row in weights.items():
            if len(row) != len(data["feature_layout"]):
                raise ModelError(f"{path}: weights[{word!r}] has {len(row)} entries, the layout has "
                                 f"{len(data['feature_layout'])}")
            model.weights[model.block[word], :len(row)] = row
        return model
