"""The expert's policy π* recovered from a demonstration path (thesis §4.4, Fig. 4.2).

The demonstration of one SDC is a sequence of places. The expert is assumed to notice when
it is lost, go back and carry on: we track how far along the demonstration the robot has
come (the divergence point), and from any state the expert's action is the path to the
furthest demonstrated place beyond that point the robot knows of; at the segment's end it
stops. So the expert's action is defined for states the demonstration never visited, which
is what lets DAgger learn to recover from mistakes (§4.3).

The expert grounds its landmark in the annotated object's label when the map offers it, else in
the clause's own word ("trash" for a "trash can"): that is the label the mapper gives the node
the direction hypothesizes, and an expert that ignored it would teach the policy that grounding
no landmark beats grounding the one the direction names.
"""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from ..actions import Candidate


class Expert:
    """π* for one SDC: its demonstrated `segment` (place ids) and landmark label (or None)."""

    def __init__(self, segment: Sequence[str], landmark: Optional[str] = None,
                 positions: Optional[dict[str, tuple[float, float]]] = None, phrase: Optional[str] = None):
        if not segment:
            raise ValueError("an expert needs a non-empty demonstration segment")
        self.segment = list(segment)
        self.landmark = landmark
        self.groundings = [g for g in dict.fromkeys([landmark, phrase if landmark else None]) if g]
        self.positions = positions or {}
        self.progress = 0

    def visit(self, place: str) -> None:
        """Advance the divergence point when the robot reaches a demonstrated place."""
        ahead = [i for i, p in enumerate(self.segment) if p == place and i >= self.progress]
        if ahead:
            self.progress = max(ahead)

    def on_path(self, place: str) -> bool:
        return place in self.segment

    def target(self, robot: str, known: set[str]) -> Optional[str]:
        """The place the expert heads for from `robot`, or None to stop."""
        last = len(self.segment) - 1
        if self.progress == last and robot == self.segment[-1]:
            return None
        for i in range(last, self.progress, -1):
            if self.segment[i] in known and self.segment[i] != robot:
                return self.segment[i]
        here = self.segment[self.progress]
        if here != robot and here in known:
            return here                                   # back to the divergence point
        nxt = self.segment[min(self.progress + 1, last)]
        if nxt in self.positions:                         # nothing ahead is known yet: head its way
            goal = np.asarray(self.positions[nxt])
            options = [p for p in known if p != robot and p in self.positions]
            if options:
                return min(options, key=lambda p: float(np.hypot(*(np.asarray(self.positions[p]) - goal))))
        return None

    def choose(self, candidates: Sequence[Candidate], robot: str, known: set[str]) -> int:
        """Index of the expert's action among `candidates` (its landmark's label if offered, else the
        clause's word for it if offered, else none)."""
        target = self.target(robot, known)
        kind_ok = (lambda c: c.kind == "stop") if target is None else (lambda c: c.target == target)
        matches = [i for i, c in enumerate(candidates) if kind_ok(c)]
        if not matches:
            raise ValueError(f"the expert's action (target {target!r}) is not among the candidates")
        for grounding in self.groundings:
            labelled = [i for i in matches if candidates[i].landmark == grounding]
            if labelled:
                return labelled[0]
        return next(i for i in matches if candidates[i].landmark is None)
