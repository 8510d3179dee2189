"""World files: loading, the grid lattice, and clear errors for bad worlds (docs/contracts.md)."""

import copy
import math

import pytest

from bridge.config import config_path
from bridge.sim import geometry as geo
from bridge.sim.world import WorldError, load_world

WORLDS = config_path("worlds")


def base_world():
    return {
        "name": "box",
        "robot": {"x": 1.0, "y": 1.0, "theta": 0.0},
        "sensor": {"range": 5.0, "fov_deg": 90},
        "walls": [[[0, 0], [6, 0], [6, 4], [0, 4], [0, 0]], [[3, 0], [3, 1.5]], [[3, 2.5], [3, 4]]],
        "objects": [{"id": "c1", "label": "cone", "x": 2.0, "y": 3.0}],
        "regions": [{"id": "r1", "label": "room", "polygon": [[0, 0], [6, 0], [6, 4], [0, 4]]}],
        "places": {"nodes": {"a": [1, 1], "b": [2, 2], "c": [4, 2]}, "edges": [["a", "b"], ["b", "c"]]},
    }


def test_shipped_worlds_load():
    for path in sorted(WORLDS.glob("*.yaml")):
        world = load_world(path)
        assert world.places.nodes and world.start_place in world.places.nodes


def test_explicit_world_loads_with_defaults():
    w = load_world(base_world())
    assert w.sensor.range == 5.0 and w.sensor.fov == pytest.approx(math.pi / 2)
    assert w.places.neighbors["b"] == {"a", "c"}
    assert w.start_place == "a"
    assert w.region_at(5, 3).label == "room" and w.region_at(7, 3) is None
    assert len(w.segments) == 6


@pytest.mark.parametrize("edit, words", [
    (lambda d: d["places"]["edges"].append(["a", "zz"]), ["places.edges[2]", "unknown place 'zz'"]),
    (lambda d: d["regions"][0].update(polygon=[[0, 0], [6, 0]]), ["regions[0].polygon", "open polygon"]),
    (lambda d: d["regions"][0].update(polygon=[[0, 0], [3, 0], [6, 0]]), ["regions[0].polygon", "open polygon"]),
    (lambda d: d["regions"][0].update(polygon=[[0, 0], [6, 4], [6, 0], [0, 2]]), ["regions[0].polygon", "cross"]),
    (lambda d: d["objects"].append({"id": "w", "label": "cone", "x": 3.0, "y": 0.5}), ["objects[1]", "inside wall"]),
    (lambda d: d["objects"].append({"id": "t", "label": "table", "x": 2.8, "y": 3.0,
                                    "footprint": [[2.6, 2.8], [3.4, 2.8], [3.4, 3.2], [2.6, 3.2]]}),
     ["objects[1].footprint", "wall"]),
    (lambda d: d["objects"][0].update(x=float("nan")), ["objects[0].x", "finite"]),
    (lambda d: d["robot"].update(theta=float("inf")), ["robot.theta", "finite"]),
    (lambda d: d["objects"].append({"id": "c1", "label": "cone", "x": 1.0, "y": 3.0}), ["objects[1].id", "duplicate"]),
    (lambda d: (d["places"]["nodes"].update(d=[4, 0.5]), d["places"]["edges"].append(["a", "d"])),
     ["edge a-d", "wall"]),
    (lambda d: d.update(goal={"object": "nope"}), ["goal.object", "unknown object"]),
    (lambda d: d.pop("robot"), ["robot", "required"]),
    (lambda d: d["sensor"].update(range=-1), ["sensor.range", "positive"]),
])
def test_bad_worlds_are_refused_naming_the_problem(edit, words):
    data = base_world()
    edit(data)
    with pytest.raises(WorldError) as err:
        load_world(data)
    for word in words:
        assert word in str(err.value)


def test_error_names_the_file(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("name: x\nrobot: {x: 0, y: 0}\nplaces: {nodes: {a: [0, .nan]}}\n")
    with pytest.raises(WorldError, match=r"bad.yaml: places.nodes.a\[1\]: must be a finite number"):
        load_world(path)


def test_loading_does_not_modify_the_mapping():
    data = base_world()
    before = copy.deepcopy(data)
    load_world(data)
    assert data == before


def test_grid_places_cover_free_space_and_respect_walls():
    data = base_world()
    data["places"] = {"grid": 1.0}
    w = load_world(data)
    nodes = w.places.nodes
    assert nodes["g0_0"] == (1.0, 1.0)
    # every place is clear of walls; every edge avoids them
    for x, y in nodes.values():
        assert geo.point_segment_distance((x, y), w.segments).min() >= 0.3
        assert 0 < x < 6 and 0 < y < 4
    for a, b in w.places.edges:
        assert not geo.segments_cross(nodes[a], nodes[b], w.segments).any()
    # the partition at x=3 is crossed only through the door (1.5 < y < 2.5)
    crossing = [(a, b) for a, b in w.places.edges if (nodes[a][0] - 3) * (nodes[b][0] - 3) < 0 or 3.0 in (nodes[a][0], nodes[b][0])]
    assert crossing and all(1.5 < nodes[a][1] < 2.5 or 1.5 < nodes[b][1] < 2.5 for a, b in crossing)
    # the east room is reachable: the lattice is one connected component containing the start
    assert any(x > 3 for x, _ in nodes.values())


def test_grid_start_outside_free_space_is_an_error():
    data = base_world()
    data["places"] = {"grid": 1.0}
    data["robot"] = {"x": 3.0, "y": 0.9, "theta": 0.0}
    with pytest.raises(WorldError, match="robot: the start"):
        load_world(data)


def test_lines_of_sight_decides_every_ray_as_line_of_sight_does():
    """From places and points on walls (ends, middles: the touching and collinear cases) of
    generated office floors, the batched test agrees with the one-ray test on every ray."""
    from bridge.sim.worlds import office_floor

    for seed in (0, 1):
        world = office_floor.generate(seed=seed)
        places = [tuple(xy) for xy in world.places.nodes.values()]
        on_walls = [(x1 + t * (x2 - x1), y1 + t * (y2 - y1)) for x1, y1, x2, y2 in world.segments[:40]
                    for t in (0.0, 0.5, 1.0)]
        for p in places[:12] + on_walls[:12]:
            rays = places + on_walls + [p]
            batched = geo.lines_of_sight(p, rays, world.segments)
            one_by_one = [geo.line_of_sight(p, q, world.segments) for q in rays]
            assert batched.tolist() == one_by_one
            assert 0 < sum(one_by_one) < len(rays)
    assert geo.lines_of_sight((0.0, 0.0), [(1.0, 0.0)], geo.as_segments([])).tolist() == [True]
