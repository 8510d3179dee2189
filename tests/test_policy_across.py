"""Going back across clauses (thesis §9.3) over the real loop: a clause stopped at the wrong cone
is reopened when the next clause's hydrant cannot be grounded from there (policy/across.py)."""

import math
import queue

import pytest

from bridge import keys
from bridge.config import config_path
from bridge.messages import (SDC, Annotations, Command, MapDistribution, MapNode, Parse, Particle, PlaceNode, Places,
                             RobotEstimate, Status)
from bridge.session import Peer
from bridge.sim import detector
from bridge.sim.config import load_config as sim_config
from bridge.sim.world import load_world
from policy.across import Across
from policy.decision import Policy
from policy.experiments.across import CONDITIONS, across_rows, format_rows
from policy.runs.episode import run_episode
from policy.runs.follow import COMPONENTS, local_peers, wait_alive, wait_for_reader
from policy.runs.record import reached, score_against
from policy.settings import settings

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
    across = Across(dict(settings("across"), reopen=reopen))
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


ON_ITS_OWN = 1      # a seed whose policy stops at the south cone by itself, and without reopening never arrives


def test_on_its_own_the_policy_reopens_a_wrong_stop_and_arrives(world, policy):
    config = {"detector": detector.characterization(world, sim_config())}
    run = score_against(run_episode(world, world.command, policy, config, seed=ON_ITS_OWN), world)
    assert [r.sdc_index for r in run.reopened] == [0] and reached(run)


def test_over_the_wire_the_policy_says_reopened_and_arrives(world):
    config = {"detector": detector.characterization(world, sim_config())}
    with local_peers(world, seed=ON_ITS_OWN, max_steps=40, mapper_config=config) as (endpoint, sim):
        with Peer("user", connect=[endpoint]) as peer:
            events = queue.Queue()
            peer.subscribe(keys.status(peer.robot), lambda k, p: events.put(Status.from_json(p)))
            wait_alive(peer, COMPONENTS, 20.0)
            wait_for_reader(peer, keys.command(peer.robot), 20.0)
            peer.put(keys.command(peer.robot), Command(text=world.command, id="across-1"))
            seen = []
            while not seen or seen[-1].event not in ("arrived", "gave_up"):
                event = events.get(timeout=120.0)
                if event.component == "policy":
                    seen.append(event)
    reopened = [s for s in seen if s.event == "reopened"]
    assert len(reopened) == 1 and reopened[0].detail["sdc"] == 1 and reopened[0].detail["command_id"] == "across-1"
    assert seen[-1].event == "arrived"
    goal = world.goal
    assert math.dist(sim.robot.pose[:2], (goal.x, goal.y)) <= 1.5


def test_the_bench_rows_put_each_seed_both_ways_and_count_the_reopened_ones():
    rows = across_rows(2, seed=0)                  # seed 1 reopens (ON_ITS_OWN), seed 0 does not
    assert [r["condition"] for r in rows] == list(CONDITIONS)
    final, reopening = rows
    assert final["all"]["runs"] == reopening["all"]["runs"] == 2
    assert final["reopened"]["runs"] == reopening["reopened"]["runs"] == 1
    assert final["reopened"]["success"] == 0.0 and reopening["reopened"]["success"] == 100.0
    assert "reopening" in format_rows(rows)


# a hand-built belief: two cones, the robot stopped at the one at (4, -2); a hydrant seen, or not
TWO_CLAUSES = Parse(command_id="c1", text="go to the cone, then go to the hydrant",
                    sdcs=[SDC(verb="go", relation="to", landmark="cone"), SDC(verb="go", relation="to", landmark="hydrant")],
                    annotations=Annotations(command_id="c1"))
COV = ((0.01, 0.0), (0.0, 0.01))


def stopped_belief(seq: int, hydrant=None, mass_on_other: float = 0.5) -> MapDistribution:
    cones = [MapNode("L1", "object", "cone", "observed", (4.0, -2.0), COV),
             MapNode("L2", "object", "cone", "observed", (4.0, 2.0), COV)]
    extra = [hydrant] if hydrant is not None else []
    places = Places("p0", [PlaceNode("p0", 4.0, -2.0)], [])
    return MapDistribution(seq=seq, observation_seq=seq, stamp=0.0, ess=2.0, robot=RobotEstimate(4.0, -2.0, 0.0),
                           places=places, command_id="c1",
                           particles=[Particle(1.0 - mass_on_other, cones[:1] + extra),
                                      Particle(mass_on_other, cones + extra)])


def looked(across: Across, hydrant=None, decisions: int = 3, mass_on_other: float = 0.5):
    across.stopped(0, stopped_belief(0, hydrant, mass_on_other))
    out = None
    for seq in range(decisions):
        out = across.consider(TWO_CLAUSES, 1, stopped_belief(seq, hydrant, mass_on_other))
    return out


def test_the_trigger_reopens_at_the_other_cone_once_the_clause_has_looked():
    across = Across()
    reopened = looked(across)
    assert reopened is not None and reopened.sdc_index == 0 and reopened.to == (4.0, 2.0) and reopened.reach == 0.0
    view = across.view(stopped_belief(3), 0)
    assert {n.id for p in view.particles for n in p.nodes if n.label == "cone"} == {"L2"}   # the other cone alone
    assert across.consider(TWO_CLAUSES, 1, stopped_belief(4)) is None       # at most once


def test_the_trigger_waits_for_new_looks_not_repeated_decisions():
    across = Across()
    across.stopped(0, stopped_belief(0))
    for _ in range(5):                                           # the same state decided again and again
        assert across.consider(TWO_CLAUSES, 1, stopped_belief(0)) is None


@pytest.mark.parametrize("hydrant, mass_on_other", [
    (MapNode("L3", "object", "hydrant", "observed", (9.0, 9.0), COV), 0.5),      # seen, however far: go on to it
    (MapNode("h0", "object", "hydrant", "hypothesized", (5.0, -4.0), COV), 0.5),  # still expected near the stop
    (None, 0.1),                                                                   # the other cone holds little mass
])
def test_the_trigger_keeps_the_stop_when_the_clause_can_still_be_grounded_or_nothing_else_could_end_it(
        hydrant, mass_on_other):
    assert looked(Across(), hydrant, mass_on_other=mass_on_other) is None
