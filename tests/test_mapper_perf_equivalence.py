"""The filter's speed-ups do not change its results: a seeded follow on a known-map
office floor (regions, places, occluders, keyframes, association with observed and
hypothesized nodes, negative information, resampling; thesis §5.2-5.4) ends in the same
particles as the filter before them. The digest was recorded from the unoptimized filter
(commit 5aa06f1). It reads the particles, not the wire view, and hangs the hypotheses itself
rather than grounding language, so it pins the observation fold alone."""

import hashlib
import json

import numpy as np
import pytest

from bridge.messages import Action
from bridge.sim.worlds import office_floor
from bridge.sim.robot import SimRobot
from mapper import Mapper
from mapper.observe import draw_index
from mapper.particles import Node

# (known_map, moves) -> digest of the particles after every fold
PINNED = {(False, 4): "a14a5ecb12438ff82b0736d16b0ecffda840216f459f01243407e61bd2821fac",
          (True, 1): "5ba00ad522ef8e4b83295ed70ea484722e90e1243da55e62d4b7a27fbb4a6350"}


def canonical(mapper) -> str:
    """Every particle's weight, nodes (status, marginal, extent, existence) and edges, floats at
    9 significant digits: round-off in the last bits of a BLAS call is not a different map."""
    sigma = mapper.config["noise"]["hypothesis_sigma"]

    def num(v):
        return [float(f"{x:.9g}") for x in np.ravel(v)]

    particles = []
    for p in mapper.particles:
        nodes = []
        for node_id in sorted(p.nodes):
            node = p.nodes[node_id]
            mean, cov = p.marginal(node_id, sigma)
            extent = p.extent(node_id)
            nodes.append([node_id, node.kind, node.label, node.status, num(node.existence), num(mean), num(cov),
                          None if extent is None else num(extent)])
        particles.append([num(p.log_weight), p.track.poses, nodes, sorted(p.edges)])
    return json.dumps([num(mapper.ess), particles])


def hang_hypotheses(mapper, world, count: int = 10) -> None:
    """In each particle, hypothesized objects hung from the start pose X0 at an offset that
    differs per particle (as grounding would): where the nearest unseen real objects are (to be
    detected) and, beside each, one of a label nowhere in the world (to be missed)."""
    x0, y0, _ = world.robot
    seen = {n.label for n in mapper.particles[0].nodes.values()}
    near = sorted((o for o in world.objects if o.label not in seen), key=lambda o: np.hypot(o.x - x0, o.y - y0))
    spots = [s for o in near[:count // 2] for s in ((o.label, o.x, o.y), ("unicorn", o.x + 1.0, o.y))]
    for i, p in enumerate(mapper.particles):
        for j, (label, x, y) in enumerate(spots):
            wobble = 0.3 * np.array([np.cos(i + j), np.sin(2 * i + j)])
            node = Node(p.hypothesis_id(), "object", label, anchor="X0", offset=np.array([x - x0, y - y0]) + wobble)
            p.nodes[node.id] = node


def follow(known_map: bool, particles: int = 20, seed: int = 3, moves: int = 4):
    """Drive to the known place farthest from the robot `moves` times (the robot's own planner)."""
    world = office_floor.generate(seed=0)
    robot = SimRobot(world, seed=seed, noise=True, known_map=known_map)
    mapper = Mapper({"particles": particles}, seed=seed)
    mapper.fold_observation(robot.initial_observation())
    hang_hypotheses(mapper, world)
    digests = [canonical(mapper)]
    for _ in range(moves):
        x, y, _ = robot.pose
        target = max(sorted(robot.known_places), key=lambda q: np.hypot(*(np.subtract(world.places.nodes[q], (x, y)))))
        for obs in robot.execute(Action(command_id="pin", sdc_index=0, kind="explore", target=target)):
            mapper.fold_observation(obs)
            digests.append(canonical(mapper))
    return mapper, digests


@pytest.mark.parametrize("known_map, moves", sorted(PINNED))
def test_seeded_follow_gives_the_pinned_particles(known_map, moves):
    mapper, digests = follow(known_map, moves=moves)
    hung = [n for p in mapper.particles for n in p.nodes.values() if n.id.startswith("h")]
    assert len(digests) > 30 and len({id(p.track) for p in mapper.particles}) > 1
    if not known_map:   # a detection found its hypothesis, and misses pruned others
        assert any(n.key is not None for n in hung) and len(hung) < 10 * len(mapper.particles)
    assert hashlib.sha256("\n".join(digests).encode()).hexdigest() == PINNED[(known_map, moves)]


def test_draw_makes_the_draws_of_generator_choice():
    """observe.draw_index stands in for rng.choice(n, p=w / Σw) in association and grounding: the same
    index and the same stream after it, for weights spanning many magnitudes and with zeros."""
    ours, numpys, weights = np.random.default_rng(5), np.random.default_rng(5), np.random.default_rng(1)
    for i in range(5000):
        n = int(weights.integers(1, 8))
        w = weights.random(n) ** 3 * 10.0 ** weights.uniform(-30, 5)
        if i % 7 == 0 and n > 1:
            w[int(weights.integers(0, n))] = 0.0
        assert draw_index(ours, w) == int(numpys.choice(n, p=w / w.sum()))
    assert ours.random() == numpys.random()
    with pytest.raises(ValueError, match="weights"):
        draw_index(ours, np.zeros(3))
