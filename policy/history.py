"""The robot's own history within one command: where it has already decided (thesis §3.4, Fig. 3.8).

The path features (policy/features.py) measure the path from the SDC's start to the
action's end, so they carry no memory of where the robot has been: a memoryless policy
whose two best actions point at each other oscillates between two places until its
decision bound. These columns give the cost a memory it can learn to use (DAgger labels
such states with the expert's way out, §4.3): how often the action's end place was
already a decision place in this command, and whether it is the place the robot just
came from; and how far a move turns back on the robot's last move (1 straight back, 0 straight
on), alone and times the move's length, since zig-zagging between far frontiers on opposite
sides is the other way a memoryless policy wanders. They are the same in every particle, so they are appended once (not as K
moments) after the belief-space features.

Learned weights on these columns do not always end a shuttle: a model trained on few
directions can weigh a revisit as a gain. So a move back to the place the robot has already
left and come back from twice in a row (decision places ..., B, A, B, A, the robot at A) is
not taken (`bounces`): the next cheapest action is. Passing a place again on the way elsewhere
is still allowed (Table 7.5's robot reaches the kitchen so).

A clause of a route direction ("go down the hall", "turn left at the chair") is one leg of the
way, yet a shuttle among three or more places escapes that guard and spends the direction's
decisions on one leg. So in a clause before the last of a command a move to a place where the
robot has already decided `CLAUSE_REVISITS` times during that clause is not taken either
(`worn`); when every move is, the clause stops where it is and the next one carries on from
there. The last clause, and a command of one clause ("go to the hydrant behind the cone"),
search as before: there is no next clause to carry on.
"""

from __future__ import annotations

from collections import Counter
from typing import Optional, Sequence

import numpy as np

from bridge.messages import MapDistribution

from .actions import Candidate, PlaceGraph

CLAUSE_REVISITS = 2     # decisions at one place within a clause after which no move goes back there
HISTORY_FEATURES = ("history:end_visits", "history:end_is_previous", "history:here_visits_if_stop",
                    "history:reversal", "history:reversed_distance")


class VisitHistory:
    """The decision places of the current command, in order.

    `observe` records the robot's place once per distinct (command, observation) state, so
    evaluating the same distribution twice does not count as a second visit; a new command
    id (or `reset`) starts a fresh history.
    """

    def __init__(self):
        self.reset()

    def reset(self) -> None:
        self.command_id: Optional[str] = None
        self.places: list[str] = []
        self.clauses: list[int] = []          # the clause each decision place was decided in
        self._last_state: Optional[tuple] = None

    def observe(self, distribution: MapDistribution, clause: int = 0) -> None:
        place = distribution.places.visited
        if distribution.command_id != self.command_id:
            self.reset()
            self.command_id = distribution.command_id
        state = (distribution.observation_seq, place)
        if place is not None and state != self._last_state:
            self.places.append(place)
            self.clauses.append(clause)
            self._last_state = state

    def worn(self, candidates: Sequence[Candidate], clause: int) -> np.ndarray:
        """Per action: True for a move to a place decided at `CLAUSE_REVISITS` times or more
        during `clause` (the decision at the robot's place now included)."""
        counts = Counter(p for p, k in zip(self.places, self.clauses) if k == clause)
        return np.array([c.target is not None and counts.get(c.target, 0) >= CLAUSE_REVISITS for c in candidates],
                        dtype=bool)

    def bounces(self, candidates: Sequence[Candidate], robot: str) -> np.ndarray:
        """Per action: True for a move to the place the robot has gone to and come back from
        twice in a row (decision places ..., it, robot, it, robot)."""
        recent = self.places[-4:]
        if len(recent) < 4 or recent[1] != robot or recent[3] != robot or recent[0] != recent[2] or recent[0] == robot:
            return np.zeros(len(candidates), dtype=bool)
        return np.array([c.target == recent[0] for c in candidates], dtype=bool)

    def features(self, candidates: Sequence[Candidate], graph: PlaceGraph, robot: str,
                 length_scale: float) -> np.ndarray:
        """actions × len(HISTORY_FEATURES): for a move, the decisions made at its end place before
        now, whether that is the previous decision place, and how much (and how far) it turns back
        on the last move; for the stop, the decisions already made where the robot is."""
        before = self.places[:-1] if self.places and self.places[-1] == robot else self.places
        counts = Counter(before)
        previous = before[-1] if before else None
        here = graph.xy[graph.index[robot]]
        last_move = None
        if previous is not None and previous in graph.index:
            last_move = here - graph.xy[graph.index[previous]]
            norm = float(np.hypot(*last_move))
            last_move = last_move / norm if norm > 1e-9 else None
        out = np.zeros((len(candidates), len(HISTORY_FEATURES)))
        for i, c in enumerate(candidates):
            if c.target is None:                       # the stop: it ends where the robot is
                out[i, 2] = counts.get(robot, 0)
                continue
            out[i, 0] = counts.get(c.target, 0)
            out[i, 1] = float(c.target == previous)
            move = graph.xy[graph.index[c.target]] - here
            step = float(np.hypot(*move))
            if last_move is not None and step > 1e-9:
                out[i, 3] = (1.0 - float(np.dot(move, last_move)) / step) / 2.0
                out[i, 4] = out[i, 3] * step / length_scale
        return out
