"""The cost-map side of a decision: clauses that say how to go are planned on cost maps.

A clause with a navigation mode or path constraints (docs/contracts.md, what a clause carries)
is decided by `plan.plan_action` on the learned cost maps (thesis Ch. 8); every other clause
stays with the place-graph policy. The policy peer and the in-process episode
(policy/runs/episode.py) both ask `handles` and `decide`, so a bench decides as the wire does.
One `ClauseState` per clause of the current command keeps where the clause started, what was
searched and every cost map it planned on.
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

from bridge.messages import SDC, Action, CostMap, MapDistribution

from .model import DEFAULT_MODEL, CostModel, uses_costmaps
from .plan import ClauseState, plan_action


class ConstrainedClauses:
    """`every_clause` plans clauses without a mode or constraints on cost maps too (their `base`
    term only): the bench's "constraints ignored" baseline, the same planner without the terms."""

    def __init__(self, model_path: Optional[str | Path] = None, every_clause: bool = False):
        self.model_path = Path(model_path or DEFAULT_MODEL)
        self.every_clause = every_clause
        self._model: Optional[CostModel] = None
        self._states: dict[tuple, ClauseState] = {}

    def handles(self, sdc: SDC) -> bool:
        return self.every_clause or uses_costmaps(sdc)

    def reset(self) -> None:
        self._states.clear()

    def decide(self, command_id: Optional[str], sdc_index: int, sdc: SDC,
               distribution: MapDistribution) -> tuple[Action, CostMap]:
        """The clause's next action and the cost map it was planned on."""
        if self._model is None:
            self._model = CostModel.load(self.model_path)
        state = self._states.setdefault((command_id, sdc_index), ClauseState())
        action = plan_action(sdc, sdc_index, command_id, distribution, state, self._model)
        return action, state.costmap

    def state(self, command_id: Optional[str], sdc_index: int) -> Optional[ClauseState]:
        """What the clause's planning kept (replans, cost maps), None when it was never planned."""
        return self._states.get((command_id, sdc_index))
