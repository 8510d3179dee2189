"""The filter's speed-ups do not change its results: a seeded follow on a known-map
office floor (regions, places, occluders, keyframes, association with observed and
hypothesized nodes, negative information, resampling; thesis §5.2-5.4) ends in the same
particles as the filter before them. The digest was recorded from the unoptimized filter
(commit 5aa06f1), and again when region extents were first merged by a monotone chain instead
of Qhull: the same hull, its vertices listed from another start (test_region_hulls_are_qhulls_hulls;
over world and mapper seeds 0-5 of this follow, ESS, nodes, landmark and pose errors came out the
same to the last digit). It reads the particles, not the wire view, and hangs the hypotheses
itself rather than grounding language, so it pins the observation fold alone."""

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
PINNED = {(False, 4): "b834baf58aa30c2bcc0967d0f9c63e4566e651a703151ede1d13d33d3e1b754b",
          (True, 1): "83946f0e4c97755f24e1eff491b2b205a56a7f4b1960306b093fa3f94988acf5"}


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


def test_region_hulls_are_qhulls_hulls():
    """filter._convex_hull merges region extents: Qhull's hull, counter-clockwise, for point sets
    of a region's size. Every Qhull vertex is one of ours, in the same cyclic order, and the area is
    the same; a point within round-off of an edge may be kept where Qhull's tolerance drops it."""
    from scipy.spatial import ConvexHull
    from mapper.filter import _convex_hull

    def area(p):
        return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))

    rng = np.random.default_rng(2)
    for i in range(500):
        points = rng.normal(size=(int(rng.integers(3, 30)), 2)) * rng.uniform(0.5, 20)
        if i % 5 == 0:   # points along a side, and a repeated corner
            points = np.vstack([points, np.linspace(points[0], points[1], 4), points[:1]])
        ours, qhull = _convex_hull(points), points[ConvexHull(points).vertices]
        at = [next(j for j in range(len(ours)) if np.array_equal(ours[j], q)) for q in qhull]
        turns = np.diff(at + at[:1]) % len(ours)
        assert np.all(turns > 0) and turns.sum() == len(ours)       # one lap, in Qhull's order
        assert area(ours) > 0 and abs(area(ours) - area(qhull)) <= 1e-9 * area(qhull)
