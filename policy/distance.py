"""How far a clause goes: the path's length or counts along it against the commanded distance.

"Walk 5 meters", "go two blocks", "take the third intersection", "one segment", "past two
doors" (docs/contracts.md `distance {value, unit}`). Along the path from the clause's start
(thesis Fig. 3.8) to each end the place graph gives: its length (unit `m`), the places passed
(`place`), the intersections passed, its end included (places of degree ≥ 3: `intersection`),
and the hall segments completed (`block`, `segment`, `hall`): a segment ends where the path
turns by more than `SEGMENT_TURN` or at a junction or dead end, frontier places excepted (their
degree is not known yet). Doors are counted per particle (policy/passing.py) and enter as the
expected count. The features are the normalised shortfall and excess, a match score and
whether the path ends where a segment ends.
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from bridge.messages import Distance

from .geometry import PathTree, wrap

DISTANCE_FEATURES = ("distance:short", "distance:long", "distance:match", "distance:at_segment_end")
SEGMENT_TURN = np.pi / 4      # rad; a turn this sharp ends a hall segment
SEGMENT_UNITS = ("block", "segment", "hall")
MAX_EXCESS = 2.0              # the excess feature saturates at three times the commanded amount
COUNT_TOLERANCE = 0.5         # counts: the match score falls by e per half a count off


def path_counts(tree: PathTree, degree: np.ndarray, frontier: np.ndarray) -> dict[str, np.ndarray]:
    """Per place, along its path from the root: places, intersections and completed segments
    passed (the place itself included), and whether a segment ends at the place."""
    n = len(tree.xy)
    ends_segment = (~frontier) & (degree != 2)
    counts = {"place": np.zeros(n), "intersection": np.zeros(n), "segment": np.zeros(n)}
    inner = np.zeros(n)                      # segment ends strictly between the root and the place
    for c in tree.levels:
        p = tree.parent[c]
        step = tree.xy[c] - tree.xy[p]
        turned = np.abs(wrap(np.arctan2(step[:, 1], step[:, 0]) - tree.final_heading[p])) > SEGMENT_TURN
        inner[c] = inner[p] + ((p != tree.root) & (ends_segment[p] | turned))
        counts["place"][c] = counts["place"][p] + 1
        counts["intersection"][c] = counts["intersection"][p] + (degree[c] >= 3)
        counts["segment"][c] = inner[c] + ends_segment[c]
    counts["at_segment_end"] = ends_segment.astype(float)
    return counts


def distance_features(distance: Distance, tree: PathTree, at: np.ndarray, counts: dict[str, np.ndarray],
                      near: float, doors: Optional[np.ndarray] = None) -> np.ndarray:
    """ends × DISTANCE_FEATURES for the commanded `distance`; `doors` is the expected number of
    doors passed per end (needed for the unit `door`)."""
    if distance.unit == "m":
        amount, tolerance = tree.length[at], near
    elif distance.unit == "door":
        if doors is None:
            raise ValueError("a distance in doors needs the expected door counts")
        amount, tolerance = doors, COUNT_TOLERANCE
    else:
        unit = "segment" if distance.unit in SEGMENT_UNITS else distance.unit
        amount, tolerance = counts[unit][at], COUNT_TOLERANCE
    error = (amount - distance.value) / distance.value
    return np.stack([np.clip(-error, 0.0, 1.0), np.clip(error, 0.0, MAX_EXCESS),
                     np.exp(-np.abs(amount - distance.value) / tolerance), counts["at_segment_end"][at]], axis=1)
