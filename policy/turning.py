"""Where the robot faces when a clause ends: turning in place (docs/contracts.md `heading`, `final_heading`).

"Turn left", "turn around", "face the easel": a clause's stop may end facing left, right, back
or ahead of the robot's current heading, which is the heading its path from the clause's start
arrives with once it has moved in this clause (not its last move: a robot that went a place
too far and came back turns from the way the route goes), or the clause's start heading while
it has not moved (a turned heading, after a turn in place). The stop then carries that heading on the wire (`Action.final_heading`, map frame), and
the next clause's features start from it (`SdcStart.heading`, thesis Fig. 3.8). A clause whose
verb faces a landmark ("face the easel", "turn towards the lamp") and names no heading ends
facing the grounded landmark: the particle-weighted mean bearing of its instance nearest the robot.

The heading features let the learner weigh turning in place against moving: whether the
action is a stop that turns, and how well a move's net turn from the clause's start agrees
with the commanded turn. A clause that says nothing but the turn ("turn left": no landmark,
count or distance to move by) is no choice to learn: its action is the turn in place (`only_turns`);
so is one that faces its landmark, and a bare "turn" that says nothing at all (`in_place`): the
landmark of "face the easel" is where to look, not where to go.
"""

from __future__ import annotations

import math
from typing import Optional, Sequence

import numpy as np

from bridge.messages import SDC, MapDistribution

from .actions import Candidate
from .geometry import wrap

HEADING_OFFSET = {"ahead": 0.0, "left": math.pi / 2, "right": -math.pi / 2, "back": math.pi}   # rad, CCW
HEADING_FEATURES = ("heading:stop_turns", "heading:path_agreement")


VERB_HEADINGS = {"turn left": "left", "turn right": "right", "turn around": "back"}


def named_heading(sdc: SDC) -> Optional[str]:
    """Where the clause says to face: its `heading`, else what its verb turns ("turn right onto
    the grass carpet" turns right as "turn right" does, though the landmark is what it names)."""
    return sdc.heading or VERB_HEADINGS.get(sdc.verb)


def turned(heading: float, sdc: SDC) -> Optional[float]:
    """The heading the clause's stop ends facing, or None when the clause names no heading."""
    named = named_heading(sdc)
    if named is None:
        return None
    return float(wrap(heading + HEADING_OFFSET[named]))


def facing(distribution: MapDistribution, label: str) -> Optional[float]:
    """The mean bearing from the robot to its nearest instance of `label`, over the particles
    that hold one (weighted), or None when none does."""
    x, y = distribution.robot.x, distribution.robot.y
    total = np.zeros(2)
    for particle in distribution.particles:
        xy = [node.mean for node in particle.nodes if node.label == label]
        if not xy:
            continue
        d = np.asarray(xy, float) - (x, y)
        nearest = d[np.argmin(np.hypot(d[:, 0], d[:, 1]))]
        norm = float(np.hypot(*nearest))
        if norm > 1e-9:
            total += particle.weight * nearest / norm
    return float(math.atan2(total[1], total[0])) if np.hypot(*total) > 1e-9 else None


def only_turns(sdc: SDC) -> bool:
    """The clause names a turn and nothing to move by, so it is decided by turning in place."""
    return (sdc.heading is not None and sdc.landmark is None and sdc.nav_landmark is None
            and sdc.ordinal is None and sdc.distance is None)


def faces_landmark(sdc: SDC, facing_verbs: Sequence[str]) -> bool:
    """The clause turns to face its landmark: a facing verb, or "turn towards"."""
    return sdc.landmark is not None and (sdc.verb in facing_verbs or (sdc.verb == "turn" and sdc.relation == "towards"))


def in_place(sdc: SDC, facing_verbs: Sequence[str]) -> bool:
    """The clause is decided by a stop: it only turns, faces its landmark, or is a bare "turn"."""
    if sdc.ordinal is not None or sdc.distance is not None:
        return False
    bare = sdc.verb == "turn" and sdc.relation is None and sdc.landmark is None and sdc.nav_landmark is None
    return only_turns(sdc) or faces_landmark(sdc, facing_verbs) or bare


def final_headings(candidates: Sequence[Candidate], sdc: SDC, heading: float, distribution: MapDistribution,
                   facing_verbs: Sequence[str]) -> list[Optional[float]]:
    """Per action, the heading it ends facing if it turns in place (stops only), else None."""
    out: list[Optional[float]] = [None] * len(candidates)
    commanded = turned(heading, sdc)
    faces = commanded is None and faces_landmark(sdc, facing_verbs)
    bearings: dict[str, Optional[float]] = {}
    for i, c in enumerate(candidates):
        if c.kind != "stop":
            continue
        if commanded is not None:
            out[i] = commanded
        elif faces and c.landmark is not None:
            if c.landmark not in bearings:
                bearings[c.landmark] = facing(distribution, c.landmark)
            out[i] = bearings[c.landmark]
    return out


def heading_features(candidates: Sequence[Candidate], sdc: SDC, net_turn: np.ndarray,
                     headings: Sequence[Optional[float]]) -> np.ndarray:
    """actions × HEADING_FEATURES; `net_turn` is each action's path net turn from the clause's
    start heading (rad), `headings` what `final_headings` gave."""
    out = np.zeros((len(candidates), len(HEADING_FEATURES)))
    turns = np.array([h is not None for h in headings])
    out[:, 0] = turns
    named = named_heading(sdc)
    if named is not None:
        moves = np.array([c.kind != "stop" for c in candidates])
        agreement = np.cos(wrap(np.asarray(net_turn, float) - HEADING_OFFSET[named]))
        out[:, 1] = np.where(moves, agreement, 1.0)
    return out
