"""The belief-space policy π(x, p(S_t)) = argmin_a W·F_a (thesis Eq. 6.2, 6.9).

One decision: enumerate actions (Eq. 6.1), compute their features in every particle
(§3.4), aggregate by particle weight into K moments (Eq. 6.3-6.5), append the robot's own
history in this command (policy/history.py) and whether a stop is confirmed by what was
observed (policy/confirmation.py), cost them with the model's weights for the SDC's words,
return the cheapest as a wire `Action`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from bridge.messages import SDC, Action, MapDistribution, Parse

from .actions import Candidate, PlaceGraph, enumerate_actions, landmark_labels
from .confirmation import CONFIRMED_COLUMN, unconfirmed_stops
from .features import Featurizer, SdcStart, Similarity
from .history import VisitHistory
from .model import DEFAULT_MODEL, Model
from .settings import settings


@dataclass
class Decision:
    """Everything one decision computed: kept for status messages and for learning."""

    candidates: list[Candidate]
    features: np.ndarray          # actions × (K·d) moments, then the history and confirmation columns
    blocks: list[int]
    costs: np.ndarray
    chosen: int
    start: SdcStart
    seconds: dict = field(default_factory=dict)   # stage → wall time (enumeration, features, cost): `bench loop` reads it

    def action(self, command_id: Optional[str], sdc_index: int) -> Action:
        c = self.candidates[self.chosen]
        return Action(command_id=command_id, sdc_index=sdc_index, kind=c.kind, target=c.target,
                      path=list(c.path), landmark=c.landmark, cost=float(self.costs[self.chosen]))

    def ranked(self, n: int) -> list[tuple[Candidate, float]]:
        order = np.argsort(self.costs, kind="stable")[:n]
        return [(self.candidates[i], float(self.costs[i])) for i in order]


def load_model(model: Model | str | Path | None, similarity: Similarity) -> Model:
    if isinstance(model, Model):
        return model
    return Model.load(model or DEFAULT_MODEL, similarity.names)


class Policy:
    """`Policy(model=None)`: None loads the shipped default model (policy/models/default.json)."""

    def __init__(self, model: Model | str | Path | None = None, similarity: Optional[Similarity] = None,
                 config: Optional[dict] = None):
        self.similarity = similarity or Similarity()
        self.model = load_model(model, self.similarity)
        self.config = config or settings("features")
        if int(self.config.get("moments", self.model.moments)) != self.model.moments:
            raise ValueError(f"the model has K={self.model.moments} moments, configs/policy.yaml asks for "
                             f"{self.config['moments']}")
        self.featurizer = Featurizer(self.similarity, self.config, self.model.canonical)
        self._starts: dict[tuple[Optional[str], int], SdcStart] = {}
        self.history = VisitHistory()
        self._confirmed = self.model.layout.index(CONFIRMED_COLUMN)

    def reset(self) -> None:
        """Forget where SDCs started and where the robot has been (a new episode begins)."""
        self._starts = {}
        self.history.reset()

    def prepare(self, parse: Parse, distribution: Optional[MapDistribution] = None) -> None:
        """Compute the words' similarity to every label in sight ahead of the first decision: the
        parse's own entities and the labels on the map. The policy peer calls it when a parse
        arrives, while the mapper folds the parse's annotations; a label first seen later costs
        its own similarity at that decision. (WordNet similarity is slow the first time: 30-130 ms
        for 19 labels, then cached.)"""
        labels = {e.label for e in parse.annotations.entities}
        if distribution is not None:
            labels.update(landmark_labels(distribution))
        phrases = {p for sdc in parse.sdcs for p in (sdc.landmark, sdc.nav_landmark) if p is not None}
        for phrase in sorted(phrases):
            for label in sorted(labels):
                self.similarity(phrase, label)

    def sdc_start(self, distribution: MapDistribution, sdc_index: int) -> SdcStart:
        """Where SDC `sdc_index` of this command began: the place of the first decision on it."""
        key = (distribution.command_id, sdc_index)
        if key not in self._starts:
            self._starts = {k: v for k, v in self._starts.items() if k[0] == distribution.command_id}
            self._starts[key] = SdcStart(distribution.places.visited, float(distribution.robot.theta))
        return self._starts[key]

    def evaluate(self, sdcs: Sequence[SDC], sdc_index: int, distribution: MapDistribution) -> Decision:
        if not 0 <= sdc_index < len(sdcs):
            raise ValueError(f"sdc_index {sdc_index} is outside the {len(sdcs)} SDCs of the command")
        t0 = time.perf_counter()
        graph = PlaceGraph(distribution.places)
        candidates = enumerate_actions(distribution, graph)
        t1 = time.perf_counter()
        start = self.sdc_start(distribution, sdc_index)
        sdc = sdcs[sdc_index]
        F = self.featurizer(candidates, distribution, graph, sdc, start, self.model.moments)
        self.history.observe(distribution)
        F = np.hstack([F, self.history.features(candidates, graph, distribution.places.visited,
                                                float(self.config["length_scale"])),
                       unconfirmed_stops(candidates, F, self._confirmed, sdc)])
        t2 = time.perf_counter()
        blocks = self.model.active_blocks(sdc)
        costs = self.model.costs(F, blocks)
        chosen = int(np.argmin(costs))
        t3 = time.perf_counter()
        return Decision(candidates, F, blocks, costs, chosen, start,
                        {"enumeration": t1 - t0, "features": t2 - t1, "cost": t3 - t2})

    def decide(self, sdcs: Sequence[SDC], sdc_index: int, distribution: MapDistribution) -> Action:
        """The lowest-cost action for SDC `sdc_index`; the robot is at `distribution.places.visited`."""
        return self.evaluate(sdcs, sdc_index, distribution).action(distribution.command_id, sdc_index)
