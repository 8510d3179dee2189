"""Whether stopping here is confirmed by what was observed (thesis §7.3, the stop features of §3.4),
and one more look before a stop at a landmark the map is not sure exists (§5.3).

The stop copies of the landmark features (policy/features.py) are gated by "the landmark and its
relation ground are observed": in a particle where they are not, the stop looks like a stop
with no landmark, whose distance features are zero, which a cost that penalizes distance to
the landmark reads as "right at it". This column states the missing evidence directly: for a
stop on an SDC that names a landmark, the belief that the grounded landmark is *not* observed
(with its ground) within reach of the robot, 1 − E[near_all_observed]; 0 for every move. A
positive weight makes a stop before the landmark has been seen expensive, so the policy keeps
looking instead of stopping where it only hypothesizes the hydrant, or at the hydrant that
is not behind the observed cone.

A detector that reports objects where there are none leaves a once-seen object observed in
only some particles (mapper/observe.py: the detection may be a false one). Stopping at it
stakes the whole run on that share, while a look from where the robot stands decides it: seen
again, it exists in every particle; not seen, each miss takes most of its mass away (§5.3
negative information). `Looks` makes that look: when the chosen stop's landmark, the observed
object of its label within reach of the robot (or within `look_within_m`, as far as a stop may
take an object the camera saw for the landmark it is at), holds less than `existence` of the
particle mass, the robot turns to it and looks again, at most `max_looks` times from one place per
clause; then it stops as chosen, unless the object holds less than `least`: it has not arrived,
and the policy's cheapest move is taken instead. With a perfect detector every observed object
is in every particle, so no look is ever made and no stop refused.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from bridge.messages import SDC, MapDistribution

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


@dataclass
class Sighting:
    """One observed object of a label as the particles hold it: where it was first found among
    them (what nodes of other particles are matched to), the particle mass in which it exists
    (each particle counted once) and the mass-weighted sum of its places."""

    first: np.ndarray
    mass: float
    moment: np.ndarray
    particles: set

    @property
    def at(self) -> np.ndarray:
        """Its place in the mean map frame, the robot estimate's: the particles' places weighted."""
        return self.moment / self.mass if self.mass > 0 else self.first


def sightings(distribution: MapDistribution, label: str, same_object_m: float) -> list[Sighting]:
    """The observed `label` objects over all particles, nodes of different particles within
    `same_object_m` of each other one object; mass from normalized particle weights."""
    total = sum(p.weight for p in distribution.particles)
    if not total > 0:
        raise ValueError(f"the distribution's particle weights sum to {total}: no belief to read existence from")
    out: list[Sighting] = []
    for i, particle in enumerate(distribution.particles):
        w = particle.weight / total
        for node in particle.nodes:
            if node.kind != "object" or node.status != "observed" or node.label != label:
                continue
            point = np.asarray(node.mean, dtype=float)
            seen = next((s for s in out if math.dist(s.first, point) <= same_object_m), None)
            if seen is None:
                out.append(Sighting(point, w, w * point, {i}))
            elif i not in seen.particles:
                seen.mass += w
                seen.moment = seen.moment + w * point
                seen.particles.add(i)
    return out


@dataclass(frozen=True)
class Review:
    """What `Looks.review` says of a chosen stop: look again first (`heading`, map frame), or do
    not stop there at all (`refused`), or neither: stop as chosen."""

    heading: Optional[float] = None
    refused: bool = False


class Looks:
    """One more look before a stop whose landmark's existence is uncertain (module docstring).

    `config` is the `confirmation` section of configs/policy.yaml: `existence` (the particle mass
    from which a seen landmark counts as there), `least` (below it, when looking has not settled
    it, the robot has not arrived), `max_looks` (per place and clause), `same_object_m` and
    `look_within_m`; `reach` (m) is how near the robot the landmark must be for a stop to be at
    it (the features' `near_radius`). An uncertain landmark within the larger of the two is
    looked at.
    """

    def __init__(self, config: dict, reach: float):
        self.existence = float(config["existence"])
        self.least = float(config["least"])
        self.max_looks = int(config["max_looks"])
        self.same_object = float(config["same_object_m"])
        self.reach = float(reach)
        self.within = float(config["look_within_m"])
        if not (0.0 <= self.least <= self.existence <= 1.0 and self.max_looks >= 0 and self.reach > 0
                and self.same_object > 0 and self.within >= 0):
            raise ValueError(f"confirmation: need 0 <= least <= existence <= 1, max_looks >= 0, same_object_m > 0, "
                             f"look_within_m >= 0 and reach > 0, got {config} and reach {reach}")
        self.reset()

    def reset(self) -> None:
        self._made: dict[tuple, int] = {}           # (command, clause, place) → looks made there
        self._last: Optional[tuple] = None          # (command, observation_seq) a look was decided on

    def after_look(self, distribution: MapDistribution) -> bool:
        """Whether `distribution` is the one the last look's observation brought: the robot is
        where it decided before, so its history has no new decision place."""
        return self._last is not None and self._last == (distribution.command_id, distribution.observation_seq - 1)

    def review(self, candidate: Candidate, distribution: MapDistribution, sdc_index: int) -> Review:
        """Whether to look again before this stop, or not to stop here; a look made is counted."""
        if candidate.kind != "stop" or candidate.landmark is None:
            return Review()
        robot = np.array([distribution.robot.x, distribution.robot.y])
        near = [s for s in sightings(distribution, candidate.landmark, self.same_object)
                if math.dist(s.at, robot) <= max(self.reach, self.within)]
        if not near or max(s.mass for s in near) >= self.existence:
            return Review()                         # nothing seen here to confirm, or it is confirmed
        target = max(near, key=lambda s: s.mass)
        key = (distribution.command_id, sdc_index, distribution.places.visited)
        if self._made.get(key, 0) >= self.max_looks:
            return Review(refused=target.mass < self.least)
        self._made[key] = self._made.get(key, 0) + 1
        self._last = (distribution.command_id, distribution.observation_seq)
        return Review(heading=math.atan2(target.at[1] - robot[1], target.at[0] - robot[0]))
