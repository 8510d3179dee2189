"""A constrained clause in process: the one episode loop decides it as the policy peer does.

Real language, mapper, GTSAM and simulated robot in a generated town; no Zenoh (the wire twin
is tests/test_costmaps_peer.py).
"""

import dataclasses
import math

import language
from bridge.sim.worlds import town
from policy.costmaps.clauses import ConstrainedClauses
from policy.costmaps.model import DEFAULT_MODEL
from policy.decision import Policy
from policy.experiments import ch8
from policy.runs.episode import run_episode
from policy.runs.record import SUCCESS_RADIUS_M

TOWN_SEED, SHAPE = 3, "right-car-barrel-behind"


def _task(world, mode="quickly"):
    return next(t for t in world.raw["tasks"] if t["shape"] == SHAPE and t["mode"] == mode)


def test_a_constrained_clause_is_planned_on_cost_maps_and_reaches_its_goal():
    world = town.generate(seed=TOWN_SEED)
    task = _task(world)
    clauses = ConstrainedClauses()
    run = run_episode(world, task["text"], Policy(), seed=0, max_steps=30, clauses=clauses)
    assert run.end_event == "arrived", run.rejected
    barrel = world.object(task["goal"]["object"])
    assert math.dist(run.end_pose[:2], (barrel.x, barrel.y)) <= SUCCESS_RADIUS_M
    state = clauses.state(run.command_id, 0)
    assert len(state.frames) == run.decisions          # every decision was the cost-map planner's
    assert state.frames[0].terms == ["base", "mode:quickly", "constraint:right of"]
    assert run.steps[-1].action.kind == "stop" and all(s.action.kind == "explore" for s in run.steps[:-1])


def test_an_unconstrained_clause_goes_to_the_place_graph_policy_unless_every_clause_is_planned():
    world = town.generate(seed=TOWN_SEED)
    parse = language.read(_task(world)["text"], "plain")
    parse = dataclasses.replace(parse, sdcs=[dataclasses.replace(s, constraints=[], mode=None) for s in parse.sdcs])
    by_policy, by_planner = ConstrainedClauses(), ConstrainedClauses(every_clause=True)
    run = run_episode(world, parse.text, Policy(), seed=0, max_steps=1, parse=parse, clauses=by_policy)
    assert run.decisions == 1 and by_policy.state(run.command_id, 0) is None
    run = run_episode(world, parse.text, Policy(), seed=0, max_steps=1, parse=parse, clauses=by_planner)
    assert [f.terms for f in by_planner.state(run.command_id, 0).frames] == [["base"]]


def test_a_building_goal_ends_beside_its_walls():
    world = town.generate(seed=1)            # its main building is L-shaped
    task = next(t for t in world.raw["tasks"] if t["shape"] == "building-near-barrel" and t["mode"] == "quickly")
    run, _ = ch8.follow(world, task, "ours", str(DEFAULT_MODEL), Policy(), seed=1, max_steps=30)
    assert run.end_event == "arrived"
    building = world.object("building1")
    assert ch8.goal_distance(world, task, (building.x, building.y), run.end_pose[:2]) <= SUCCESS_RADIUS_M
