"""What a path passes: the instances of a label along each candidate path, counted and sided (thesis §3.4).

"The second door on your left" is the second door the robot passes on its left while following
the clause. In each particle (§6.1) the instances of a label are projected onto every path from
the clause's start (policy/geometry.py `PathTree.project`): an instance is passed when it lies
beside the path (within `count_radius`) past its start and not ahead of its end by more than
`through_radius`, in the order of its arc length, on the side its bearing from the path's
closest segment says. A particle that holds fewer instances
along a path than the ordinal asks for lacks the instance still to come (a door not yet seen),
which the count deficit states; a particle whose mapper hypothesized it has it ahead.

Arrays are groups × ends × instance slots, a group being the particles that hold the same
instances of one label (`LandmarkNodes`), so the moments are taken per label over groups.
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
    """Every group's instances relative to every end's path: groups × ends × slots."""

    valid: np.ndarray          # the slot holds an instance (groups × 1 × slots)
    arc: np.ndarray            # m along the path to the instance's closest point
    lateral: np.ndarray        # m from the path
    side: np.ndarray           # sine of its bearing from the path, + left
    end_distance: np.ndarray   # m from the path's end
    at_end: np.ndarray         # its closest point on the path is the end
    ahead: np.ndarray          # m ahead of the end along the end's heading
    across: np.ndarray         # m left of that heading line (signed)


def along(tree: PathTree, at: np.ndarray, nodes: LandmarkNodes) -> Along:
    """Project every instance of every group onto the paths to the places `at`."""
    units = nodes.instances
    u = np.maximum(units, 0)
    arc, lateral, side = (v[at][:, u].transpose(1, 0, 2) for v in tree.project(nodes.xy, signed=True))
    dx = nodes.x[u][:, None, :] - tree.xy[at, 0][None, :, None]
    dy = nodes.y[u][:, None, :] - tree.xy[at, 1][None, :, None]
    cos, sin = np.cos(tree.final_heading[at])[None, :, None], np.sin(tree.final_heading[at])[None, :, None]
    return Along(valid=(units >= 0)[:, None, :], arc=arc, lateral=lateral, side=side,
                 end_distance=np.hypot(dx, dy), at_end=arc >= tree.length[at][None, :, None] - BEHIND,
                 ahead=cos * dx + sin * dy, across=cos * dy - sin * dx)


def passed(a: Along, radius: float, tolerance: float, side_sign: float = 0.0) -> np.ndarray:
    """Which slots the path passes (groups × ends × slots): beside it, past its start, not more
    than `tolerance` ahead of its end, and on the commanded side when one is given."""
    out = a.valid & (a.arc > BEHIND) & (a.lateral < radius) & ~(a.at_end & (a.ahead > tolerance))
    return out & (a.side * side_sign > 0) if side_sign else out


def ordinal_features(a: Along, ordinal: int, side_sign: float, radius: float, tolerance: float, near: float,
                     reach: float) -> dict[str, np.ndarray]:
    """ORDINAL_FEATURES per group and end. `at`: the ordinal-th passed instance (the last one
    for -1) is within `near` of the path's end; `deficit`: the share of the count still to pass
    (for "the last": 1 while none is passed or another lies ahead of the end, more than
    `tolerance` and at most `reach` along its heading); `beyond`: the instance was passed and
    left behind."""
    hit = passed(a, radius, tolerance, side_sign)
    n = hit.sum(axis=-1)
    order = np.argsort(np.where(hit, a.arc, np.inf), axis=-1, kind="stable")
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
        ahead = (a.valid & (a.ahead > tolerance) & (a.ahead <= reach) & beside).any(axis=-1)
        deficit = (~exists | ahead).astype(float)
    chosen = np.take_along_axis(order, pick[..., None], axis=-1)
    close = np.take_along_axis(a.end_distance, chosen, axis=-1)[..., 0] < near
    return {"ordinal:at": (exists & close & ~ahead).astype(float), "ordinal:deficit": deficit,
            "ordinal:beyond": (exists & ~close & ~ahead).astype(float)}


def side_features(a: Along, side_sign: float) -> dict[str, np.ndarray]:
    """SIDE_FEATURES per group and end: the side of the path the label's instance nearest the
    path's end (the action's grounding, §3.4) is on, and its agreement with the commanded side."""
    nearest = np.argmin(np.where(a.valid, a.end_distance, np.inf), axis=-1)[..., None]
    signed = np.where(a.valid.any(axis=-1), np.take_along_axis(a.side, nearest, axis=-1)[..., 0], 0.0)
    return {"side:signed": signed, "side:agreement": signed * side_sign}
