"""The policy peer's cost-map side: clauses that say how to go are planned on cost maps.

A clause with a navigation mode or path constraints (docs/contracts.md, what a clause carries)
is decided by `plan.plan_action` on the learned cost maps (thesis Ch. 8); every other clause
stays with the place-graph policy. One `ClauseState` per clause of the current command keeps
where the clause started and what was searched.
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

from bridge.messages import SDC, Action, CostMap, MapDistribution

from .model import DEFAULT_MODEL, CostModel, uses_costmaps
from .plan import ClauseState, plan_action


class ConstrainedClauses:
    def __init__(self, model_path: Optional[str | Path] = None):
        self.model_path = Path(model_path or DEFAULT_MODEL)
        self._model: Optional[CostModel] = None
        self._states: dict[tuple, ClauseState] = {}

    @staticmethod
    def handles(sdc: SDC) -> bool:
        return uses_costmaps(sdc)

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
