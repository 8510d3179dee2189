"""Going back across clauses (thesis §9.3): the stop that ended a clause is not final.

"The transition between clauses (with the stop action) is final" is the thesis' own account of
why a wrong stop sinks a direction. Here a stop that ended clause j is kept with where it ended.
While clause j+1 is followed, the belief says whether its landmark can be found from there: the
particle mass of maps holding an instance of it seen, or hypothesized within `reach_m` of that
stop (what the robot has looked at around the stop without seeing it took the rest). When, after `min_decisions` decisions of clause j+1, that mass is below `max_reach_mass`
and clause j's landmark has another observed alternative holding at least `min_share` of the
mass now (policy/questions.py, `grounding_belief`), clause j is reopened at that alternative:
the policy decides it again on a view of the distribution where its landmark is that object
alone (`questions.conditioned`), stops there, and follows clause j+1 from the new stop. Each
stop is reopened at most once, so the robot never goes back and forth between two.
The same code in process (policy/runs/episode.py) and on the wire (policy/peer.py).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from bridge.messages import MapDistribution, Parse, QuestionOption
from .questions import Alternative, Grounded, conditioned, grounding_belief, label_matcher
from .settings import settings


@dataclass
class Ended:
    """Where a stop ended a clause, and how many decisions the next clause has made since."""

    at: np.ndarray
    decisions: int = 0
    seen_seq: Optional[int] = None      # the observation the last decision counted was made on


@dataclass(frozen=True)
class Reopened:
    """Clause `sdc_index` reopened: the later clause's landmark had `reach` mass near where it
    ended (`left`), and it goes on to the alternative at `to`."""

    sdc_index: int
    left: tuple[float, float]
    to: tuple[float, float]
    reach: float
    share: float


def robot_at(distribution: MapDistribution) -> np.ndarray:
    return np.array([distribution.robot.x, distribution.robot.y], dtype=float)


def reach_mass(distribution: MapDistribution, matches: Callable[[str], bool], at: np.ndarray, reach_m: float) -> float:
    """The particle mass of maps in which the landmark can still be grounded from a stop at `at`:
    an object of it seen (anywhere: the clause goes on to it), or one hypothesized within `reach_m`."""
    def grounds(node) -> bool:
        return node.kind == "object" and matches(node.label) and (
            node.status == "observed" or float(np.hypot(*(np.asarray(node.mean, float) - at))) <= reach_m)
    return float(sum(p.weight for p in distribution.particles if any(map(grounds, p.nodes))))


def option(alternative: Alternative, label: str) -> QuestionOption:
    at = alternative.at
    return QuestionOption(label, f"the {label} at ({at[0]:.1f}, {at[1]:.1f})", sorted(alternative.node_ids),
                          (float(at[0]), float(at[1])))


class Across:
    """The stops of the command being followed, and the clauses reopened in it."""

    def __init__(self, config: Optional[dict] = None):
        self.config = config or settings("across")
        self.reset(None)

    def reset(self, command_id: Optional[str]) -> None:
        self.command_id = command_id
        self.ended: dict[int, Ended] = {}
        self.reopened: dict[int, Grounded] = {}

    def matcher(self, label: str) -> Callable[[str], bool]:
        return label_matcher(label, float(self.config["label_match"]))

    def stopped(self, sdc_index: int, distribution: MapDistribution) -> None:
        """A stop ended clause `sdc_index` (not the last): keep where, unless it was reopened already."""
        if sdc_index not in self.reopened:
            self.ended[sdc_index] = Ended(robot_at(distribution))

    def consider(self, parse: Parse, sdc_index: int, distribution: MapDistribution) -> Optional[Reopened]:
        """Before a decision on clause `sdc_index`: the earlier clause reopened (its grounding kept
        for `view`), or None to go on with this one. Counts the decision, once per observation."""
        earlier_index = sdc_index - 1
        ended = self.ended.get(earlier_index)
        if ended is None or not self.config["reopen"]:
            return None
        if distribution.observation_seq != ended.seen_seq:     # deciding the same state again is no new look
            ended.decisions, ended.seen_seq = ended.decisions + 1, distribution.observation_seq
        later, earlier = parse.sdcs[sdc_index], parse.sdcs[earlier_index]
        c = self.config
        if later.landmark is None or earlier.landmark is None or ended.decisions <= int(c["min_decisions"]):
            return None
        reach = reach_mass(distribution, self.matcher(later.landmark), ended.at, float(c["reach_m"]))
        if reach >= float(c["max_reach_mass"]):
            return None
        same = float(c["same_object_m"])
        belief = [a for a in grounding_belief(distribution, earlier, self.matcher(earlier.landmark), same)
                  if a.at is not None]
        left = [a for a in belief if float(np.hypot(*(a.at - ended.at))) <= float(c["ended_at_m"])]
        others = [a for a in belief if all(a is not b for b in left) and a.mass >= float(c["min_share"])]
        if not others:
            return None
        to = others[0]
        self.reopened[earlier_index] = Grounded(earlier.landmark, option(to, earlier.landmark),
                                                  [option(a, earlier.landmark) for a in left])
        del self.ended[earlier_index]
        return Reopened(earlier_index, (float(ended.at[0]), float(ended.at[1])),
                        (float(to.at[0]), float(to.at[1])), round(reach, 3), round(to.mass, 3))

    def view(self, distribution: MapDistribution, sdc_index: int) -> MapDistribution:
        """The distribution the policy decides clause `sdc_index` on: as it is, or, for a reopened
        clause, with its landmark the alternative it was reopened at."""
        grounded = self.reopened.get(sdc_index)
        if grounded is None:
            return distribution
        return conditioned(distribution, grounded, self.matcher(grounded.label), float(self.config["same_object_m"]))
