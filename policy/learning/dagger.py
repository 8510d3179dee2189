"""Imitation learning of the cost weights (thesis §4.1, §4.3, §6.2; Algorithm 2).

Each visited state becomes an example: the feature moments of its actions and the index of
the expert's action. The loss is the multi-class hinge (Eq. 6.11-6.13), minimized by
subgradient steps W ← W − α_t (λW + F_a* − F_a') with the loss-augmented argmin a'
(Eq. 6.14-6.16) and α_t = t^-γ (Eq. 4.9). The margin l_xa is graded by where an action
leaves the robot (`action_margins`): on a 1 m place lattice the expert's place and its
neighbour have nearly equal features, and a margin of 1 between them is unattainable noise
that swamps the actions that really differ. DAgger (Algorithm 2) alternates running
the current policy on every training SDC, labelling each visited state with the expert's
action, and training on the aggregate.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable, Iterable, Optional, Sequence

import numpy as np

from ..actions import Candidate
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
    margins: Optional[np.ndarray] = None   # l_xa per kept action (0 for the expert's); None: 1 for every other
    fixed: int = 1                  # rows always kept when the example is cut (`shrink`): the expert's and the stops


def action_margins(candidates: Sequence[Candidate], expert: int, robot: str, positions: dict,
                   radius: float, landmark: float) -> np.ndarray:
    """l_xa of Eq. 6.12 graded by consequence: the distance between where action a and the expert's
    action leave the robot (a stop leaves it where it stands) over `radius`, at most 1; at least 1
    when one of the two ends the SDC and the other does not, and at least `landmark` when they ground
    a different landmark. A radius of 0 gives the thesis' uniform margin of 1."""
    ends = np.array([positions[c.target or robot] for c in candidates], float).reshape(-1, 2)
    stops = np.array([c.kind == "stop" for c in candidates])
    if radius > 0:
        margins = np.minimum(1.0, np.hypot(*(ends - ends[expert]).T) / radius)
    else:
        margins = np.ones(len(candidates))
    margins[stops != stops[expert]] = 1.0
    other = np.array([c.landmark != candidates[expert].landmark for c in candidates])
    margins = np.maximum(margins, landmark * other)
    margins[expert] = 0.0
    return margins


def graded(radius: float, landmark: float) -> bool:
    """Whether `action_margins` differs from the thesis' uniform margin (every other action 1)."""
    return radius > 0 or landmark > 1


def make_example(decision: Decision, expert: int, rng: np.random.Generator, cap: int,
                 recovery: bool = False, margins: Optional[np.ndarray] = None) -> Example:
    """The state's expert action first, then every stop, then the other actions: all of them up to
    `cap`, beyond it the cheapest under the weights that chose (none while they cost every action the
    same: an argsort of equal costs is the candidates' order, not their competition) and a random rest.

    The iteration that visits a state trains on its actions before `shrink` cuts it; a known map
    (about 23,000 candidates a decision) is what `cap` bounds.
    """
    n = len(decision.candidates)
    stops = [i for i, c in enumerate(decision.candidates) if c.kind == "stop"]
    keep = list(dict.fromkeys([expert, *stops]))
    fixed = len(keep)
    kept = set(keep)
    rest = [i for i in range(n) if i not in kept]
    if n > cap:
        keep += _cheapest_and_random(rest, np.asarray(decision.costs, float), cap - fixed, rng)
    else:
        keep += rest
    return Example(decision.features[keep].astype(np.float32), 0, list(decision.blocks), recovery,
                   decision.candidates[expert].path, None if margins is None else margins[keep], fixed)


def shrink(example: Example, model: Model, cap: int, rng: np.random.Generator) -> Example:
    """`example` cut to `cap` actions for the iterations after the one that trained on it: the expert's,
    every stop, the most competitive under the weights just trained (lowest cost minus margin: the
    hinge's a') and a random rest. Keeping every action of every state would not fit in memory over
    15 DAgger iterations, and cutting before training would cut the first iteration's states by
    zero weights, which rank no action above another."""
    if len(example.F) <= cap:
        return example
    costs = _costs(model, example) - _margins(example)
    keep = list(range(example.fixed))
    keep += _cheapest_and_random(list(range(example.fixed, len(example.F))), costs, cap - example.fixed, rng)
    return replace(example, F=example.F[keep], margins=None if example.margins is None else example.margins[keep])


def _costs(model: Model, ex: Example) -> np.ndarray:
    """The cost of each kept action of `ex` under `model`'s current weights."""
    return (ex.F * model.mask) @ model.effective(ex.blocks)


def _cheapest_and_random(rest: list[int], costs: np.ndarray, room: int, rng: np.random.Generator) -> list[int]:
    """Up to `room` of `rest`: half the cheapest by `costs` (none when they are all equal), then at random."""
    room = max(0, room)
    order = sorted(rest, key=lambda i: costs[i])
    cheap = order[:room // 2] if len(rest) and np.ptp(costs[rest]) > 0 else []
    chosen = set(cheap)
    others = [i for i in rest if i not in chosen]
    drawn = rng.choice(others, size=min(room - len(cheap), len(others)), replace=False) if others else []
    return cheap + [int(i) for i in drawn]


class Learner:
    """Subgradient descent on the regularized multi-class hinge loss (Eq. 6.13-6.16)."""

    def __init__(self, model: Model, gamma: float = 0.7, regularization: float = 1e-4):
        self.model = model
        self.gamma = float(gamma)
        self.lam = float(regularization)
        self.t = 0

    def hinge(self, ex: Example) -> float:
        """c(a*) − min_a [c(a) − l_xa] (Eq. 6.12; with l_xa = 1 for every a ≠ a*, Eq. 6.11)."""
        costs = _costs(self.model, ex)
        return float(costs[ex.expert] - np.min(costs - _margins(ex)))

    def step(self, ex: Example) -> None:
        F = ex.F * self.model.mask
        costs = F @ self.model.effective(ex.blocks)
        worst = int(np.argmin(costs - _margins(ex)))                 # a' of Eq. 6.15
        self.t += 1
        alpha = self.t ** -self.gamma
        for b in ex.blocks:
            W = self.model.weights[b]
            W -= alpha * (self.lam * W + F[ex.expert] - F[worst])   # Eq. 6.14, 6.16

    def epoch(self, examples: Sequence[Example], rng: np.random.Generator) -> None:
        for i in rng.permutation(len(examples)):
            self.step(examples[i])

    def fit(self, examples: Sequence[Example]) -> float:
        """The share of `examples` whose cheapest kept action is the expert's (ties count against it)."""
        if not examples:
            return 0.0
        hits = 0
        for ex in examples:
            costs = _costs(self.model, ex)
            hits += int(np.argmin(costs) == ex.expert and np.sum(costs == costs[ex.expert]) == 1)
        return hits / len(examples)

    def mean_hinge(self, examples: Sequence[Example]) -> float:
        return float(np.mean([self.hinge(e) for e in examples])) if examples else 0.0


def _margins(ex: Example) -> np.ndarray:
    if ex.margins is not None:
        return ex.margins
    margin = np.ones(len(ex.F))
    margin[ex.expert] = 0.0
    return margin


@dataclass
class IterationReport:
    iteration: int
    examples: int
    hinge_before: float
    hinge_after: float
    disagreement: float             # share of this iteration's states where π ≠ π*
    recoveries: int
    fit: float = 0.0                # share of them whose kept actions the trained weights rank the expert's first


@dataclass
class DaggerResult:
    model: Model
    examples: list[Example] = field(default_factory=list)
    reports: list[IterationReport] = field(default_factory=list)
    rollouts: int = 0               # training SDCs solved over all iterations,
    replayed: int = 0               # of which replayed from their previous run rather than run again


@dataclass
class Outcome:
    """One rollout: its labelled states, how many of them the policy disagreed with the expert on,
    and whether it ended where the expert stops."""

    examples: list[Example]
    wrong: int
    reached: bool


# collect(model, iteration, follow_expert) → the outcome of every training SDC, in task order
Collect = Callable[[Model, int, bool], Iterable[Outcome]]


def dagger(collect: Collect, model: Model, iterations: int, gamma: float = 0.7, regularization: float = 1e-4,
           passes: int = 2, seed: int = 0, supervised: bool = False, progress=None,
           cap: Optional[int] = None) -> DaggerResult:
    """Algorithm 2: run the current policy on every training SDC (`collect`), label each visited
    state with the expert's action, aggregate, train on the aggregate.

    The first iteration follows the expert (π_1 = π*); later ones follow the current policy.
    `supervised` follows the expert in every iteration (the thesis' supervised baseline, Table 4.1).
    `progress` (a `progress.Progress`) hears of every rollout. After its passes an iteration cuts its
    states to `cap` actions (`shrink`; None keeps them whole).
    """
    rng = np.random.default_rng(seed)
    learner = Learner(model, gamma, regularization)
    result = DaggerResult(model)
    for it in range(1, iterations + 1):
        if progress:
            progress.stage(f"iteration {it}/{iterations}")
        fresh, disagreements = [], 0
        for outcome in collect(model, it, supervised or it == 1):
            fresh += outcome.examples
            disagreements += outcome.wrong
            if progress:
                progress.step(outcome.reached)
        result.examples += fresh
        before = learner.mean_hinge(result.examples)
        for _ in range(passes):
            learner.epoch(result.examples, rng)
        result.reports.append(IterationReport(it, len(result.examples), before, learner.mean_hinge(result.examples),
                                              disagreements / max(len(fresh), 1), sum(e.recovery for e in fresh),
                                              learner.fit(fresh)))
        if cap is not None:
            result.examples[len(result.examples) - len(fresh):] = [shrink(e, model, cap, rng) for e in fresh]
    return result
