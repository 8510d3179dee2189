"""A constrained clause over real Zenoh: mapper, policy and simulated robot peers in a town.

The language package reads "stay to the right of the car; navigate quickly to a traffic barrel
that is behind the car" (its constraint and mode) and the test puts that parse on the wire.
"""

import queue

import language
from bridge import keys
from bridge.messages import CostMap, Status
from bridge.sim import peer as sim_peer
from bridge.sim.worlds import town
from conftest import wait_until
from mapper import daemon as mapper_daemon
from policy.peer import serve
from policy.runs.record import SUCCESS_RADIUS_M

TOWN_SEED, SHAPE = 3, "right-car-barrel-behind"


def test_policy_peer_plans_a_constrained_clause_on_cost_maps(make_peer):
    world = town.generate(seed=TOWN_SEED)
    task = next(t for t in world.raw["tasks"] if t["shape"] == SHAPE and t["mode"] == "quickly")
    mapper_p, policy_p, robot_p, language_p, user = (make_peer(n) for n in ("mapper", "policy", "robot-sim",
                                                                          "language", "user"))
    costmaps, statuses = queue.Queue(), []
    user.subscribe(keys.policy_costmap(), lambda k, p: costmaps.put(CostMap.from_json(p)))
    user.subscribe(keys.status(), lambda k, p: statuses.append(Status.from_json(p)))
    served = [mapper_daemon.serve(mapper_p, seed=0), serve(policy_p, seed=0)]
    sim = sim_peer.serve(robot_p, world, seed=0)
    try:
        parse = language.read(task["text"], "ch8")
        assert parse.sdcs[0].mode == "quickly" and parse.sdcs[0].constraints

        def taken():
            if served[1].parse is not None and served[1].parse.command_id == "ch8":
                return True
            language_p.put(keys.annotations(), parse.annotations)
            language_p.put(keys.language_parse(), parse)
            return False

        wait_until(taken, 10, interval=0.3)
        ended = wait_until(lambda: [s for s in statuses if s.event in ("arrived", "gave_up")
                                    and s.component == "policy"], 180, interval=0.2)
        assert ended[0].event == "arrived", ended[0].detail
        first = costmaps.get(timeout=5)
        assert first.command_id == "ch8" and first.terms == ["base", "mode:quickly", "constraint:right of"]
        assert first.values().shape == (first.ny, first.nx) and first.path
        barrel = world.object(task["goal"]["object"])
        x, y, _ = sim.robot.pose
        assert ((x - barrel.x) ** 2 + (y - barrel.y) ** 2) ** 0.5 <= SUCCESS_RADIUS_M
    finally:
        sim.close()
        for handle in reversed(served):
            handle.close()
