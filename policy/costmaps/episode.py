"""One constrained clause followed in process over the real mapper and simulated robot.

The loop of policy/runs/episode.py with the cost-map planner deciding: the robot senses, the
mapper folds observations and the clause's annotations, `plan_action` decides on the
distribution, the robot moves along the plan's places. The bench and the tests call this; the
policy peer runs the same `plan_action` over Zenoh.
"""

from __future__ import annotations

from dataclasses import dataclass

from bridge.messages import SDC, Annotations, Entity, Relation
from bridge.sim.robot import SimRobot
from bridge.sim.world import World
from mapper import Mapper

from .model import CostModel
from .plan import ClauseState, plan_action


def clause_annotations(sdc: SDC, command_id: str) -> Annotations:
    """What the clause says exists, for the mapper: its goal, the goal's ground, the constraint
    landmarks (one entity per label), and the goal's relation to its ground."""
    labels = [sdc.landmark, sdc.nav_landmark, *(c.landmark for c in sdc.constraints)]
    refs: dict[str, str] = {}
    for label in labels:
        if label and label not in refs:
            refs[label] = f"e{len(refs)}"
    entities = [Entity(ref=r, label=label) for label, r in refs.items()]
    relations = [Relation(relation="to", figure=refs[sdc.landmark])] if sdc.landmark else []
    if sdc.landmark and sdc.nav_relation and sdc.nav_landmark:
        relations.append(Relation(relation=sdc.nav_relation, figure=refs[sdc.landmark], ground=refs[sdc.nav_landmark]))
    return Annotations(command_id=command_id, entities=entities, relations=relations)


@dataclass
class ClauseRun:
    """What happened: the true poses after each move, the planner's state, how it ended."""

    poses: list[tuple[float, float, float]]
    state: ClauseState
    end: str                              # arrived | gave_up
    distance: float
    decisions: int


def run_clause(world: World, sdc: SDC, model: CostModel, *, seed: int = 0, known_map: bool = False,
               max_steps: int = 60, command_id: str = "ch8") -> ClauseRun:
    mapper = Mapper(seed=seed)
    robot = SimRobot(world, seed=seed, known_map=known_map)
    mapper.fold_observation(robot.initial_observation())
    mapper.fold_annotations(clause_annotations(sdc, command_id))
    state = ClauseState()
    poses = [tuple(robot.pose)]
    end, decisions = "gave_up", 0
    while decisions < max_steps:
        try:
            action = plan_action(sdc, 0, command_id, mapper.distribution(), state, model)
        except ValueError:          # nothing left to look for: the run gives up, as the peer reports
            break
        decisions += 1
        if action.kind == "stop":
            end = "arrived"
            break
        for obs in robot.execute(action):
            mapper.fold_observation(obs)
        poses.append(tuple(robot.pose))
    return ClauseRun(poses, state, end, robot.distance, decisions)

