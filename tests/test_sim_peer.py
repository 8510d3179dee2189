"""The robot-sim peer over real in-process Zenoh: hand-written actions in, observations out."""

import math
import queue

import pytest

from bridge import keys
from bridge.messages import Action, ErrorReport, Observation, Status
from bridge.sim import geometry as geo
from bridge.sim import peer as sim_peer
from bridge.sim.world import load_world
from tests.conftest import wait_until

WORLD = {
    "name": "peer-test", "robot": {"x": 1.0, "y": 1.0, "theta": 0.0},
    "sensor": {"range": 3.0, "fov_deg": 120},
    "walls": [[[0.5, 0.5], [10.5, 0.5], [10.5, 2.5], [0.5, 2.5], [0.5, 0.5]], [[6.5, 0.5], [6.5, 1.6]]],
    "objects": [{"id": "h", "label": "hydrant", "x": 8.0, "y": 1.0}, {"id": "c", "label": "cone", "x": 3.0, "y": 2.0}],
    "places": {"grid": 1.0},
}


def collect(peer, key, cls):
    inbox = queue.Queue()
    peer.subscribe(key, lambda k, payload: inbox.put(cls.from_json(payload)))
    return inbox


def take(inbox, predicate, timeout=5.0):
    """The first message matching `predicate` (earlier ones are dropped)."""
    def hit():
        while True:
            try:
                msg = inbox.get_nowait()
            except queue.Empty:
                return None
            if predicate(msg):
                return msg
    return wait_until(hit, timeout)


def send(peer, sdc_index=0, **fields):
    peer.put(keys.policy_action(), Action(command_id="t1", sdc_index=sdc_index, **fields))


def expected_detections(world, pose):
    out = []
    for o in world.objects:
        x, y = geo.to_frame(pose, o.x, o.y)
        if math.hypot(x, y) <= world.sensor.range and abs(math.atan2(y, x)) <= world.sensor.fov / 2 \
                and geo.line_of_sight(pose[:2], (o.x, o.y), world.segments):
            out.append((o.label, round(x, 6), round(y, 6)))
    return sorted(out)


def test_sim_peer_executes_actions_and_reports_observations(make_peer):
    world = load_world(WORLD)
    user = make_peer("tester")
    observations = collect(user, keys.observations(), Observation)
    statuses = collect(user, keys.status(), Status)
    errors = collect(user, keys.errors(), ErrorReport)
    server = sim_peer.serve(make_peer("robot-sim"), world, seed=0, noise=False)
    try:
        first = take(observations, lambda o: o.seq == 0)
        assert user.wait_for_reader(keys.policy_action(), 5.0)   # else the first action could go unheard
        assert first.places.visited == "g0_0"
        assert sorted((d.label, round(d.x, 6), round(d.y, 6)) for d in first.detections) == \
            expected_detections(world, world.robot)

        send(user, kind="explore", target="g3_0", path=["g0_0", "g1_0", "g2_0", "g3_0"])
        done = take(statuses, lambda s: s.event == "action_done")
        assert done.detail["observation_seq"] == 3 and done.detail["place"] == "g3_0"
        assert done.detail["pose"] == pytest.approx([4.0, 1.0, 0.0])
        assert done.detail["distance"] == pytest.approx(3.0) and done.detail["sim_time"] > 0
        moved = [take(observations, lambda o, s=s: o.seq == s) for s in (1, 2, 3)]
        assert [o.places.visited for o in moved] == ["g1_0", "g2_0", "g3_0"]
        for o, pose in zip(moved, server.robot.trajectory[1:]):
            assert sorted((d.label, round(d.x, 6), round(d.y, 6)) for d in o.detections) == \
                expected_detections(world, pose)
            assert o.odometry.dx == pytest.approx(1.0) and o.odometry.dy == pytest.approx(0.0)
        assert "hydrant" not in [d.label for o in moved for d in o.detections]  # 4 m away: out of range

        # an invalid action is refused on errors and moves nothing
        send(user, kind="explore", target="g9_0", path=["g9_0"])
        report = take(errors, lambda e: e.key == keys.policy_action())
        assert "g9_0" in report.reason and server.robot.place == "g3_0"
        # a malformed payload too
        user.put(keys.policy_action(), '{"schema": "langmap.action/1", "sdc_index": 0, "kind": "fly"}')
        take(errors, lambda e: e.field in ("command_id", "kind"))

        send(user, kind="stop", target=None)
        stopped = take(statuses, lambda s: s.event == "stopped")
        assert stopped.detail["place"] == "g3_0" and stopped.detail["observation_seq"] == 3

        # idle: the latest observation is republished with the same seq
        again = take(observations, lambda o: True, timeout=3.0)
        assert again.seq == 3 and again.places.visited == "g3_0"

        # the next SDC's move: the run record breaks the path where it began
        send(user, sdc_index=1, kind="explore", target="g4_0", path=["g3_0", "g4_0"])
        take(statuses, lambda s: s.event == "action_done" and s.detail["observation_seq"] == 4)
        record = server.run_record()
        assert record["sdc_breaks"] == [3] and len(record["points"]) == 5
        assert record["distance"] == pytest.approx(4.0)
    finally:
        server.close()
