"""Going back across clauses (thesis §9.3) over the real loop: a clause stopped at the wrong cone
is reopened when the next clause's hydrant cannot be grounded from there (policy/across.py)."""

import math

import pytest

from bridge.config import config_path
from bridge.sim import detector
from bridge.sim.config import load_config as sim_config
from bridge.sim.world import load_world
from policy.across import Across
from policy.decision import Policy
from policy.runs.episode import run_episode
from policy.runs.record import reached, score_against

WRONG_CONE = (5.0, 3.0)        # the south cone: the hydrant is in the north room, out of its sight


@pytest.fixture(scope="module")
def world():
    return load_world(config_path("worlds/two_cones.yaml"))


@pytest.fixture(scope="module")
def policy():
    return Policy()


class WrongStop:
    """Drives clause 0 to the south cone and stops there (a wrong first stop, as the policy might
    make), then lets the policy decide everything after it."""

    def __init__(self, world):
        self.origin = world.robot
        self.done = False

    def __call__(self, decision, distribution, sdc_index, robot):
        if self.done or sdc_index != 0:
            self.done = True
            return None
        if math.hypot(robot.pose[0] - WRONG_CONE[0], robot.pose[1] - WRONG_CONE[1]) <= 1.0:
            return next(i for i, c in enumerate(decision.candidates) if c.kind == "stop")
        places = {p.id: (p.x + self.origin[0], p.y + self.origin[1]) for p in distribution.places.nodes}
        moves = [i for i, c in enumerate(decision.candidates) if c.kind != "stop"]
        return min(moves, key=lambda i: math.dist(places[decision.candidates[i].target], WRONG_CONE))


def follow(world, policy, reopen: bool, seed: int = 0):
    config = {"detector": detector.characterization(world, sim_config())}
    across = Across(dict(Across().config, reopen=reopen))
    run = run_episode(world, world.command, policy, config, seed=seed, observer=WrongStop(world), across=across)
    return score_against(run, world)


def clause_stops(run, sdc_index: int) -> list:
    return [s.pose for s in run.steps if s.action.kind == "stop" and s.action.sdc_index == sdc_index]


def test_a_stop_the_next_clause_cannot_be_grounded_from_is_reopened_at_the_other_cone(world, policy):
    run = follow(world, policy, reopen=True)
    assert len(run.reopened) == 1
    reopened = run.reopened[0]
    assert reopened.sdc_index == 0 and reopened.reach < Across().config["max_reach_mass"]
    first, again = clause_stops(run, 0)
    cones = {o.id: (o.x, o.y) for o in world.objects if o.label == "cone"}
    assert math.dist(first[:2], WRONG_CONE) <= 1.0
    assert math.dist(again[:2], cones["cone1"]) <= 2.0          # the clause ended again, at the north cone
    assert run.end_event == "arrived" and reached(run)


def test_with_reopening_off_the_first_stop_is_final_and_the_hydrant_is_found_the_long_way(world, policy):
    run = follow(world, policy, reopen=False)
    assert run.reopened == [] and len(clause_stops(run, 0)) == 1
    assert run.distance > follow(world, policy, reopen=True).distance


def test_no_stop_is_reopened_before_the_next_clause_has_looked(world, policy):
    run = follow(world, policy, reopen=True)
    first_stop = next(i for i, s in enumerate(run.steps) if s.action.kind == "stop")
    looked = next(i for i, s in enumerate(run.steps[first_stop + 1:]) if s.action.sdc_index == 0)
    assert looked == int(Across().config["min_decisions"])
