"""The town generator (thesis Ch. 8): seeded, and every Table 8.1 shape means one thing in it."""

import math

import numpy as np
import pytest

from bridge.cli import main
from bridge.sim.config import load_config
from bridge.sim import geometry as geo
from bridge.sim import sensing
from bridge.sim.world import load_world
from bridge.sim.worlds import town


@pytest.fixture(scope="module")
def towns():
    return [town.generate(seed=s) for s in (0, 1, 2)]


def test_deterministic_per_seed(towns):
    assert town.generate(seed=1).raw == towns[1].raw
    assert towns[0].raw != towns[1].raw


def test_contents(towns):
    for w in towns:
        labels = sorted(o.label for o in w.objects)
        assert labels.count("car") == 2 and {"building1", "building2"} <= {o.id for o in w.objects}
        assert {"traffic barrel", "fire hydrant", "gas pump"} <= set(labels)
        assert {r.label for r in w.regions} <= {"grass", "asphalt", "concrete"}
        assert w.region_at(*w.robot[:2]).id == "apron"


def test_buildings_block_sight_and_places(towns):
    for w in towns:
        for b in (o for o in w.objects if o.label == "building"):
            west = (min(x for x, _ in b.footprint) - 1.0, b.y)
            east = (max(x for x, _ in b.footprint) + 1.0, b.y)
            assert not geo.line_of_sight(west, east, w.segments)
            assert not any(geo.point_in_polygon(x, y, b.footprint) for x, y in w.places.nodes.values())


def test_meanings_hold(towns):
    for w in towns:
        obj = {o.id: o for o in w.objects}
        start = np.array(w.robot[:2])
        b1, barrel1, hydrant1 = obj["building1"], obj["barrel1"], obj["hydrant1"]
        ray = np.array([b1.x, b1.y]) - start
        # behind the building: beyond it along the start's line of sight; left of it: +y side
        assert np.dot(ray, np.array([barrel1.x - b1.x, barrel1.y - b1.y])) > 0
        assert hydrant1.y > max(y for _, y in b1.footprint)
        # the car near a hydrant is car2, not car1
        near = {c: min(math.dist((obj[c].x, obj[c].y), (h.x, h.y)) for h in obj.values() if h.label == "fire hydrant")
                for c in ("car1", "car2")}
        assert near["car2"] < near["car1"]
        shapes = {t["shape"] for t in w.raw["tasks"]}
        assert len(shapes) == 6 and {t["mode"] for t in w.raw["tasks"]} == {"quickly", "covertly"}


def test_cli_writes_a_loadable_town(tmp_path):
    out = tmp_path / "town.yaml"
    assert main(["worlds", "town", "--seed", "4", "-o", str(out)]) == 0
    assert load_world(out).raw == town.generate(seed=4).raw


def test_a_walled_building_is_seen_by_its_corners(towns):
    w = towns[0]
    b = w.object("building1")
    xmin = min(x for x, _ in b.footprint)
    here = (xmin - 3.0, b.y, 0.0)                   # facing its west wall from 3 m
    assert not geo.line_of_sight(here[:2], (b.x, b.y), w.segments)
    assert "building1" in [o.id for o in sensing.visible_objects(w, here)]
    away = (xmin - 3.0, b.y, math.pi)               # the same place, facing away
    assert "building1" not in [o.id for o in sensing.visible_objects(w, away)]


def footprint_distance(point, footprint) -> float:
    return float(geo.point_segment_distance(tuple(point), geo.polygon_edges(footprint)).min())


def test_cover_buildings_stand_apart_and_keep_every_meaning(towns):
    street = load_config()["generators"]["town"]["cover_street"]
    covers = 0
    for w in towns:
        main = w.object("building1")
        barrels = [o for o in w.objects if o.label == "traffic barrel"]
        for cover in (o for o in w.objects if o.label == "building" and o.id not in ("building1", "building2")):
            covers += 1
            for other in (o for o in w.objects if o.id != cover.id):
                assert footprint_distance((other.x, other.y), cover.footprint) >= street - 0.5
            # "the building near the traffic barrel" is still the main one
            for b in barrels:
                assert footprint_distance((b.x, b.y), cover.footprint) > footprint_distance((b.x, b.y), main.footprint)
    assert covers >= len(towns)


def test_a_building_goal_is_reached_at_its_walls(towns):
    from policy.experiments import ch8

    w = towns[1]
    b = w.object("building1")
    task = next(t for t in w.raw["tasks"] if t["goal"] == {"object": "building1"})
    wall_x = max(x for x, _ in ch8.outline(w, b))
    assert wall_x == pytest.approx(max(x for x, _ in b.footprint) + town.FOOTPRINT_INSET)
    # 1.4 m east of the wall's middle: 1.4 m from the building, 1.55 m from its inset footprint
    ys = [y for x, y in ch8.outline(w, b) if x == pytest.approx(wall_x)]
    here = (wall_x + 1.4, (min(ys) + max(ys)) / 2)
    assert ch8.goal_distance(w, task, (b.x, b.y), here) == pytest.approx(1.4)
    assert ch8.goal_distance(w, task, (b.x, b.y), (b.x, b.y)) == 0.0
    car = w.object("car2")
    assert ch8.outline(w, car) == car.footprint


def path_metres(points) -> float:
    return float(np.hypot(*np.diff(points, axis=0).T).sum())


def test_the_plaza_lies_open_on_the_far_side_from_the_car(towns):
    for w in towns:
        plaza = next(r for r in w.regions if r.id == town.PLAZA_ID)
        corners = np.array(plaza.polygon)
        assert plaza.label == "concrete"
        assert np.sign(corners[:, 1].mean()) == -np.sign(w.object("car1").y)
        assert w.region_at(w.object("pump1").x, w.object("pump1").y).id == town.PLAZA_ID
        for b in (o for o in w.objects if o.label == "building"):
            assert not any(w.region_at(x, y).id == town.PLAZA_ID for x, y in b.footprint)


def test_a_covert_path_out_of_the_plazas_sight_exists_and_is_not_much_longer():
    from policy.costmaps import expert
    from policy.experiments import ch8
    w = town.generate(seed=0)
    t = expert.truth(w)
    start = tuple(w.robot[:2])
    demos = {d.task["id"]: d for d in expert.demonstrations(w, t)}
    by_mode = {(task["shape"], task["mode"]): task for task in w.raw["tasks"]}
    quick, covert = by_mode["left-building-barrel-behind", "quickly"], by_mode["left-building-barrel-behind", "covertly"]
    quick_path = t.scene.grid.point(demos[quick["id"]].path)
    quick_exposure = ch8.exposure(t, quick_path)
    assert quick_exposure > 0.05                    # the quick path is in the plaza's view
    least = t.scene.grid.point(ch8.least_exposed_path(t, covert, start))
    assert ch8.exposure(t, least) <= 0.5 * quick_exposure
    shown = t.scene.grid.point(demos[covert["id"]].path)
    assert ch8.exposure(t, shown) <= 0.5 * quick_exposure
    assert path_metres(shown) <= 1.3 * path_metres(quick_path)


def test_exposure_needs_an_open_area_to_be_out_of_sight_of():
    from policy.costmaps import expert
    raw = town.generate(seed=0).raw
    data = dict(raw, regions=[r for r in raw["regions"] if r["id"] != town.PLAZA_ID])
    with pytest.raises(ValueError, match="plaza"):
        expert.truth(load_world(data))
