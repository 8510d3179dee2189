"""The belief-space policy π(x, p(S_t)) = argmin_a W·F_a (thesis Eq. 6.2, 6.9).

One decision: enumerate actions (Eq. 6.1), compute their features in every particle
(§3.4), aggregate by particle weight into K moments (Eq. 6.3-6.5), append the robot's own
history in this command (policy/history.py), whether a stop is confirmed by what was
observed (policy/confirmation.py) and what the clause adds beyond the thesis' fields
(policy/clauses.py), cost them with the model's weights for the SDC's words, return the
cheapest as a wire `Action`; a stop that turns in place says where it ends facing
(policy/turning.py), and the next clause starts from that heading. A stop at a landmark the map
is not sure exists (a detector that invents objects) looks again first, and is no arrival when
the looks leave it unlikely (policy/confirmation.py).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from bridge.messages import SDC, Action, MapDistribution, Parse

from .actions import Candidate, PlaceGraph, enumerate_actions, landmark_labels
from .clauses import ClauseFeaturizer
from .confirmation import CONFIRMED_COLUMN, Looks, unconfirmed_stops
from .distance import along_corridor, goes_along
from .features import Featurizer, SdcStart, Similarity
from .history import VisitHistory
from .model import DEFAULT_MODEL, Model
from .settings import settings
from .turning import final_headings, in_place
from .words import word_overlap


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
    final_headings: list = field(default_factory=list)   # per action: the heading a stop turns to, else None
    look: Optional[tuple[int, str, float]] = None   # (stop index, place, heading): look again there before that stop

    def final_heading(self) -> Optional[float]:
        """Where the chosen action ends facing if it turns in place (rad, map frame), else None."""
        return self.final_headings[self.chosen] if self.final_headings else None

    def action(self, command_id: Optional[str], sdc_index: int) -> Action:
        """The chosen candidate on the wire; a stop that wants one more look first (policy/confirmation.py)
        is a move to the place the robot stands at, turning to the landmark: the robot observes once."""
        c = self.candidates[self.chosen]
        if self.look is not None and self.look[0] == self.chosen:
            _, place, heading = self.look
            return Action(command_id=command_id, sdc_index=sdc_index, kind="backtrack", target=place, path=[place],
                          landmark=c.landmark, cost=float(self.costs[self.chosen]), final_heading=heading)
        return Action(command_id=command_id, sdc_index=sdc_index, kind=c.kind, target=c.target,
                      path=list(c.path), landmark=c.landmark, cost=float(self.costs[self.chosen]),
                      final_heading=self.final_heading())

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
        if self.model.similarity_names != self.similarity.names:
            raise ValueError(f"the model was built for similarity features {list(self.model.similarity_names)}, "
                             f"the policy's similarity gives {list(self.similarity.names)}")
        self.config = config or settings("features")
        if int(self.config.get("moments", self.model.moments)) != self.model.moments:
            raise ValueError(f"the model has K={self.model.moments} moments, configs/policy.yaml asks for "
                             f"{self.config['moments']}")
        self.featurizer = Featurizer(self.similarity, self.config, self.model.canonical)
        self.clauses = ClauseFeaturizer(self.featurizer, self.config)
        self._starts: dict[tuple[Optional[str], int], tuple[SdcStart, int]] = {}   # → start, observation_seq
        self._last: Optional[tuple[tuple[Optional[str], int], Decision]] = None
        self.history = VisitHistory()
        self._confirmed = self.model.layout.index(CONFIRMED_COLUMN)
        self.looks = Looks(settings("confirmation"), float(self.config["near_radius"]))

    def reset(self) -> None:
        """Forget where SDCs started and where the robot has been (a new episode begins)."""
        self._starts = {}
        self._last = None
        self.history.reset()
        self.looks.reset()

    def reopen(self, command_id: Optional[str], sdc_index: int) -> None:
        """Clause `sdc_index` is followed again (policy/across.py): it keeps its start, the clauses
        after it start anew from its next stop."""
        self._starts = {k: v for k, v in self._starts.items() if k[0] == command_id and k[1] <= sdc_index}
        self._last = None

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
                word_overlap(phrase, label)

    def sdc_start(self, distribution: MapDistribution, sdc_index: int) -> SdcStart:
        """Where SDC `sdc_index` of this command began: the place of the first decision on it,
        facing where the previous clause's stop turned the robot, else the robot's heading."""
        key = (distribution.command_id, sdc_index)
        if key not in self._starts:
            self._starts = {k: v for k, v in self._starts.items() if k[0] == distribution.command_id}
            turned = self._turned_before(key)
            heading = float(distribution.robot.theta) if turned is None else turned
            self._starts[key] = (SdcStart(distribution.places.visited, heading), distribution.observation_seq)
        return self._starts[key][0]

    def _turned_before(self, key: tuple[Optional[str], int]) -> Optional[float]:
        """The heading the previous clause's stop turned to, when the last decision made was that
        stop (the action chosen, or the one a caller substituted in `Decision.chosen`)."""
        if self._last is None or self._last[0] != (key[0], key[1] - 1):
            return None
        decision = self._last[1]
        return decision.final_heading() if decision.candidates[decision.chosen].kind == "stop" else None

    def heading_now(self, distribution: MapDistribution, sdc_index: int, graph: PlaceGraph) -> float:
        """The robot's heading for a turn in place: its clause's start heading until it moves in the
        clause (a new observation), then the heading its clause's path from the start arrives with
        (a robot that went one place too far and came back still turns from the way the route goes),
        or of its last move when the map has no such path."""
        start, seq = self._starts[(distribution.command_id, sdc_index)]
        if distribution.observation_seq == seq:
            return start.heading
        robot = distribution.places.visited
        if start.place in graph.index and robot in graph.index:
            return float(self.featurizer.tree(graph, start).final_heading[graph.index[robot]])
        return float(distribution.robot.theta)

    def evaluate(self, sdcs: Sequence[SDC], sdc_index: int, distribution: MapDistribution) -> Decision:
        if not 0 <= sdc_index < len(sdcs):
            raise ValueError(f"sdc_index {sdc_index} is outside the {len(sdcs)} SDCs of the command")
        t0 = time.perf_counter()
        graph = PlaceGraph(distribution.places)
        candidates = enumerate_actions(distribution, graph)
        t1 = time.perf_counter()
        start = self.sdc_start(distribution, sdc_index)
        sdc = sdcs[sdc_index]
        following = sdcs[sdc_index + 1] if sdc_index + 1 < len(sdcs) else None
        F = self.featurizer(candidates, distribution, graph, sdc, start, self.model.moments)
        if not self.looks.after_look(distribution):   # a look adds no decision place to the history
            self.history.observe(distribution, sdc_index)
        headings = final_headings(candidates, sdc, self.heading_now(distribution, sdc_index, graph),
                                  distribution,
                                  self.config["facing_verbs"])
        F = np.hstack([F, self.history.features(candidates, graph, distribution.places.visited,
                                                float(self.config["length_scale"])),
                       unconfirmed_stops(candidates, F, self._confirmed, sdc),
                       self.clauses(candidates, distribution, graph, sdc, start, self.model.moments, F, headings,
                                    following)])
        t2 = time.perf_counter()
        blocks = self.model.active_blocks(sdc)
        costs = self.model.costs(F, blocks)
        look = None
        if in_place(sdc, self.config["facing_verbs"]):   # "turn left", "face the easel": a stop (policy/turning.py)
            chosen = int(np.argmin(np.where([c.kind == "stop" for c in candidates], costs, np.inf)))
        else:
            shuttle = self.history.bounces(candidates, distribution.places.visited)   # policy/history.py
            if following is not None:
                shuttle |= self.history.worn(candidates, sdc_index)
            if len(sdcs) > 1 and goes_along(sdc, following):   # policy/distance.py
                shuttle |= self._off_corridor(candidates, graph, start)
            chosen = int(np.argmin(np.where(shuttle, np.inf, costs)))
            review = self.looks.review(candidates[chosen], distribution, sdc_index)
            moves = [i for i, c in enumerate(candidates) if c.kind != "stop"]
            if review.refused and moves:                 # not arrived: the cheapest way on instead
                chosen = min(moves, key=lambda i: costs[i])
            look = None if review.heading is None else (chosen, distribution.places.visited, review.heading)
        t3 = time.perf_counter()
        decision = Decision(candidates, F, blocks, costs, chosen, start,
                            {"enumeration": t1 - t0, "features": t2 - t1, "cost": t3 - t2}, headings, look)
        self._last = ((distribution.command_id, sdc_index), decision)
        return decision

    def _off_corridor(self, candidates: Sequence[Candidate], graph: PlaceGraph, start: SdcStart) -> np.ndarray:
        """Per action: a move whose end the clause's start does not reach along the corridor
        ahead; none when no move does (the clause began facing a dead end, or the robot left
        the corridor), so the clause can still find its way."""
        if start.place not in graph.index:
            return np.zeros(len(candidates), dtype=bool)
        degree = np.asarray((graph.matrix > 0).sum(axis=1)).reshape(-1)
        ahead = along_corridor(self.featurizer.tree(graph, start), degree)
        off = np.array([c.target is not None and not ahead[graph.index[c.target]] for c in candidates], dtype=bool)
        moves = np.array([c.target is not None for c in candidates], dtype=bool)
        return off if (moves & ~off).any() else np.zeros(len(candidates), dtype=bool)

    def decide(self, sdcs: Sequence[SDC], sdc_index: int, distribution: MapDistribution) -> Action:
        """The lowest-cost action for SDC `sdc_index`; the robot is at `distribution.places.visited`."""
        return self.evaluate(sdcs, sdc_index, distribution).action(distribution.command_id, sdc_index)
