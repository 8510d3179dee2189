"""Office floors and their corpora: connected floors, valid corpora, demonstrations that
are connected, satisfy each clause and end at the goal (thesis §4.5, §6.3)."""

import math
import re

import networkx as nx
import pytest

from bridge.cli import main
from bridge.config import config_path
from bridge.sim.worlds import floor_directions, office_floor
from policy.learning.corpus import load_corpus, sdc_segments

SEEDS = (0, 5)


@pytest.fixture(scope="module")
def floors():
    out = {}
    for seed in SEEDS:
        world = office_floor.generate(seed=seed)
        out[seed] = (world, floor_directions.compose(world, 20, seed=seed))
    return out


def graph(world):
    g = nx.Graph()
    for a, b in world.places.edges:
        g.add_edge(a, b, weight=math.dist(world.places.nodes[a], world.places.nodes[b]))
    return g


def test_floors_are_deterministic_and_connected(floors):
    assert office_floor.generate(seed=5).raw == floors[5][0].raw
    assert office_floor.generate(seed=6).raw != floors[5][0].raw
    for world, _ in floors.values():
        reached = {world.region_at(x, y).id for x, y in world.places.nodes.values()}
        assert reached == {r.id for r in world.regions}  # every room through its door, every corridor
        labels = {o.label for o in world.objects}
        assert {"door", "intersection", "elevator", "stairs", "water fountain", "refrigerator"} <= labels
        rooms = [r for r in world.regions if r.label != "hallway"]
        assert sum(o.label == "door" for o in world.objects) == len(rooms)
        assert {"kitchen", "bathroom", "office", "hallway"} <= {r.label for r in world.regions}


def test_directions_are_deterministic_per_seed(floors):
    world, directions = floors[0]
    assert floor_directions.compose(world, 8, seed=0) == directions[:8]
    assert floor_directions.compose(world, 8, seed=1) != directions[:8]


def test_demonstrations_are_connected_and_satisfy_each_clause(floors):
    for world, directions in floors.values():
        g = graph(world)
        objects = {o.id: o for o in world.objects}
        regions = {r.id: r for r in world.regions}
        for d in directions:
            path, segments, landmarks = d["path"], d["segments"], d["landmarks"]
            clauses = d["text"].rstrip(".").split(", ")
            assert 1 <= len(segments) <= 5 and len(clauses) == len(segments) == len(landmarks)
            assert all(g.has_edge(a, b) for a, b in zip(path, path[1:]))
            assert segments[0][0] == 0 and segments[-1][1] == len(path) - 1
            assert all(s[1] == t[0] for s, t in zip(segments, segments[1:]))
            for (a, b), clause, mark in zip(segments, clauses, landmarks):
                end = world.places.nodes[path[b]]
                route = path[a:b + 1]
                if mark in regions:
                    assert regions[mark].contains(*end)
                elif mark is not None:
                    assert math.dist(end, (objects[mark].x, objects[mark].y)) <= 3.5
                    if " after " not in clause and " past " not in clause and "through" not in clause:
                        # "go to the X": the demonstration is a shortest path to X
                        assert nx.path_weight(g, route, "weight") == pytest.approx(
                            nx.shortest_path_length(g, route[0], route[-1], weight="weight"))
                    if " after " in clause or "door" in clause:
                        assert objects[mark].label == "door"
                else:
                    assert re.fullmatch(r"turn (left|right)", clause)


def test_corpus_language_varies_and_disambiguates(floors):
    texts = " ".join(d["text"] for _, ds in floors.values() for d in ds)
    assert re.search(r"\bturn (left|right) (to|towards)\b", texts)
    assert re.search(r"\bdoor (that is )?after the\b", texts)  # navigation landmark for one of many doors
    assert len({v for v in ("go to", "walk to", "head to", "go towards", "go past", "go through") if v in texts}) >= 4


def test_office_floor_command_writes_corpora_that_validate(tmp_path):
    out = tmp_path / "floors"
    assert main(["worlds", "office-floor", "--floors", "2", "--directions", "6", "--seed", "3", "-o", str(out)]) == 0
    corpora = sorted(out.glob("*.corpus.yaml"))
    assert len(corpora) == 2
    for path in corpora:
        corpus = load_corpus(path)
        assert len(corpus.directions) == 6
        for d in corpus.directions:
            segs = sdc_segments(d, len(d.segments))
            assert segs[-1][-1] == d.path[-1]
            assert d.goal == corpus.world.places.nodes[d.path[-1]]


def test_shipped_default_corpus_is_current_and_large_enough():
    """configs/worlds/office-floor: `langmap worlds office-floor -o configs/worlds/office-floor`."""
    import yaml

    shipped = config_path("worlds", "office-floor")
    corpora = sorted(shipped.glob("*.corpus.yaml"))
    loaded = [load_corpus(p) for p in corpora]
    assert len({c.world.name for c in loaded}) >= 10
    assert sum(len(c.directions) for c in loaded) >= 200
    first = yaml.safe_load((shipped / "office-floor-s0.corpus.yaml").read_text())
    world = office_floor.generate(seed=0)
    assert loaded[0].world.raw == world.raw
    assert first["directions"][:6] == floor_directions.compose(world, 6, seed=0)
