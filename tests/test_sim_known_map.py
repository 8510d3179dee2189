"""The known-map baseline end to end in the cores: the revealed world leaves nothing to hypothesize.

Thesis §7.4's "known map" starts with the whole world; a mapper given it must ground the
direction in the objects and regions it was shown (mapper/grounding.py), not invent a cone
behind a wall or a second kitchen.
"""

import pytest

import language
from bridge.sim.worlds import hydrant_cone, office_kitchen
from bridge.sim.robot import SimRobot
from mapper import Mapper


@pytest.mark.parametrize("world, text", [
    (hydrant_cone.generate("2H1C", seed=0, sensor_range=3.0, relation="behind"), "go to the hydrant behind the cone"),
    (hydrant_cone.generate("1H2C", seed=3, sensor_range=3.0, relation=None), "go to the hydrant"),
    (office_kitchen.generate(seed=1), "go to the kitchen that is down the hallway"),
], ids=["2H1C-behind", "1H2C-null", "office-kitchen"])
def test_known_map_grounds_only_in_existing_nodes(world, text):
    mapper = Mapper(seed=0)
    mapper.fold_observation(SimRobot(world, seed=0, known_map=True).initial_observation())
    d = mapper.fold_annotations(language.read(text, "k1").annotations)
    nodes = [n for p in d.particles for n in p.nodes]
    assert nodes and all(n.status == "observed" for n in nodes), \
        [(n.label, n.status) for n in nodes if n.status != "observed"][:5]
    assert all(p.edges for p in d.particles) or "behind" not in text   # the relation is grounded, in known nodes


def test_unknown_map_still_hypothesizes_what_it_has_not_seen():
    world = hydrant_cone.generate("2H1C", seed=0, sensor_range=3.0, relation="behind")
    mapper = Mapper(seed=0)
    mapper.fold_observation(SimRobot(world, seed=0).initial_observation())
    d = mapper.fold_annotations(language.read("go to the hydrant behind the cone", "k2").annotations)
    assert any(n.status == "hypothesized" for p in d.particles for n in p.nodes)
