"""Load: a flood of observations is folded by coalescing odometry, never by dropping
detections or annotations; the bounded inbox compacts itself instead of refusing samples."""

import json
import math

import gtsam
import numpy as np

from bridge import keys
from bridge.messages import Annotations, Entity, Observation
from mapper.coalesce import merge
from mapper.config import load_config
from mapper.core import Mapper
from mapper.daemon import serve
from mapper.inbox import Inbox
from mapper.scripted import ScriptedRobot
from tests.conftest import wait_until

CONFIG = load_config({"particles": 10})
LABELS = ["cone", "chair", "door", "table", "plant"]


def corridor(n=40, seed=4):
    """Objects 0.5–2 m either side of the robot's line (none so close that it has no bearing)."""
    rng = np.random.default_rng(seed)
    ys = rng.uniform(0.5, 2.0, n) * rng.choice([-1.0, 1.0], n)
    return [(LABELS[i % len(LABELS)], float(x), float(y)) for i, (x, y) in enumerate(zip(np.linspace(1.0, 30.0, n), ys))]


def drive(robot, count, step=0.02):
    """`count` observations along the corridor and back, `step` metres apart."""
    out, x, direction = [], 0.0, 1.0
    for _ in range(count):
        if not 0.0 <= x + direction * step <= 31.0:
            direction = -direction
        x += direction * step
        out.append(robot.move((x, 0.0, 0.0 if direction > 0 else math.pi)))
    return out


def test_a_flood_of_5000_observations_folds_every_detection(make_peer):
    service = serve(make_peer("mapper"), config={"particles": 10}, seed=0)
    try:
        flood(service, make_peer("robot"))
    finally:
        service.close()


def flood(service, client):
    assert client.wait_alive(["mapper"], 5.0) == set()
    world = corridor()
    observations = drive(ScriptedRobot(world, sensor_range=3.0), 5000)
    sent = sum(len(o.detections) for o in observations)
    for i, obs in enumerate(observations):      # as fast as the wire takes them
        client.put(keys.observations(), obs, block=True)
        if i == 2500:
            client.put(keys.annotations(), Annotations(command_id="mid", entities=[Entity(ref="e0", label="hydrant")]),
                       block=True)

    def summary():
        replies = [r for r in client.query(keys.map_query() + "?summary", timeout=5.0) if r.ok]
        return json.loads(replies[0].payload) if replies else None

    done = wait_until(lambda: (s := summary()) and s["observation_seq"] == 4999 and s["queue"] == 0 and s, timeout=60)
    assert done["folded_detections"] == sent and done["dropped"] == 0
    assert done["received"] == 5001 and done["folded_annotations"] == 1 and done["command_id"] == "mid"
    assert done["coalesced"] > 0                 # it degraded by coalescing, and said so
    assert done["folded_observations"] + done["coalesced"] == 5000
    assert done["lag"] == 0.0
    best = max(service.mapper.particles, key=lambda p: p.log_weight)
    mapped = [n for n in best.nodes.values() if n.status == "observed" and n.kind == "object"]
    seen = {label for label, x, y in world if x <= 31.0 + 3.0}
    assert {n.label for n in mapped} == seen
    # carried detections of one object mostly stay one object; how much is coalesced depends on
    # how far the worker falls behind, so the bound allows some duplicates under a slow machine
    assert len(mapped) <= 2 * len(world)
    # the annotation hypothesized a hydrant (the corridor has none); the 2,500 observations after
    # it may rule every hypothesis out by negative information, so count what was created
    assert all(p.next_hypothesis >= 1 for p in service.mapper.particles)
    assert all(n.status == "hypothesized" for p in service.mapper.particles for n in p.nodes.values()
               if n.label == "hydrant")


def test_a_carried_detection_stays_where_it_was_in_the_map():
    robot = ScriptedRobot([("cone", 3.0, 1.0)], fov=2 * math.pi)
    a = robot.move((1.0, 0.5, 0.4))
    robot.objects = [("chair", 5.0, -1.0)]
    b = robot.move((2.0, 1.5, 1.2))
    c = merge(a, b, CONFIG["association"]["gate_chi2"])
    assert c.seq == b.seq and len(c.detections) == 2
    pose = gtsam.Pose2(c.odometry.dx, c.odometry.dy, c.odometry.dtheta)   # from the start pose, the origin
    assert np.allclose([pose.x(), pose.y(), pose.theta()], [2.0, 1.5, 1.2])
    cone = next(d for d in c.detections if d.label == "cone")
    assert np.allclose(pose.transformFrom(np.array([cone.x, cone.y])), [3.0, 1.0])
    assert cone.sigma[0] > a.detections[0].sigma[0]               # carried: grown by the later step's noise
    assert all(s > t for s, t in zip(c.odometry.sigma, b.odometry.sigma))


def test_a_full_inbox_compacts_observations_and_keeps_annotations_in_order():
    mapper = Mapper(CONFIG, seed=0)
    inbox = Inbox(10, 1000, mapper.checked, CONFIG["limits"], CONFIG["association"]["gate_chi2"])
    observations = drive(ScriptedRobot(corridor(), sensor_range=3.0), 40, step=0.1)
    annotation = Annotations(command_id="a", entities=[Entity(ref="e0", label="door")])
    for i, obs in enumerate(observations):
        inbox.put_nowait((keys.observations(), obs.to_json().encode()))
        if i == 19:
            inbox.put_nowait((keys.annotations(), annotation.to_json().encode()))
    assert len(inbox) <= 10 and inbox.received == 41
    entries = inbox.take(timeout=0.1)
    kinds = [e.kind for e in entries]
    assert kinds.count("annotations") == 1
    before = entries[:kinds.index("annotations")]
    assert before[-1].message.seq == 19 and sum(e.observations for e in before) == 20
    assert sum(e.detections for e in entries) == sum(len(o.detections) for o in observations)
    assert entries[-1].message.seq == 39 and all(isinstance(e.message, (Observation, Annotations)) for e in entries)
    for entry in entries:                        # the coalesced observations fold like any other
        (mapper.fold_observation if entry.kind == "observations" else mapper.fold_annotations)(entry.message)
    assert mapper.observation_seq == 39 and mapper.command_id == "a"
