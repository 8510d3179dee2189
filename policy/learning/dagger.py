"""Imitation learning of the cost weights (thesis §4.1, §4.3, §6.2; Algorithm 2).

Each visited state becomes an example: the feature moments of its actions and the index of
the expert's action. The loss is the multi-class hinge with margin 1 (Eq. 6.11-6.13),
minimized by subgradient steps W ← W − α_t (λW + F_a* − F_a') with the loss-augmented
argmin a' (Eq. 6.14-6.16) and α_t = t^-γ (Eq. 4.9). DAgger (Algorithm 2) alternates running
the current policy on every training SDC, labelling each visited state with the expert's
action, and training on the aggregate.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from typing import Callable, Iterable, Optional, Sequence

import numpy as np

from ..decision import Decision
from ..model import Model


@dataclass
class Example:
    """One state: action feature moments (actions × K·d), the expert's action, the SDC's blocks."""

    F: np.ndarray
    expert: int
    blocks: list[int]
    recovery: bool = False          # the robot was off the demonstration here (§4.3)
    expert_path: tuple[str, ...] = ()


def make_example(decision: Decision, expert: int, rng: np.random.Generator, cap: int,
                 recovery: bool = False) -> Example:
    """Keep the expert's action, every stop, the cheapest actions and a random rest, up to `cap`.

    Storing every action of every state would not fit in memory over 15 DAgger iterations;
    the hinge's argmin only needs the competitive ones, and the random rest keeps the others honest.
    """
    n = len(decision.candidates)
    stops = [i for i, c in enumerate(decision.candidates) if c.kind == "stop"]
    keep = list(dict.fromkeys([expert, *stops]))
    if n > cap:
        order = [int(i) for i in np.argsort(decision.costs, kind="stable") if int(i) not in keep]
        cheap = order[:max(0, (cap - len(keep)) // 2)]
        rest = [i for i in order if i not in cheap]
        extra = max(0, cap - len(keep) - len(cheap))
        randoms = [int(i) for i in rng.choice(rest, size=min(extra, len(rest)), replace=False)] if rest else []
        keep += cheap + randoms
    else:
        keep += [i for i in range(n) if i not in keep]
    return Example(decision.features[keep].astype(np.float32), 0, list(decision.blocks), recovery,
                   decision.candidates[expert].path)


class Learner:
    """Subgradient descent on the regularized multi-class hinge loss (Eq. 6.13-6.16)."""

    def __init__(self, model: Model, gamma: float = 0.7, regularization: float = 1e-4):
        self.model = model
        self.gamma = float(gamma)
        self.lam = float(regularization)
        self.t = 0

    def hinge(self, ex: Example) -> float:
        """max(0, 1 + c(a*) − min_{a≠a*} c(a)) (Eq. 6.11)."""
        costs = (ex.F * self.model.mask) @ self.model.effective(ex.blocks)
        others = np.delete(costs, ex.expert)
        return float(max(0.0, 1.0 + costs[ex.expert] - others.min())) if others.size else 0.0

    def step(self, ex: Example) -> None:
        F = ex.F * self.model.mask
        costs = F @ self.model.effective(ex.blocks)
        margin = np.ones(len(costs))
        margin[ex.expert] = 0.0
        worst = int(np.argmin(costs - margin))                       # a' of Eq. 6.15
        self.t += 1
        alpha = self.t ** -self.gamma
        for b in ex.blocks:
            W = self.model.weights[b]
            W -= alpha * (self.lam * W + F[ex.expert] - F[worst])   # Eq. 6.14, 6.16

    def epoch(self, examples: Sequence[Example], rng: np.random.Generator) -> None:
        for i in rng.permutation(len(examples)):
            self.step(examples[i])

    def mean_hinge(self, examples: Sequence[Example]) -> float:
        return float(np.mean([self.hinge(e) for e in examples])) if examples else 0.0


@dataclass
class IterationReport:
    iteration: int
    examples: int
    hinge_before: float
    hinge_after: float
    disagreement: float             # share of this iteration's states where π ≠ π*
    recoveries: int


@dataclass
class DaggerResult:
    model: Model
    examples: list[Example] = field(default_factory=list)
    reports: list[IterationReport] = field(default_factory=list)


Rollout = Callable[[object, Model, bool], tuple[list[Example], int]]


def dagger(tasks: Iterable, model: Model, rollout: Rollout, iterations: int, gamma: float = 0.7,
           regularization: float = 1e-4, passes: int = 2, seed: int = 0, supervised: bool = False,
           progress: Optional[Callable[[IterationReport], None]] = None) -> DaggerResult:
    """Algorithm 2. `rollout(task, model, follow_expert)` runs one training SDC and returns its
    examples and the number of states where the policy disagreed with the expert.

    The first iteration follows the expert (π_1 = π*); later ones follow the current policy.
    `supervised` follows the expert in every iteration (the thesis' supervised baseline, Table 4.1).
    """
    tasks = list(tasks)
    rng = np.random.default_rng(seed)
    learner = Learner(model, gamma, regularization)
    result = DaggerResult(model)
    for it in range(1, iterations + 1):
        fresh, disagreements = [], 0
        for task in tasks:
            examples, wrong = rollout(task, model, supervised or it == 1)
            fresh += examples
            disagreements += wrong
        result.examples += fresh
        before = learner.mean_hinge(result.examples)
        for _ in range(passes):
            learner.epoch(result.examples, rng)
        report = IterationReport(it, len(result.examples), before, learner.mean_hinge(result.examples),
                                 disagreements / max(len(fresh), 1), sum(e.recovery for e in fresh))
        result.reports.append(report)
        if progress:
            progress(report)
    return result


def progress_bar(total: int, stream=sys.stderr) -> Callable[[IterationReport], None]:
    """A one-line progress bar for `dagger(progress=...)`."""
    def show(r: IterationReport) -> None:
        done = int(20 * r.iteration / total)
        stream.write(f"\r[{'#' * done}{'.' * (20 - done)}] iteration {r.iteration}/{total}  "
                     f"examples {r.examples}  hinge {r.hinge_after:.3f}  disagree {r.disagreement:.0%}  ")
        if r.iteration == total:
            stream.write("\n")
        stream.flush()
    return show
