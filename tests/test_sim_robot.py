"""The simulated robot core: what it senses (range, fov, line of sight), places, motion."""

import math

import pytest

from bridge.messages import Action, Observation
from bridge.sim import geometry as geo
from bridge.sim.config import load_config
from bridge.sim.robot import REVEALED_RANGE_M, SimRobot
from bridge.sim.world import load_world


def world(objects, walls=(), fov_deg=90.0, rng=5.0, regions=None, places=None):
    return load_world({
        "name": "t",
        "robot": {"x": 0.0, "y": 0.0, "theta": 0.0},
        "sensor": {"range": rng, "fov_deg": fov_deg},
        "walls": [list(w) for w in walls],
        "objects": [{"id": f"o{i}", "label": label, "x": x, "y": y} for i, (label, x, y) in enumerate(objects)],
        "regions": regions or [],
        "places": places or {"nodes": {"s": [0, 0], "n": [0, 2]}, "edges": [["s", "n"]]},
    })


def labels(observation):
    return sorted(d.label for d in observation.detections)


def move(target, path=(), kind="explore"):
    return Action(command_id="c", sdc_index=0, kind=kind, target=target, path=list(path))


def test_walls_block_detections():
    wall = [[2.0, -1.0], [2.0, 1.0]]
    seen = SimRobot(world([("cone", 3.0, 0.0), ("hydrant", 3.0, 2.0)], fov_deg=120)).initial_observation()
    blocked = SimRobot(world([("cone", 3.0, 0.0), ("hydrant", 3.0, 2.0)], walls=[wall], fov_deg=120)).initial_observation()
    assert labels(seen) == ["cone", "hydrant"]
    assert labels(blocked) == ["hydrant"]


def test_range_is_respected():
    obs = SimRobot(world([("near", 4.9, 0.0), ("far", 5.1, 0.0)], fov_deg=90)).initial_observation()
    assert labels(obs) == ["near"]


def test_nothing_under_the_robots_own_nose_is_detected():
    """The mapper refuses bearing-less detections, so the camera must not report them."""
    obs = SimRobot(world([("under", 0.0, 0.0), ("close", 0.5, 0.0)], fov_deg=90)).initial_observation()
    assert labels(obs) == ["close"]
    known = SimRobot(world([("under", 0.0, 0.0), ("close", 0.5, 0.0)]), known_map=True).initial_observation()
    assert labels(known) == ["close"]


def test_field_of_view_is_respected():
    inside = (3 * math.cos(math.radians(40)), 3 * math.sin(math.radians(40)))
    outside = (3 * math.cos(math.radians(-50)), 3 * math.sin(math.radians(-50)))
    behind = (-3.0, 0.0)
    obs = SimRobot(world([("in", *inside), ("out", *outside), ("back", *behind)], fov_deg=90)).initial_observation()
    assert labels(obs) == ["in"]


def test_noise_free_detections_are_true_robot_frame_positions():
    w = load_world({**world([]).raw, "robot": {"x": 1.0, "y": 2.0, "theta": math.pi / 2},
                    "objects": [{"id": "a", "label": "cone", "x": 1.0, "y": 5.0}],
                    "places": {"nodes": {"s": [1, 2]}, "edges": []}})
    det = SimRobot(w, noise=False).initial_observation().detections
    assert len(det) == 1 and det[0].x == pytest.approx(3.0) and det[0].y == pytest.approx(0.0, abs=1e-9)


def corridor_world(**kw):
    """A 1 m lattice in a 10 x 3 m room with a wall hiding its east end."""
    return load_world({
        "name": "corridor", "robot": {"x": 1.0, "y": 1.0, "theta": 0.0},
        "sensor": {"range": 3.0, "fov_deg": 120, **kw},
        "walls": [[[0.5, 0.5], [10.5, 0.5], [10.5, 2.5], [0.5, 2.5], [0.5, 0.5]], [[6.5, 0.5], [6.5, 1.6]]],
        "objects": [{"id": "h", "label": "hydrant", "x": 9.0, "y": 1.0}, {"id": "c", "label": "cone", "x": 3.0, "y": 2.0}],
        "regions": [{"id": "west", "label": "office", "polygon": [[0.5, 0.5], [6.5, 0.5], [6.5, 2.5], [0.5, 2.5]]},
                    {"id": "east", "label": "kitchen", "polygon": [[6.5, 0.5], [10.5, 0.5], [10.5, 2.5], [6.5, 2.5]]}],
        "places": {"grid": 1.0},
    })


def test_frontier_places_appear_and_become_visited():
    w = corridor_world()
    robot = SimRobot(w, noise=False)
    first = robot.initial_observation()
    nodes = {n.id: n for n in first.places.nodes}
    assert first.places.visited == "g0_0" and not nodes["g0_0"].frontier
    # frontier = places within range and sight, not visited; nothing beyond range is known
    assert {"g1_0", "g2_0", "g3_0", "g1_1"} <= {n for n, v in nodes.items() if v.frontier}
    assert all(math.dist(w.places.nodes[n], w.places.nodes["g0_0"]) <= 3.0 for n in nodes)
    # positions in the odometry frame: origin at the start, x forward
    assert (nodes["g2_1"].x, nodes["g2_1"].y) == pytest.approx((2.0, 1.0))
    assert all(a in nodes and b in nodes for a, b in first.places.edges) and first.places.edges

    seen = robot.execute(move("g2_0", ["g0_0", "g1_0", "g2_0"]))
    assert [o.places.visited for o in seen] == ["g1_0", "g2_0"]
    assert [o.seq for o in seen] == [1, 2]
    last = {n.id: n for n in seen[-1].places.nodes}
    assert not last["g1_0"].frontier and not last["g2_0"].frontier
    assert "g5_0" in last and last["g5_0"].frontier  # revealed by moving
    assert robot.place == "g2_0" and robot.distance == pytest.approx(2.0)
    assert robot.visited == {"g0_0", "g1_0", "g2_0"} and robot.known_places == set(last)
    speed = load_config()["motion"]["speed"]
    assert robot.time == pytest.approx(2.0 / speed) and seen[-1].stamp == robot.time  # straight: no turning time
    assert robot.pose == pytest.approx((3.0, 1.0, 0.0))
    assert len(robot.trajectory) == 3


def test_places_behind_walls_stay_unknown_and_regions_report_transitions():
    w = corridor_world()
    robot = SimRobot(w, noise=False)
    robot.initial_observation()
    obs = robot.execute(move("g3_0", ["g1_0", "g2_0", "g3_0"]))
    obs += robot.execute(move("g5_0", ["g4_0", "g5_0"]))
    known = {n.id for n in obs[-1].places.nodes}
    assert "g6_1" in known and "g6_0" not in known  # g6_0 hides behind the partition at x = 6.5
    assert [o.region.label for o in obs] == ["office"] * 5
    nxt = robot.execute(move("g6_1", ["g5_1", "g6_1"]))[1:]
    assert nxt[0].region.label == "kitchen" and nxt[0].region.transition
    assert not obs[-1].region.transition
    assert labels(nxt[0]) == ["hydrant"]


def test_known_map_reveals_everything():
    w = corridor_world()
    obs = SimRobot(w, known_map=True).initial_observation()
    assert labels(obs) == ["cone", "hydrant"]
    assert {n.id for n in obs.places.nodes} == set(w.places.nodes)
    assert len(obs.places.edges) == len(w.places.edges)
    assert sum(not n.frontier for n in obs.places.nodes) == 1
    # observed everywhere: a footprint with no range, field-of-view or line-of-sight limit
    assert obs.occluders == [] and obs.sensor.range == REVEALED_RANGE_M and obs.sensor.fov == pytest.approx(2 * math.pi)
    assert all(math.hypot(x, y) < REVEALED_RANGE_M / 10 for s in w.segments for x, y in (s[:2], s[2:]))
    assert sorted(r.label for r in obs.regions) == ["kitchen", "office"]
    kitchen = next(r for r in obs.regions if r.label == "kitchen")
    assert kitchen.extent[0] == pytest.approx(geo.to_frame(w.robot, *w.regions[1].polygon[0]))
    assert SimRobot(w).initial_observation().regions is None  # unknown map: only the region it is in


def test_stop_and_invalid_actions_move_nothing():
    robot = SimRobot(corridor_world(), noise=False)
    robot.initial_observation()
    assert robot.execute(move(None, kind="stop")) == []
    for bad, reason in [(move("nowhere"), "unknown place"), (move("g2_0", ["g0_0", "g2_0"]), "no edge"),
                        (move("g5_0", ["g5_0"]), "not been seen"), (move("g2_0", ["g1_0"]), "not at the target")]:
        with pytest.raises(ValueError, match=reason):
            robot.execute(bad)
    assert robot.place == "g0_0" and robot.distance == 0 and robot.latest.seq == 0


def test_empty_path_plans_over_known_places():
    robot = SimRobot(corridor_world(), noise=False)
    robot.initial_observation()
    obs = robot.execute(move("g3_0"))
    assert [o.places.visited for o in obs] == ["g1_0", "g2_0", "g3_0"]


def drive(seed, noise=True):
    robot = SimRobot(corridor_world(), seed=seed, noise=noise)
    out = [robot.initial_observation()]
    out += robot.execute(move("g2_1", ["g1_0", "g2_1"]))
    return robot, out


def test_noise_is_seeded_and_odometry_frame_drifts():
    _, a = drive(3)
    _, b = drive(3)
    _, c = drive(4)
    truth_robot, truth = drive(3, noise=False)
    assert [o.to_json() for o in a] == [o.to_json() for o in b]
    assert [o.to_json() for o in a] != [o.to_json() for o in c]
    assert a[1].odometry.dx != truth[1].odometry.dx
    assert truth[1].odometry.dx == pytest.approx(1.0) and truth[2].odometry.dtheta == pytest.approx(math.pi / 4)
    # noisy odometry: integrated increments stay near the truth, within a few reported sigmas
    pose = (0.0, 0.0, 0.0)
    for o in a[1:]:
        pose = geo.compose(pose, o.odometry.dx, o.odometry.dy, o.odometry.dtheta)
    true_rel = geo.relative(truth_robot.world.robot, truth_robot.pose)
    assert math.dist(pose[:2], true_rel[:2]) < 0.5


def test_observations_satisfy_the_wire_schema():
    _, out = drive(1)
    for o in out:
        assert Observation.from_json(o.to_json()) == o


def test_world_noise_settings_override_the_defaults():
    quiet, loud = corridor_world(), corridor_world(noise={"odometry": {"base": [0.5, 0.5, 0.2]}})
    a = SimRobot(quiet, seed=2).initial_observation().odometry
    b = SimRobot(loud, seed=2).initial_observation().odometry
    assert b.sigma[:2] == [0.5, 0.5] and a.sigma[0] < 0.1
    assert math.hypot(b.dx, b.dy) > math.hypot(a.dx, a.dy)  # same draws, ten times the spread
    assert loud.noise["detection"] == quiet.noise["detection"]  # the rest stays as configured


def test_occluders_are_the_wall_portions_in_range_and_sight():
    near, hidden, side = [[2.0, -1.0], [2.0, 1.0]], [[3.0, -0.5], [3.0, 0.5]], [[0.0, -3.0], [4.0, -3.0]]
    obs = SimRobot(world([], walls=[near, hidden, side], rng=3.5), noise=False).initial_observation()
    assert any(s[0] == pytest.approx(2.0) and s[2] == pytest.approx(2.0) for s in obs.occluders)  # the near wall
    assert not any(abs(s[0] - 3.0) < 1e-6 and abs(s[2] - 3.0) < 1e-6 for s in obs.occluders)  # hidden behind it
    side_seen = [s for s in obs.occluders if abs(s[1] + 3.0) < 1e-6 and abs(s[3] + 3.0) < 1e-6]
    assert side_seen and all(math.hypot(x, -3.0) <= 3.5 + 1e-9 for s in side_seen for x in (s[0], s[2]))
    assert all(math.hypot(s[k], s[k + 1]) <= 3.5 + 1e-9 for s in obs.occluders for k in (0, 2))


def test_a_move_to_where_the_robot_stands_is_one_more_look():
    robot = SimRobot(world([("hydrant", 0.0, 2.0)]), noise=False)
    robot.initial_observation()                                       # facing +x: the hydrant is out of view
    look = Action(command_id="c", sdc_index=0, kind="backtrack", target="s", path=["s"], final_heading=math.pi / 2)
    (turned,) = robot.execute(look)
    assert labels(turned) == ["hydrant"] and robot.place == "s" and robot.distance == 0
    (again,) = robot.execute(look)                                    # already facing it: it looks once more
    assert again.seq == turned.seq + 1 and labels(again) == ["hydrant"]
    assert again.odometry.dx == 0 and again.odometry.dy == 0 and again.odometry.dtheta == 0
