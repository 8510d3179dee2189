"""World generators: deterministic per seed, goals chosen per the command's meaning."""

import math

import networkx as nx
import pytest

from bridge.cli import main
from bridge.sim.worlds import hydrant_cone, office_kitchen
from bridge.sim.config import load_config
from bridge.sim.world import load_world

PARAMS = load_config()["generators"]["hydrant-cone"]


def objects(world, label):
    return [o for o in world.objects if o.label == label]


@pytest.mark.parametrize("make", [
    lambda s: hydrant_cone.generate("2H1C", seed=s, sensor_range=3, relation="behind"),
    lambda s: hydrant_cone.generate("1H2C", seed=s, relation="nearest"),
    lambda s: office_kitchen.generate(seed=s),
])
def test_generators_are_deterministic_per_seed(make):
    assert make(3).raw == make(3).raw
    assert make(3).raw != make(4).raw


@pytest.mark.parametrize("config, counts", [("1H1C", (1, 1)), ("1H2C", (1, 2)), ("2H1C", (2, 1)), ("3H2C", (3, 2))])
def test_configuration_counts_and_separations(config, counts):
    w = hydrant_cone.generate(config, seed=1, sensor_range=4.0, relation="behind")
    assert (len(objects(w, "hydrant")), len(objects(w, "cone"))) == counts
    assert w.sensor.range == 4.0 and w.command == "go to the hydrant behind the cone"
    pts = [(o.x, o.y) for o in w.objects]
    assert min(math.dist(a, b) for i, a in enumerate(pts) for b in pts[i + 1:]) >= PARAMS["min_separation"]
    assert w.robot[2] == 0.0 and w.region_at(*w.robot[:2]).label == "room"


@pytest.mark.parametrize("seed", range(8))
def test_behind_goal_is_behind_a_cone_as_seen_from_the_start(seed):
    w = hydrant_cone.generate("2H2C", seed=seed, relation="behind")
    start = w.robot[:2]
    b = PARAMS["behind"]
    goal = w.object(w.goal.object)
    cones = [(c.x, c.y) for c in objects(w, "cone")]
    assert any(hydrant_cone.is_behind((goal.x, goal.y), c, start, b["max_angle_deg"], b["distance"][1]) for c in cones)
    for h in objects(w, "hydrant"):
        if h.id != goal.id:
            assert not any(hydrant_cone.is_behind((h.x, h.y), c, start, b["others_min_angle_deg"], 2 * b["distance"][1])
                           for c in cones)
    # behind means farther from the start than its cone
    assert max(math.dist(start, c) for c in cones) > 0 and math.dist(start, (goal.x, goal.y)) > min(math.dist(start, c) for c in cones)


@pytest.mark.parametrize("seed", range(8))
def test_nearest_goal_is_clearly_the_hydrant_nearest_to_a_cone(seed):
    w = hydrant_cone.generate("2H1C", seed=seed, relation="nearest")
    to_cone = {h.id: min(math.dist((h.x, h.y), (c.x, c.y)) for c in objects(w, "cone")) for h in objects(w, "hydrant")}
    best = min(to_cone, key=to_cone.get)
    assert w.goal.object == best
    others = [d for k, d in to_cone.items() if k != best]
    assert min(others) - to_cone[best] >= PARAMS["nearest_margin"]


def test_null_command_and_bad_configurations():
    w = hydrant_cone.generate("1H1C", seed=0, relation=None)
    assert w.command == "go to the hydrant" and w.goal.object == "hydrant1"
    for bad in ["2X", "0H1C", ""]:
        with pytest.raises(ValueError, match="configuration"):
            hydrant_cone.generate(bad)
    with pytest.raises(ValueError, match="needs at least one cone"):
        hydrant_cone.generate("1H0C", relation="behind")
    with pytest.raises(ValueError, match="could not place"):
        hydrant_cone.generate("40H40C", relation=None)
    with pytest.raises(ValueError, match="could not place 25H25C .* after 5 tries"):
        hydrant_cone.generate("25H25C", relation=None, params={**PARAMS, "max_tries": 5})


def place_graph(world):
    g = nx.Graph()
    for a, b in world.places.edges:
        g.add_edge(a, b, weight=math.dist(world.places.nodes[a], world.places.nodes[b]))
    return g


@pytest.mark.parametrize("seed", range(5))
def test_office_kitchen_kitchen_is_down_the_hallway_from_the_office(seed):
    w = office_kitchen.generate(seed=seed)
    assert w.region_at(*w.robot[:2]).id == "office"
    assert w.goal.region == "kitchen" and w.command == "go to the kitchen that is down the hallway"
    kitchen = next(r for r in w.regions if r.id == "kitchen")
    hallway = next(r for r in w.regions if r.label == "hallway")
    assert kitchen.contains(w.goal.x, w.goal.y)
    inside = [p for p, (x, y) in w.places.nodes.items() if kitchen.contains(x, y)]
    path = nx.shortest_path(place_graph(w), w.start_place, inside[0], weight="weight")
    labels = [w.region_at(*w.places.nodes[p]).label for p in path]
    assert labels[0] == "office" and "hallway" in labels and labels[-1] == "kitchen"
    # down the hallway: the kitchen lies in the far half, away from the office
    hx = [x for x, _ in hallway.polygon]
    assert kitchen.centroid[0] > (min(hx) + max(hx)) / 2
    # every room is reachable: the lattice passes each door
    reached = {w.region_at(x, y).id for x, y in w.places.nodes.values()}
    assert reached == {r.id for r in w.regions}


def test_worlds_command_writes_a_world_file(tmp_path, capsys):
    out = tmp_path / "w.yaml"
    assert main(["worlds", "hydrant-cone", "--config", "2H1C", "--command", "behind", "--range", "3",
                 "--seed", "3", "-o", str(out)]) == 0
    w = load_world(out)
    assert w.raw == hydrant_cone.generate("2H1C", seed=3, sensor_range=3, relation="behind").raw
    assert "goal hydrant" in capsys.readouterr().out
    assert main(["worlds", "office-kitchen", "--count", "2", "-o", str(tmp_path / "k")]) == 0
    assert len(list((tmp_path / "k").glob("*.yaml"))) == 2
    assert main(["worlds", "hydrant-cone", "--config", "9Q", "-o", str(tmp_path / "x.yaml")]) == 2


def test_goal_distance_is_the_place_graph_shortest_path():
    from bridge.sim.worlds.generate import goal_distance

    world = load_world({"name": "l", "robot": {"x": 0, "y": 0}, "objects": [{"id": "h", "label": "hydrant", "x": 3, "y": 4.2}],
                        "places": {"nodes": {"a": [0, 0], "b": [3, 0], "c": [3, 4]}, "edges": [["a", "b"], ["b", "c"]]},
                        "goal": {"object": "h"}})
    assert goal_distance(world) == pytest.approx(7.0)
    from bridge.sim import geometry as geo

    world = office_kitchen.generate(seed=0)
    kitchen = next(r for r in world.regions if r.id == "kitchen")
    into = goal_distance(world)  # into the region, not to its centre
    assert geo.point_segment_distance(world.robot[:2], geo.polygon_edges(kitchen.polygon)).min() <= into + 0.5
    assert into < goal_distance(load_world({**world.raw, "goal": {"object": "kitchen-refrigerator"}}))
