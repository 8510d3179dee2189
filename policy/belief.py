"""Belief-space aggregation of per-particle features (thesis §6.1, Eq. 6.3-6.5, 6.8)."""

from __future__ import annotations

import numpy as np


def moments(features: np.ndarray, weights: np.ndarray, k: int = 2) -> np.ndarray:
    """F = [Φ̂_1; ...; Φ̂_K] for each action from per-particle features (actions × particles × d).

    Φ̂_1 is the weighted mean (Eq. 6.3); Φ̂_j for j ≥ 2 the weighted central moment of order j
    (Eq. 6.4, 6.5). Returns actions × (K·d).
    """
    weights = np.asarray(weights, float)
    if features.ndim != 3 or features.shape[1] != weights.shape[0]:
        raise ValueError(f"features {features.shape} do not match {weights.shape[0]} particle weights")
    if k < 1:
        raise ValueError(f"need at least one moment, got K={k}")
    total = weights.sum()
    if not total > 0:
        raise ValueError("particle weights must have a positive sum")
    w = (weights / total)[None, :, None]
    mean = (w * features).sum(axis=1)
    parts = [mean] + [(w * (features - mean[:, None, :]) ** j).sum(axis=1) for j in range(2, k + 1)]
    return np.concatenate(parts, axis=1)


def moment_layout(names: list[str], k: int = 2) -> list[str]:
    return [f"m{j}:{n}" for j in range(1, k + 1) for n in names]
