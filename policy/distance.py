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

An ordinal that counts junctions is a distance too: "take the third left" goes as far as the
third place with a corridor leaving on the left (`opening:left`), "the second intersection"
as far as the second intersection, and "at the first opening", followed by "turn right", to
the first opening on the right (`counted`). What a person counts there is the junctions the
robot passes, not instances of a landmark on the map, so the count comes from the place graph.

Such a clause, and one that goes down, past or through something or to the end of a hall, goes
along the corridor ahead ("take the second left", "go down the brick hall", "go past the
lamp"): `goes_along` says which clauses, `along_corridor` which ends their paths reach by going
on ahead at every junction (a corner is followed round; nothing turns back).
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from bridge.messages import SDC

from .geometry import PathTree, wrap
from .turning import HEADING_OFFSET, named_heading, only_turns

DISTANCE_FEATURES = ("distance:short", "distance:long", "distance:match", "distance:at_segment_end")
EXTENT_FEATURES = ("extent:no_way_on", "extent:next_turn_opening")
SEGMENT_TURN = np.pi / 4      # rad; a turn this sharp ends a hall segment
SEGMENT_UNITS = ("block", "segment", "hall")
MAX_EXCESS = 2.0              # the excess feature saturates at three times the commanded amount
COUNT_TOLERANCE = 0.5         # counts: the match score falls by e per half a count off
EXIT_TOLERANCE = np.pi / 4    # rad; an edge this close to a direction leaves the place that way
SIDES = ("left", "right")
JUNCTION_WORDS = ("intersection", "opening", "junction", "crossing", "corner", "turn")
JUNCTION_UNITS = ("intersection", *(f"opening:{side}" for side in SIDES))
HALL_WORDS = ("hall", "hallway", "corridor", "passage", "turn", "opening")
CROSSING_WORDS = ("intersection", "junction", "crossing")


def counted(sdc: SDC, following: Optional[SDC] = None) -> Optional[tuple[float, str]]:
    """(amount, unit) of what the clause counts: its distance, or an ordinal over junctions.
    "Take the second left" (a turn with an ordinal, no landmark or a hall) counts openings on
    its side; "the second intersection" intersections; "the first opening" openings on the
    side the next clause turns to when it only turns, else intersections; "go to the
    intersection", with no count, the first one ahead. None: nothing counted."""
    if sdc.distance is not None:
        return float(sdc.distance.value), sdc.distance.unit
    word = sdc.landmark.split()[-1] if sdc.landmark else None
    if sdc.ordinal is None and sdc.relation == "to" and word in CROSSING_WORDS and sdc.nav_landmark is None:
        return 1.0, "intersection"
    if sdc.ordinal is None or sdc.ordinal < 1:
        return None
    turn = named_heading(sdc)
    side = turn if turn in SIDES else sdc.side
    if side is not None and (word is None or word in HALL_WORDS):
        return float(sdc.ordinal), f"opening:{side}"
    if word == "intersection":
        return float(sdc.ordinal), "intersection"
    if word in JUNCTION_WORDS:
        if following is not None and only_turns(following) and following.heading in SIDES:
            return float(sdc.ordinal), f"opening:{following.heading}"
        return float(sdc.ordinal), "intersection"
    return None


ALONG_RELATIONS = ("down", "past", "through", "at the end of")
REVERSAL = 3 * np.pi / 4      # rad; a turn this sharp at a corner turns back


def goes_along(sdc: SDC, following: Optional[SDC] = None) -> bool:
    """The clause moves along the corridor ahead: it counts junctions or a distance, or goes down,
    past or through something or to the end of it, and names no turn of its own (a counted turn,
    "the second left", goes along to its junction)."""
    if only_turns(sdc):
        return False
    if counted(sdc, following) is not None:
        return True
    return named_heading(sdc) is None and (sdc.relation in ALONG_RELATIONS or sdc.verb == "go straight")


def along_corridor(tree: PathTree, degree: np.ndarray) -> np.ndarray:
    """Per place, whether its path from the root goes on ahead at every junction (within
    `EXIT_TOLERANCE` of the heading it arrives with, the start heading at the root) and turns at
    corners (two corridors) only by less than `REVERSAL`; the root itself is not."""
    out = np.zeros(len(tree.xy), dtype=bool)
    out[tree.root] = True
    for c in tree.levels:
        p = tree.parent[c]
        step = tree.xy[c] - tree.xy[p]
        turn = np.abs(wrap(np.arctan2(step[:, 1], step[:, 0]) - tree.final_heading[p]))
        corner = (degree[p] == 2) & (p != tree.root)
        out[c] = out[p] & np.where(corner, turn < REVERSAL, turn <= EXIT_TOLERANCE)
    out[tree.root] = False
    return out


def exits(tree: PathTree, matrix, xy: np.ndarray) -> dict[str, np.ndarray]:
    """Per place, whether a corridor leaves it ahead, left or right of the heading its path from
    the root arrives with (the root: the start heading); `matrix` is the place graph's."""
    rows, cols = matrix.nonzero()
    step = xy[cols] - xy[rows]
    bearing = wrap(np.arctan2(step[:, 1], step[:, 0]) - tree.final_heading[rows])
    out = {}
    for name in ("ahead", *SIDES):
        way = np.abs(wrap(bearing - HEADING_OFFSET[name])) <= EXIT_TOLERANCE
        out[name] = np.bincount(rows[way], minlength=len(xy)) > 0
    return out


def path_counts(tree: PathTree, degree: np.ndarray, frontier: np.ndarray,
                exit_ways: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Per place, along its path from the root: places, intersections, completed segments and
    places with an opening on either side passed (the place itself included, the root not), and
    whether a segment ends at the place and it is such a junction (`is:...`); `exit_ways` is what
    `exits` gave for the same tree."""
    n = len(tree.xy)
    ends_segment = (~frontier) & (degree != 2)
    counts = {"place": np.zeros(n), "intersection": np.zeros(n), "segment": np.zeros(n),
              **{f"opening:{side}": np.zeros(n) for side in SIDES}}
    inner = np.zeros(n)                      # segment ends strictly between the root and the place
    for c in tree.levels:
        p = tree.parent[c]
        step = tree.xy[c] - tree.xy[p]
        turned = np.abs(wrap(np.arctan2(step[:, 1], step[:, 0]) - tree.final_heading[p])) > SEGMENT_TURN
        inner[c] = inner[p] + ((p != tree.root) & (ends_segment[p] | turned))
        counts["place"][c] = counts["place"][p] + 1
        counts["intersection"][c] = counts["intersection"][p] + (degree[c] >= 3)
        counts["segment"][c] = inner[c] + ends_segment[c]
        for side in SIDES:
            counts[f"opening:{side}"][c] = counts[f"opening:{side}"][p] + exit_ways[side][c]
    counts["at_segment_end"] = ends_segment.astype(float)
    counts["is:intersection"] = degree >= 3
    counts.update({f"is:opening:{side}": exit_ways[side] for side in SIDES})
    return counts


def junctions_passed(counts: dict[str, np.ndarray], unit: str, tree: PathTree, at: np.ndarray) -> np.ndarray:
    """The junctions of `unit` counted to each end, and a half more for an end that moved past the
    last one without reaching the next: "the first left" is at the first, not anywhere after it."""
    at_one = counts[f"is:{unit}"][at].astype(bool)
    return counts[unit][at] + 0.5 * (~at_one & (tree.length[at] > 0))


def distance_features(value: float, unit: str, tree: PathTree, at: np.ndarray, counts: dict[str, np.ndarray],
                      near: float, doors: Optional[np.ndarray] = None) -> np.ndarray:
    """ends × DISTANCE_FEATURES for the commanded amount (`counted`); `doors` is the expected
    number of doors passed per end (needed for the unit `door`)."""
    if unit == "m":
        amount, tolerance = tree.length[at], near
    elif unit == "door":
        if doors is None:
            raise ValueError("a distance in doors needs the expected door counts")
        amount, tolerance = doors, COUNT_TOLERANCE
    elif unit in JUNCTION_UNITS:
        amount, tolerance = junctions_passed(counts, unit, tree, at), COUNT_TOLERANCE
    else:
        unit = "segment" if unit in SEGMENT_UNITS else unit
        if unit not in counts:
            raise ValueError(f"no count of {unit!r} along a path; known: {sorted(counts)}")
        amount, tolerance = counts[unit][at], COUNT_TOLERANCE
    error = (amount - value) / value
    return np.stack([np.clip(-error, 0.0, 1.0), np.clip(error, 0.0, MAX_EXCESS),
                     np.exp(-np.abs(amount - value) / tolerance), counts["at_segment_end"][at]], axis=1)


def extent_features(tree: PathTree, at: np.ndarray, exit_ways: dict[str, np.ndarray], frontier: np.ndarray,
                    following: Optional[SDC]) -> np.ndarray:
    """ends × EXTENT_FEATURES: where a clause that names no count may end. Whether the hall stops
    going the path's way at its end ("to the end of the hall", a known place with no corridor
    ahead), and whether the end has a corridor on the side the next clause turns to ("go down
    the hall and turn left" ends where a left turn is possible; a next clause that counts its
    own turns, "the second left", starts counting here instead)."""
    out = np.zeros((len(at), len(EXTENT_FEATURES)))
    out[:, 0] = ~frontier[at] & ~exit_ways["ahead"][at]
    if following is not None and following.heading in SIDES and following.ordinal is None:
        out[:, 1] = exit_ways[following.heading][at]
    return out
