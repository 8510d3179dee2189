"""The filter's speed-ups do not change its results (issue 9): a seeded follow on a known-map
office floor (regions, places, occluders, keyframes, Dirichlet grounding, negative
information, resampling; thesis §5.2-5.4) gives the same distribution as the code before
them. The pinned digest was recorded from the unoptimized filter (commit 5aa06f1)."""

import hashlib
import json

from bridge.messages import Action, Annotations, Entity, Relation
from bridge.sim import office_floor
from bridge.sim.robot import SimRobot
from mapper import Mapper

DIRECTION = Annotations(command_id="pin", entities=[Entity(ref="a", label="kitchen"), Entity(ref="b", label="door"),
                                                    Entity(ref="c", label="chair")],
                        relations=[Relation(relation="near", figure="c", ground="b"),
                                   Relation(relation="down", figure="b", ground="a")])
PINNED = "586121ab66d120de986d42240a8c82edee5d539687cbe5c3ffc5f7ae091f601c"


def canonical(dist) -> str:
    """The distribution with floats at 9 significant digits: round-off in the last bits of a
    BLAS call is not a different distribution, anything else is."""
    def walk(v):
        if isinstance(v, float):
            return float(f"{v:.9g}")
        if isinstance(v, dict):
            return {k: walk(x) for k, x in v.items()}
        if isinstance(v, list):
            return [walk(x) for x in v]
        return v
    return json.dumps(walk(dist.to_dict()), sort_keys=True)


def follow(particles: int = 20, seed: int = 3, moves: int = 3):
    world = office_floor.generate(seed=0)
    robot = SimRobot(world, seed=seed, noise=True, known_map=True)
    mapper = Mapper({"particles": particles}, seed=seed)
    digests = [canonical(mapper.fold_observation(robot.initial_observation())),
               canonical(mapper.fold_annotations(DIRECTION))]
    targets = sorted(world.places.nodes)
    for i in range(moves):   # a fixed tour: every 29th place, by the robot's own planner
        target = targets[(29 * i + 11) % len(targets)]
        for obs in robot.execute(Action(command_id="pin", sdc_index=0, kind="explore", target=target)):
            digests.append(canonical(mapper.fold_observation(obs)))
    return mapper, digests


def test_seeded_follow_gives_the_pinned_distribution():
    mapper, digests = follow()
    assert len(digests) > 20 and mapper.ess > 0
    assert hashlib.sha256("\n".join(digests).encode()).hexdigest() == PINNED
