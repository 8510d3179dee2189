"""Demonstration corpora from the world generators: the expert is the shortest place-graph path.

For the generated worlds (hydrant/cone rooms, office with a kitchen down the hallway) the
generator knows the goal the command means; the demonstration is the shortest path in the
world's place graph from the start to the place nearest that goal (the issue's expert), with
the goal object or region as the SDC's landmark. Specs name a generator and how many worlds:
`hydrant-cone:2H1C:behind:12` (layout, command relation, count) or `office-kitchen:6`.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from bridge.sim.world import dump_world
from bridge.sim.worlds import hydrant_cone, office_kitchen

from .training import world_graph


def parse_spec(spec: str) -> tuple[str, dict, int]:
    parts = spec.split(":")
    try:
        if parts[0] == "hydrant-cone" and len(parts) in (4, 5):
            sensor_range = float(parts[4]) if len(parts) == 5 else None
            return parts[0], {"config": parts[1], "relation": None if parts[2] == "null" else parts[2],
                              "sensor_range": sensor_range}, int(parts[3])
        if parts[0] == "office-kitchen" and len(parts) == 2:
            return parts[0], {}, int(parts[1])
    except ValueError:
        pass
    raise ValueError(f"bad corpus spec {spec!r}: use hydrant-cone:LAYOUT:RELATION:COUNT[:RANGE_M] "
                     "(e.g. hydrant-cone:2H1C:behind:12:3) or office-kitchen:COUNT")


def generate_world(generator: str, options: dict, seed: int):
    if generator == "hydrant-cone":
        return hydrant_cone.generate(options["config"], seed=seed, relation=options["relation"],
                                     sensor_range=options.get("sensor_range"))
    return office_kitchen.generate(seed=seed)


def demonstration(world) -> dict:
    """One corpus direction: the world's command along the shortest path to its goal."""
    if world.goal is None or not world.command:
        raise ValueError(f"world {world.name!r} has no goal or command to demonstrate")
    graph = world_graph(world)
    start, goal = world.start_place, world.places.nearest(world.goal.x, world.goal.y)
    path = graph.path(start, goal)
    if path is None:
        raise ValueError(f"world {world.name!r}: no path from {start} to the goal place {goal}")
    return {"id": world.name, "text": world.command,
            "start": {"x": world.robot[0], "y": world.robot[1], "theta": world.robot[2]},
            "path": path, "landmarks": [world.goal.object or world.goal.region],
            "goal": {"x": world.goal.x, "y": world.goal.y}}


def write_corpora(specs: list[str], out_dir: str | Path, first_seed: int = 0) -> list[Path]:
    """One world file and one single-direction corpus file per generated world; returns the corpora."""

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for spec in specs:
        generator, options, count = parse_spec(spec)
        for seed in range(first_seed, first_seed + count):
            world = generate_world(generator, options, seed)
            dump_world(world.raw, out / f"{world.name}.yaml")
            corpus = out / f"{world.name}.corpus.yaml"
            corpus.write_text(yaml.safe_dump({"world": f"{world.name}.yaml", "directions": [demonstration(world)]},
                                             sort_keys=False), encoding="utf-8")
            written.append(corpus)
    return written
