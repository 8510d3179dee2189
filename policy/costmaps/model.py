"""Terms of a clause and their learned weights (thesis §8.1: one cost function f_σ per term σ).

A clause's terms are `base` (always: what any path costs), its navigation mode
(`mode:quickly`) and each path constraint (`constraint:left of`, `constraint:not near` when
negated), the last with the landmark it is grounded to. The cost map of a clause is the sum of
its terms' w_σᵀφ; a term the model has never learned contributes nothing, and says so. The
model file records the terms, the feature layout and provenance, and refuses to load when the
layout differs from the code's.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

import numpy as np

from bridge.messages import SDC

from ..model import read_model_file
from .features import feature_names

SCHEMA = "langmap.costmap-model/1"
BASE = "base"
DEFAULT_MODEL = Path(__file__).resolve().parent.parent / "models" / "costmaps.json"


class CostModelError(ValueError):
    """A cost-map model file this code cannot use."""


def constraint_term(relation: str, negated: bool) -> str:
    return f"constraint:{'not ' if negated else ''}{relation}"


def terms_of(sdc: SDC) -> list[tuple[str, Optional[str]]]:
    """(term, landmark label or None) for every term the clause activates, `base` first."""
    out: list[tuple[str, Optional[str]]] = [(BASE, None)]
    if sdc.mode:
        out.append((f"mode:{sdc.mode}", None))
    out += [(constraint_term(c.relation, c.negated), c.landmark) for c in sdc.constraints]
    return out


def uses_costmaps(sdc: SDC) -> bool:
    """A clause that says how to go (a mode or a path constraint) is planned on cost maps."""
    return bool(sdc.mode or sdc.constraints)


class CostModel:
    def __init__(self, weights: dict[str, np.ndarray], provenance: Optional[dict] = None):
        self.features = feature_names()
        self.weights = {t: np.asarray(w, dtype=float) for t, w in weights.items()}
        for term, w in self.weights.items():
            if w.shape != (len(self.features),):
                raise CostModelError(f"weights of {term!r} have shape {w.shape}, the features need "
                                     f"({len(self.features)},)")
        self.provenance = dict(provenance or {})

    @property
    def terms(self) -> list[str]:
        return sorted(self.weights)

    def weight(self, term: str) -> Optional[np.ndarray]:
        return self.weights.get(term)

    def to_dict(self) -> dict:
        return {"schema": SCHEMA, "features": list(self.features), "terms": self.terms,
                "weights": {t: [round(float(v), 6) for v in self.weights[t]] for t in self.terms},
                "provenance": self.provenance}

    def save(self, path: str | Path) -> None:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        Path(path).write_text(json.dumps(self.to_dict(), indent=1) + "\n", encoding="utf-8")

    @classmethod
    def load(cls, path: str | Path = DEFAULT_MODEL) -> "CostModel":
        path = Path(path)
        data = read_model_file(path, SCHEMA, "cost-map model", CostModelError, " (langmap train-costmaps writes one)")
        if data.get("features") != list(feature_names()):
            raise CostModelError(f"{path} was trained on features {data.get('features')}, the code computes "
                                 f"{list(feature_names())}; retrain it")
        weights = data.get("weights")
        if not isinstance(weights, dict) or BASE not in weights:
            raise CostModelError(f"{path}: weights must be a mapping of terms including {BASE!r}")
        return cls(weights, data.get("provenance"))
