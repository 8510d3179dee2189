"""Whether stopping here is confirmed by what was observed (thesis §7.3, the stop features of §3.4).

The stop copies of the landmark features (policy/features.py) are gated by "the landmark and its
relation ground are observed": in a particle where they are not, the stop looks like a stop
with no landmark, whose distance features are zero, which a cost that penalizes distance to
the landmark reads as "right at it". This column states the missing evidence directly: for a
stop on an SDC that names a landmark, the belief that the grounded landmark is *not* observed
(with its ground) within reach of the robot, 1 − E[near_all_observed]; 0 for every move. A
positive weight makes a stop before the landmark has been seen expensive, so the policy keeps
looking instead of stopping where it only hypothesizes the hydrant, or at the hydrant that
is not behind the observed cone.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from bridge.messages import SDC

from .actions import Candidate

CONFIRMATION_FEATURES = ("evidence:stop_unconfirmed",)
CONFIRMED_COLUMN = "m1:stop*near_all_observed"     # mean over particles, in the belief-space layout


def unconfirmed_stops(candidates: Sequence[Candidate], F: np.ndarray, confirmed_column: int, sdc: SDC) -> np.ndarray:
    """actions × 1: 1 − P(landmark observed near) for the stops of an SDC with a landmark, else 0."""
    out = np.zeros((len(candidates), len(CONFIRMATION_FEATURES)))
    if sdc.landmark is None:
        return out
    stop = np.array([c.kind == "stop" for c in candidates])
    out[stop, 0] = 1.0 - np.clip(F[stop, confirmed_column], 0.0, 1.0)
    return out
