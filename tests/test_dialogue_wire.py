"""Questions over real Zenoh: robot-sim, mapper, language, policy (asking) and oracle peers.

"go to the hydrant" in a room with two: asked, the oracle answers from the world's goal, and the
robot ends at the hydrant the answer picked out of the options. In process, the same world's run
without the answer stops at the other hydrant (tests/test_policy_questions.py); over the wire,
where the mapper folds at the wire's pace, only that nothing is asked without `--ask` is asserted.
"""

import math
import queue

from bridge import keys
from bridge.messages import ErrorReport, Question, Status
from bridge.sim import oracle as oracle_peer
from bridge.sim import peer as sim_peer
from bridge.sim.worlds import hydrant_cone
from conftest import wait_until
from language import peer as language_peer
from mapper import daemon as mapper_daemon
from policy.peer import serve
from policy.runs.record import SUCCESS_RADIUS_M

SEED = 3   # a generated 2H1C world whose first hydrant in sight is not the one meant


def follow(make_peer, ask: bool):
    world = hydrant_cone.generate("2H1C", seed=SEED, sensor_range=3.0)
    peers = {n: make_peer(n) for n in ("mapper", "policy", "robot-sim", "language", "oracle", "user")}
    user = peers["user"]
    statuses, questions, errors = [], queue.Queue(), queue.Queue()
    user.subscribe(keys.status(), lambda k, p: statuses.append(Status.from_json(p)))
    user.subscribe(keys.question(), lambda k, p: questions.put(Question.from_json(p)))
    user.subscribe(keys.errors(), lambda k, p: errors.put(ErrorReport.from_json(p)))
    served = [mapper_daemon.serve(peers["mapper"], seed=SEED), language_peer.serve(peers["language"]),
              serve(peers["policy"], seed=SEED, ask=ask)]
    oracle = oracle_peer.serve(peers["oracle"], world)
    sim = sim_peer.serve(peers["robot-sim"], world, seed=SEED)
    try:
        assert user.put_when_read(keys.command(), '{"text": "go to the hydrant", "id": "hydrant"}', 10)
        ended = wait_until(lambda: [s for s in statuses if s.event in ("arrived", "gave_up")
                                    and s.component == "policy"], 240, interval=0.2)
        x, y, _ = sim.robot.pose
        return world, ended[0], math.dist((x, y), (world.goal.x, world.goal.y)), statuses, questions, errors, oracle
    finally:
        sim.close()
        for handle in reversed(served):
            handle.close()


def test_the_oracles_answer_changes_the_goal(make_peer):
    world, end, miss, statuses, questions, errors, oracle = follow(make_peer, ask=True)
    question = questions.get(timeout=5)
    assert question.command_id == "hydrant" and len(question.options) >= 2
    assert oracle.answered and oracle.answered[0][0] == question.question_id
    answered = [s for s in statuses if s.event == "answered"]
    assert answered and answered[0].detail["question_id"] == question.question_id
    picked = next(o for o in question.options if o.label == answered[0].detail["option"])
    others = [o for o in question.options if o is not picked]
    x0, y0, _ = world.robot                        # the map frame: the start pose, facing +x
    assert picked.at is None or math.dist((picked.at[0] + x0, picked.at[1] + y0), (world.goal.x, world.goal.y)) <= 2
    assert all(o.at is None or math.dist((o.at[0] + x0, o.at[1] + y0), (world.goal.x, world.goal.y)) > 2
               for o in others)
    assert end.event == "arrived" and miss <= SUCCESS_RADIUS_M
    assert questions.empty()          # one question, never asked again
    assert not [e for e in errors.queue if e.key == keys.answer()]   # the oracle's answer was taken


def test_without_ask_the_policy_asks_nothing(make_peer):
    world, end, miss, statuses, questions, errors, oracle = follow(make_peer, ask=False)
    assert questions.empty() and not oracle.answered
    assert end.event == "arrived" and not [s for s in statuses if s.event == "question"]
