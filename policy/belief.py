"""Belief-space aggregation of per-particle features (thesis §6.1, Eq. 6.3-6.5, 6.8)."""

from __future__ import annotations

from math import comb

import numpy as np


def central_moments(raw: np.ndarray) -> np.ndarray:
    """F = [Φ̂_1; ...; Φ̂_K] from the weighted raw moments raw[i-1] = Σ_p w_p φ_p^i (weights summing
    to 1; K along the first axis, any shape after it): Φ̂_1 is the weighted mean (Eq. 6.3), Φ̂_j
    for j ≥ 2 the weighted central moment E[(φ - Φ̂_1)^j] (Eq. 6.4, 6.5), expanded binomially so
    that the caller sums over particles once, whatever K is."""
    mean = raw[0]
    out = [mean] + [sum(comb(j, i) * raw[i - 1] * (-mean) ** (j - i) for i in range(1, j + 1)) + (-mean) ** j
                    for j in range(2, raw.shape[0] + 1)]
    return np.stack(out)


def moment_layout(names: list[str], k: int = 2) -> list[str]:
    return [f"m{j}:{n}" for j in range(1, k + 1) for n in names]


def grouped_moments(values: np.ndarray, weights: np.ndarray, group: np.ndarray, n_groups: int, k: int) -> np.ndarray:
    """K moments (Eq. 6.3-6.5) of per-row features, rows being particles or groups of alike
    particles: values rows × cols, `weights` per row summing to 1 within each of the `n_groups`
    groups that `group` assigns the rows to. Returns K × n_groups × cols."""
    members = np.zeros((n_groups, len(weights)))
    members[group, np.arange(len(weights))] = weights
    raw = np.stack([members @ values ** (i + 1) for i in range(k)])
    return central_moments(raw)
