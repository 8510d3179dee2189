"""What a path passes: the instances of a label along each candidate path, counted and sided (thesis §3.4).

"The second door on your left" is the second door the robot passes on its left while following
the clause. In each particle (§6.1) the instances of a label are projected onto every path from
the clause's start (policy/geometry.py `PathTree.project`): an instance is passed when it lies
beside the path (within `count_radius`) past its start and not ahead of its end by more than
`through_radius`, in the order of its arc length, on the side its bearing from the path's
closest segment says. A particle that holds fewer instances
along a path than the ordinal asks for lacks the instance still to come (a door not yet seen),
which the count deficit states; a particle whose mapper hypothesized it has it ahead.

The geometry is computed once per distinct instance (unit) and end, and gathered into the
instance slots of each group, a group being the particles that hold the same instances of one
label (`LandmarkNodes`), so the moments are taken per label over groups.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .features import LandmarkNodes
from .geometry import PathTree

BEHIND = 1e-6        # m of arc: an instance projecting onto the start is beside or behind it, not passed
ORDINAL_FEATURES = ("ordinal:at", "ordinal:deficit", "ordinal:beyond")
SIDE_FEATURES = ("side:signed", "side:agreement")
SIDE_SIGN = {None: 0.0, "left": 1.0, "right": -1.0}


@dataclass
class Along:
    """Every instance (unit) relative to every end's path, ends × (units + 1), the last column
    standing for an empty instance slot (never passed, nearest to nothing, on no side); and
    each group's instances as unit columns (`units`, groups × slots)."""

    units: np.ndarray          # groups × slots: a unit, or the empty column
    arc: np.ndarray            # m along the path to the instance's closest point
    lateral: np.ndarray        # m from the path
    side: np.ndarray           # sine of its bearing from the path, + left
    end_distance: np.ndarray   # m from the path's end
    at_end: np.ndarray         # its closest point on the path is the end
    ahead: np.ndarray          # m ahead of the end along the end's heading
    across: np.ndarray         # m left of that heading line (signed)

    def of_groups(self, values: np.ndarray) -> np.ndarray:
        """A per-unit array (ends × units + 1) for every group's instance slots: ends × groups × slots."""
        return values[:, self.units]

    def at_slot(self, values: np.ndarray, slot: np.ndarray) -> np.ndarray:
        """A per-unit array at each group's instance `slot` (ends × groups): ends × groups."""
        unit = self.units[np.arange(len(self.units))[None, :], slot]
        return np.take_along_axis(values, unit, axis=1)


def along(tree: PathTree, at: np.ndarray, nodes: LandmarkNodes) -> Along:
    """Project every instance onto the paths to the places `at`."""
    n = len(nodes.xy)

    def with_empty(values: np.ndarray, empty) -> np.ndarray:
        return np.concatenate([values, np.full((len(values), 1), empty, dtype=values.dtype)], axis=1)

    arc, lateral, side = (v[at] for v in tree.project(nodes.xy, signed=True))
    dx, dy = nodes.x[None, :] - tree.xy[at, 0][:, None], nodes.y[None, :] - tree.xy[at, 1][:, None]
    cos, sin = np.cos(tree.final_heading[at])[:, None], np.sin(tree.final_heading[at])[:, None]
    return Along(units=np.where(nodes.instances >= 0, nodes.instances, n), arc=with_empty(arc, np.inf),
                 lateral=with_empty(lateral, np.inf), side=with_empty(side, 0.0),
                 end_distance=with_empty(np.hypot(dx, dy), np.inf),
                 at_end=with_empty(arc >= tree.length[at][:, None] - BEHIND, False),
                 ahead=with_empty(cos * dx + sin * dy, -np.inf), across=with_empty(cos * dy - sin * dx, np.inf))


def passed(a: Along, radius: float, tolerance: float, side_sign: float = 0.0) -> np.ndarray:
    """Which units each path passes (ends × units + 1): beside it, past its start, not more than
    `tolerance` ahead of its end, and on the commanded side when one is given."""
    out = (a.arc > BEHIND) & (a.lateral < radius) & ~(a.at_end & (a.ahead > tolerance))
    return out & (a.side * side_sign > 0) if side_sign else out


def ordinal_features(a: Along, ordinal: int, side_sign: float, radius: float, tolerance: float, near: float,
                     reach: float) -> dict[str, np.ndarray]:
    """ORDINAL_FEATURES per group and end (groups × ends). `at`: the ordinal-th passed instance
    (the last one for -1) is within `near` of the path's end; `deficit`: the share of the count
    still to pass (for "the last": 1 while none is passed or another lies ahead of the end,
    more than `tolerance` and at most `reach` along its heading); `beyond`: the instance was
    passed and left behind."""
    hit = a.of_groups(passed(a, radius, tolerance, side_sign))
    n = hit.sum(axis=-1)
    order = np.argsort(np.where(hit, a.of_groups(a.arc), np.inf), axis=-1, kind="stable")
    if ordinal > 0:
        exists = n >= ordinal
        pick = np.full(n.shape, min(ordinal - 1, order.shape[-1] - 1))
        ahead = np.zeros(n.shape, dtype=bool)
        deficit = np.maximum(ordinal - n, 0) / ordinal
    else:
        exists = n >= 1
        pick = np.maximum(n - 1, 0)
        beside = np.abs(a.across) < radius
        if side_sign:
            beside &= a.across * side_sign > 0
        ahead = a.of_groups((a.ahead > tolerance) & (a.ahead <= reach) & beside).any(axis=-1)
        deficit = (~exists | ahead).astype(float)
    chosen = np.take_along_axis(order, pick[..., None], axis=-1)[..., 0]
    close = a.at_slot(a.end_distance, chosen) < near
    values = {"ordinal:at": exists & close & ~ahead, "ordinal:deficit": deficit,
              "ordinal:beyond": exists & ~close & ~ahead}
    return {name: v.astype(float).T for name, v in values.items()}


def nearest_slot(a: Along, distance: np.ndarray) -> np.ndarray:
    """Each group's instance slot nearest by a per-unit `distance` (ends × groups); slot 0, the
    empty one, for a group with no instance."""
    return np.argmin(a.of_groups(distance), axis=-1)


def side_features(a: Along, side_sign: float) -> dict[str, np.ndarray]:
    """SIDE_FEATURES per group and end (groups × ends): the side of the path the label's
    instance nearest the path's end (the action's grounding, §3.4) is on, and its agreement with
    the commanded side."""
    signed = a.at_slot(a.side, nearest_slot(a, a.end_distance)).T
    return {"side:signed": signed, "side:agreement": signed * side_sign}
