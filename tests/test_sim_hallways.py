"""Hallway worlds, their directions, the hand-written held-out set, and turning in place."""

import math
from pathlib import Path

import networkx as nx
import numpy as np
import pytest

from bridge.cli import main
from bridge.messages import Action
from bridge.schema import WireError
from bridge.sim.config import load_config
from bridge.sim.geometry import line_of_sight
from bridge.sim.robot import SimRobot
from bridge.sim.world import load_world
from bridge.sim.worlds import hallway_directions, hallways
from policy.learning.corpus import load_corpus, sdc_segments

SEEDS = (0, 7)
HELD_OUT = sorted((Path(__file__).resolve().parents[1] / "configs" / "worlds" / "hallways").glob("*.heldout.corpus.yaml"))
PARAMS = load_config()["generators"]["hallways"]


def world_and_directions(seed):
    world = hallways.generate(seed=seed)
    return world, hallway_directions.compose(world, 40, seed=seed)


@pytest.fixture(scope="module")
def worlds():
    return {seed: world_and_directions(seed) for seed in SEEDS}


def graph(world):
    """The place graph, every place a node even when it has no edge."""
    return nx.Graph(world.places.neighbors)


def test_worlds_and_directions_are_deterministic_per_seed(worlds):
    world, directions = worlds[7]
    again, said_again = world_and_directions(7)
    assert again.raw == world.raw and said_again == directions
    assert hallways.generate(seed=8).raw != world.raw
    assert hallway_directions.compose(world, 10, seed=1) != directions[:10]


def test_every_place_is_reachable_and_every_corridor_has_a_floor(worlds):
    floors = set(PARAMS["floors"])
    for world, _ in worlds.values():
        assert nx.is_connected(graph(world))
        labels = {}
        for pid, (x, y) in world.places.nodes.items():
            region = world.region_at(x, y)
            assert region is not None, f"{world.name}: place {pid} is in no region"
            labels[pid] = region.label
        for pid, label in labels.items():
            degree = len(world.places.neighbors[pid])
            if "e" in pid[1:] or "n" in pid[1:]:  # a place along a corridor stands on its floor
                assert label in floors, (pid, label)
            elif degree >= 3:
                assert label == hallways.INTERSECTION
        assert {r.label for r in world.regions} <= floors | {hallways.INTERSECTION, hallways.CORNER}


def test_junction_kinds_and_labels_are_as_documented(worlds):
    kinds = {"dead end": 0, "T": 0, "crossing": 0}
    pictures = {f"{s} picture" for s in PARAMS["pictures"]}
    furniture = set(PARAMS["furniture"])
    for world, _ in worlds.values():
        for pid, n in world.places.neighbors.items():
            kinds["dead end"] += len(n) == 1
            kinds["T"] += len(n) == 3
            kinds["crossing"] += len(n) == 4
        labels = {o.label for o in world.objects}
        assert labels <= pictures | furniture | {"door"}
        assert "door" in labels and labels & pictures and labels & furniture
    assert all(kinds.values()), kinds


def test_walls_block_sight_where_no_corridor_joins_two_junctions(worlds):
    blocked = 0
    for world, _ in worlds.values():
        junctions = {pid: xy for pid, xy in world.places.nodes.items() if "e" not in pid[1:] and "n" not in pid[1:]}
        at = {xy: pid for pid, xy in junctions.items()}
        xs, ys = sorted({x for x, _ in junctions.values()}), sorted({y for _, y in junctions.values()})
        for pid, (x, y) in junctions.items():
            above = [yy for yy in ys if yy > y]
            north = at.get((x, above[0])) if above else None
            if north and f"{pid}n1" not in world.places.nodes:  # no corridor goes north from here
                assert not line_of_sight((x, y), (x, above[0]), world.segments), (pid, north)
                blocked += 1
    assert blocked


def test_the_cli_writes_a_world_and_world_corpus_pairs(tmp_path, capsys):
    assert main(["worlds", "hallways", "--seed", "3", "-o", str(tmp_path / "w.yaml")]) == 0
    assert load_world(tmp_path / "w.yaml").raw == hallways.generate(seed=3).raw
    assert main(["worlds", "hallways", "--corpus", "--seed", "4", "--count", "2", "--directions", "5",
                 "-o", str(tmp_path / "pairs")]) == 0
    corpus = load_corpus(tmp_path / "pairs" / "hallways-s5.corpus.yaml")
    assert corpus.world.name == "hallways-s5" and len(corpus.directions) == 5
    assert main(["worlds", "hallways", "--corpus", "--directions", "0", "-o", str(tmp_path / "x")]) == 2
    assert "--directions must be at least 1" in capsys.readouterr().err


def test_generated_paths_follow_edges_and_end_at_their_goals(worlds):
    for world, directions in worlds.values():
        g = graph(world)
        for d in directions:
            path = d["path"]
            assert all(a == b or g.has_edge(a, b) for a, b in zip(path, path[1:])), d["id"]
            assert world.places.nodes[path[-1]] == (d["goal"]["x"], d["goal"]["y"])
            assert d["segments"][0][0] == 0 and d["segments"][-1][1] == len(path) - 1
            assert all(s[1] == t[0] for s, t in zip(d["segments"], d["segments"][1:]))
            assert len(d["landmarks"]) == len(d["headings"]) == len(d["segments"])


def test_generated_clauses_mean_what_their_routes_do(worlds):
    """Spot checks of the words against the routes: "the end of the hall" cannot go on,
    "turn left/right" ends facing that way, "face the X" ends facing X, a floor named is walked on."""
    for world, directions in worlds.values():
        routes = hallway_directions.HallwayRoutes(world, load_config()["generators"]["hallway-directions"])
        for d in directions:
            heading = d["start"]["theta"]
            for (a, b), landmark, after in zip(d["segments"], d["landmarks"], d["headings"]):
                route = d["path"][a:b + 1]
                arrived = routes.bearing(route[-2], route[-1]) if len(route) > 1 else heading
                turn = math.degrees(hallway_directions.wrap_angle(after - arrived))
                assert min(abs(turn - t) for t in (0, 90, -90, 180, -180)) < 1e-3 or landmark is not None, d["id"]
                if landmark and landmark.startswith("hall") and len(route) > 1:
                    assert any(routes.region[p].id == landmark for p in route), (d["id"], landmark)
                heading = after
        assert any("heading" in d["goal"] for d in directions)


def test_wording_varies_and_people_err_now_and_then(worlds):
    texts = [d["text"] for _, ds in worlds.values() for d in ds]
    for phenomenon in ("end of the", "second", "intersection", "on your left", "picture", "face", "segment",
                       "turn around"):
        assert any(phenomenon in t.lower() for t in texts), phenomenon
    firsts = {t.split(",")[0].split(".")[0].lower().split(" ")[0] for t in texts}
    assert len(firsts) >= 8
    mistakes = [m for _, ds in worlds.values() for d in ds for m in d.get("mistakes", [])]
    assert 0 < len(mistakes) < len(texts) / 2


@pytest.mark.parametrize("path", HELD_OUT, ids=lambda p: p.name)
def test_held_out_corpora_load_and_their_paths_follow_edges(path):
    corpus = load_corpus(path)
    assert len(corpus.directions) >= 20
    g = graph(corpus.world)
    for d in corpus.directions:
        assert all(a == b or g.has_edge(a, b) for a, b in zip(d.path, d.path[1:])), d.id
        assert math.dist(d.goal, corpus.world.places.nodes[d.path[-1]]) < 1e-9
        if d.segments is not None:
            assert len(sdc_segments(d, len(d.segments))) == len(d.segments)


def test_the_development_set_is_on_a_training_world_and_its_paths_follow_edges():
    from policy.experiments.hallways import DEVELOPMENT_DIR, HANDWRITTEN_SEEDS
    (path,) = sorted(DEVELOPMENT_DIR.glob("*.dev.corpus.yaml"))
    corpus = load_corpus(path)
    assert len(corpus.directions) >= 20
    assert corpus.world == hallways.generate(seed=1004)          # the generator's own world, a training seed
    assert 1004 not in HANDWRITTEN_SEEDS
    g = graph(corpus.world)
    for d in corpus.directions:
        assert all(g.has_edge(a, b) for a, b in zip(d.path, d.path[1:])), d.id
        assert math.dist(d.goal, corpus.world.places.nodes[d.path[-1]]) < 1e-9


def test_the_intersection_ahead_is_said_without_a_count_and_means_the_first(worlds):
    """"Go to the intersection", "turn left at the next intersection": the first one the run meets."""
    world, _ = worlds[7]
    composer = hallway_directions.Composer(world, np.random.default_rng(0),
                                           load_config()["generators"]["hallway-directions"])
    uncounted = {t.format(side=side, hall=hall) for t in hallway_directions.NEXT_INTERSECTION
                 + hallway_directions.TO_NEXT_INTERSECTION for side in ("left", "right") for hall in hallway_directions.HALL}
    said = 0
    for place in sorted(world.places.nodes):
        for heading in (0.0, math.pi / 2, math.pi, -math.pi / 2):
            for build in (composer.count_segments, composer.nth_intersection):
                clause = build(place, heading)
                if clause is None or clause.text not in uncounted:
                    continue
                said += 1
                crossings = [p for p in clause.route[1:] if composer.routes.is_intersection(p)]
                assert crossings == [clause.route[-1]], (clause.text, clause.route)
    assert said >= 5


def test_there_are_three_held_out_worlds_and_sixty_directions():
    corpora = [load_corpus(p) for p in HELD_OUT]
    assert len({c.world.name for c in corpora}) == 3
    assert sum(len(c.directions) for c in corpora) >= 60


# -- turning in place

def square_world():
    return load_world({
        "name": "turn", "robot": {"x": 0.0, "y": 0.0, "theta": 0.0},
        "sensor": {"range": 4.0, "fov_deg": 90.0},
        "walls": [[[-1.5, -1.5], [2.5, -1.5], [2.5, 1.5], [-1.5, 1.5], [-1.5, -1.5]]],
        "objects": [{"id": "e", "label": "easel", "x": 0.0, "y": 1.0}, {"id": "c", "label": "chair", "x": 1.5, "y": 0.0}],
        "places": {"nodes": {"a": [0, 0], "b": [1, 0]}, "edges": [["a", "b"]]},
    })


def test_a_stop_with_a_final_heading_turns_in_place_and_sees_what_is_there():
    robot = SimRobot(square_world(), noise=False)
    first = robot.initial_observation()
    assert [d.label for d in first.detections] == ["chair"]
    turned = robot.execute(Action(command_id="c", sdc_index=0, kind="stop", final_heading=math.pi / 2))
    assert len(turned) == 1
    odo = turned[0].odometry
    assert (odo.dx, odo.dy) == (0.0, 0.0) and odo.dtheta == pytest.approx(math.pi / 2)
    assert [d.label for d in turned[0].detections] == ["easel"]
    assert robot.pose == pytest.approx((0.0, 0.0, math.pi / 2)) and robot.distance == 0.0
    assert robot.execute(Action(command_id="c", sdc_index=0, kind="stop")) == []
    assert robot.execute(Action(command_id="c", sdc_index=0, kind="stop", final_heading=math.pi / 2)) == []


def test_a_final_heading_is_in_the_map_frame_of_the_start_pose():
    """Facing -x at the start, a turn to the right (-π/2 in the map frame) faces world +y."""
    world = square_world()
    world.robot = (0.0, 0.0, math.pi)
    robot = SimRobot(world, noise=False)
    robot.initial_observation()
    turned = robot.execute(Action(command_id="c", sdc_index=0, kind="stop", final_heading=-math.pi / 2))
    assert robot.pose == pytest.approx((0.0, 0.0, math.pi / 2))
    assert turned[0].odometry.dtheta == pytest.approx(-math.pi / 2)
    assert [d.label for d in turned[0].detections] == ["easel"]


def test_a_move_with_a_final_heading_turns_after_arriving():
    robot = SimRobot(square_world(), noise=True, seed=3)
    robot.initial_observation()
    out = robot.execute(Action(command_id="c", sdc_index=0, kind="explore", target="b", path=["a", "b"],
                               final_heading=-math.pi))
    assert len(out) == 2 and out[0].places.visited == out[1].places.visited == "b"
    assert (out[1].odometry.dx, out[1].odometry.dy) == (0.0, 0.0)
    assert abs(abs(out[1].odometry.dtheta) - math.pi) < 0.2
    assert out[1].seq == out[0].seq + 1 and out[1].stamp > out[0].stamp
    assert robot.pose[:2] == (1.0, 0.0) and abs(abs(robot.pose[2]) - math.pi) < 1e-9


def test_a_bad_final_heading_is_refused_and_changes_nothing():
    robot = SimRobot(square_world(), noise=False)
    robot.initial_observation()
    action = Action(command_id="c", sdc_index=0, kind="explore", target="b", path=["a", "b"])
    action.final_heading = float("nan")
    with pytest.raises(WireError) as err:
        robot.execute(action)
    assert err.value.field == "final_heading"
    assert robot.pose == (0.0, 0.0, 0.0) and robot.latest.seq == 0
