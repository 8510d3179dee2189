"""Maximum Margin Planning (thesis Eq. 8.4, Ratliff et al.): one weight vector per term.

ℓ(w, ξ̂) = wᵀφ(ξ̂) − min_ξ [wᵀφ(ξ) − L(ξ, ξ̂)] + λ/2‖w‖², with the loss augmentation
L = `margin` per metre of ξ farther than `loss_radius` from the demonstration: the planner is
asked to find a cheap path that is also wrong, and the weights move until none is cheaper than
the demonstration by the margin. A clause's cost map is the sum of its terms' maps, so one
demonstration's subgradient φ(ξ̂) − φ(ξ*) + λw_σ goes to every term it activates. Weights stay
non-negative (features are in [0, 1]), so every cost map is a valid Dijkstra cost.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np
from scipy import ndimage

from .expert import Demo
from .features import feature_names, settings
from .model import BASE, CostModel
from .planner import path_counts, shortest_path


def combined_cost(weights: dict[str, np.ndarray], phi: dict[str, np.ndarray], min_cost: float) -> np.ndarray:
    """Σ_σ w_σᵀφ_σ per cell (terms without weights add nothing), at least `min_cost`."""
    total = sum(phi[t] @ weights[t] for t in phi if t in weights)
    return np.maximum(total, min_cost)


def far_from(path: list[int], shape: tuple[int, int], cell: float, radius: float) -> np.ndarray:
    """(ny, nx) 1.0 where a cell is more than `radius` metres from the path."""
    on = np.zeros(shape, dtype=bool)
    on.ravel()[path] = True
    return (ndimage.distance_transform_edt(~on) * cell > radius).astype(float)


@dataclass
class Prepared:
    """A demonstration with what every step reuses: its φ(ξ̂) per term and its loss map."""

    demo: Demo
    expert_counts: dict[str, np.ndarray]
    loss: np.ndarray


def prepare(demo: Demo, p: dict) -> Prepared:
    cell = demo.scene.grid.cell
    counts = {t: path_counts(demo.path, phi, cell) for t, phi in demo.phi.items()}
    return Prepared(demo, counts, far_from(demo.path, demo.scene.blocked.shape, cell, p["loss_radius"]))


def loss_and_step(weights: dict[str, np.ndarray], item: Prepared, p: dict, min_cost: float,
                  rate: float = 0.0) -> float:
    """Eq. 8.4 for one demonstration under `weights`; with `rate` > 0 also take the subgradient
    step in place (projected onto w ≥ 0). Returns the loss before the step."""
    d = item.demo
    cell = d.scene.grid.cell
    cost = combined_cost(weights, d.phi, min_cost)
    augmented = np.maximum(cost - p["margin"] * item.loss, min_cost)
    best = shortest_path(augmented, d.scene.blocked, cell, d.start, d.goals)
    if not best:
        raise ValueError(f"{d.world} {d.task['id']}: the goal cannot be reached on the grid")
    best_counts = {t: path_counts(best, phi, cell) for t, phi in d.phi.items()}
    loss_counts = path_counts(best, item.loss[..., None], cell)[0] * p["margin"]
    lam = p["regularization"]
    value = sum(weights[t] @ (item.expert_counts[t] - best_counts[t]) for t in d.phi) + loss_counts
    value += lam / 2 * sum(float(weights[t] @ weights[t]) for t in d.phi)
    if rate > 0:
        for t in d.phi:
            grad = item.expert_counts[t] - best_counts[t] + lam * weights[t]
            weights[t] = np.maximum(0.0, weights[t] - rate * grad)
    return float(value)


@dataclass
class History:
    """Mean loss per epoch over the training and the held-out demonstrations."""

    train: list[float] = field(default_factory=list)
    heldout: list[float] = field(default_factory=list)


def initial_weights(terms: Sequence[str]) -> dict[str, np.ndarray]:
    """Every term starts at zero except `base`, which starts as pure path length."""
    n = len(feature_names())
    weights = {t: np.zeros(n) for t in terms}
    weights[BASE] = np.zeros(n)
    weights[BASE][0] = 1.0
    return weights


def learn(train: Sequence[Demo], heldout: Sequence[Demo] = (), params: Optional[dict] = None,
          seed: int = 0, progress=None) -> tuple[CostModel, History]:
    """Subgradient MMP over the demonstrations (shuffled per epoch, α_t = rate/√t)."""
    p = params or settings("learning")
    min_cost = settings("planner")["min_cost"]
    terms = sorted({t for d in train for t in d.phi})
    weights = initial_weights(terms)
    items = [prepare(d, p) for d in train]
    held = [prepare(d, p) for d in heldout]
    rng = np.random.default_rng(seed)
    history = History()
    step = 0
    for epoch in range(int(p["epochs"])):
        losses = []
        for k in rng.permutation(len(items)):
            step += 1
            losses.append(loss_and_step(weights, items[k], p, min_cost, p["rate"] / np.sqrt(step)))
        history.train.append(float(np.mean(losses)))
        if held:
            history.heldout.append(float(np.mean([loss_and_step(weights, h, p, min_cost) for h in held])))
        if progress:
            progress(epoch, history)
    return CostModel(weights), history
