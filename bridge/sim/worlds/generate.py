"""`langmap worlds <generator>`: write generated world files (seeded, deterministic).

    langmap worlds hydrant-cone --config 2H1C --command behind --range 3 --seed 3 -o w.yaml
    langmap worlds office-kitchen --seed 0 -o kitchen.yaml
    langmap worlds hydrant-cone --config 1H2C --count 10 -o worlds/   # seeds 0..9
    langmap worlds office-floor --floors 10 --directions 24 -o floors/  # worlds + corpus files
    langmap worlds hallways --seed 3 -o hall.yaml
    langmap worlds town --seed 3 -o town.yaml
    langmap worlds hallways --corpus --count 5 --directions 30 -o halls/   # worlds + corpus files
"""

from __future__ import annotations

import math
import statistics
import sys
from pathlib import Path
from typing import Optional

import networkx as nx

from . import floor_directions, hallway_directions, hallways, hydrant_cone, office_floor, office_kitchen, town
from ..world import World, dump_world


def configure(parser, command: str) -> None:
    sub = parser.add_subparsers(dest="generator", metavar="GENERATOR", required=True)
    hc = sub.add_parser("hydrant-cone", help="open room with hydrants and cones (thesis Tables 7.2/7.4)")
    hc.add_argument("--config", dest="layout", default="1H1C", help="hydrants and cones, e.g. 2H1C (default %(default)s)")
    hc.add_argument("--command", dest="relation", default="behind", choices=["behind", "nearest", "null"],
                    help="the direction whose meaning picks the goal hydrant (default %(default)s)")
    hc.add_argument("--range", type=float, default=None, help="sensing range in m (default configs/sim.yaml)")
    ok = sub.add_parser("office-kitchen", help="office, hallway and kitchen down the hallway (thesis Table 7.5)")
    ok.add_argument("--range", type=float, default=None, help="sensing range in m (default configs/sim.yaml)")
    of = sub.add_parser("office-floor", help="office floors and a corpus of directions with demonstrations "
                                             "(thesis §4.5, §6.3)")
    of.add_argument("--floors", type=int, default=10, help="floors, seeds SEED..SEED+FLOORS-1 (default %(default)s)")
    of.add_argument("--directions", type=int, default=24, help="directions per floor (default %(default)s)")
    of.add_argument("--range", type=float, default=None, help="sensing range in m (default configs/sim.yaml)")
    of.add_argument("--seed", type=int, default=0, help="first floor seed (default %(default)s)")
    of.add_argument("-o", "--out", required=True, help="directory for the floors and their corpus files")
    hw = sub.add_parser("hallways", help="corridor networks with floors, pictures and furniture; with --corpus, "
                                         "directions as people write them")
    hw.add_argument("--range", type=float, default=None, help="sensing range in m (default configs/sim.yaml)")
    hw.add_argument("--corpus", action="store_true",
                    help="also write a corpus of directions per world; -o is then a directory")
    hw.add_argument("--directions", type=int, default=30, help="directions per world with --corpus (default %(default)s)")
    tw = sub.add_parser("town", help="outdoor town: buildings, cars, barrels, hydrants, gas pumps, terrain "
                                     "(thesis Ch. 8)")
    tw.add_argument("--range", type=float, default=None, help="sensing range in m (default configs/sim.yaml)")
    for p in (hc, ok, hw, tw):
        p.add_argument("--seed", type=int, default=0, help="world seed (default %(default)s)")
        p.add_argument("--count", type=int, default=1, help="worlds for seeds SEED..SEED+COUNT-1; -o is then a directory")
        p.add_argument("-o", "--out", required=True, help="world file to write (a directory with --count > 1)")


def goal_distance(world: World) -> Optional[float]:
    """Shortest place-graph path from the start to the goal (into a goal region): the known-map
    distance the thesis' Tables 7.4/7.5 compare against."""
    if world.goal is None:
        return None
    graph = nx.Graph()
    for a, b in world.places.edges:
        graph.add_edge(a, b, weight=math.dist(world.places.nodes[a], world.places.nodes[b]))
    dist = nx.single_source_dijkstra_path_length(graph, world.start_place, weight="weight")
    if world.goal.region is not None:
        region = next(r for r in world.regions if r.id == world.goal.region)
        inside = [d for p, d in dist.items() if region.contains(*world.places.nodes[p])]
        return min(inside) if inside else None
    return dist.get(world.places.nearest(world.goal.x, world.goal.y))


def make(args, seed: int) -> World:
    if args.generator == "hydrant-cone":
        return hydrant_cone.generate(args.layout, seed=seed, sensor_range=args.range, relation=args.relation)
    if args.generator == "hallways":
        return hallways.generate(seed=seed, sensor_range=args.range)
    if args.generator == "town":
        return town.generate(seed=seed, sensor_range=args.range)
    return office_kitchen.generate(seed=seed, sensor_range=args.range)


def write_pairs(out: Path, seeds: range, per_world: int, generator, composer, sensor_range=None,
                quiet: bool = False) -> list[Path]:
    """Worlds from `generator.generate` with one corpus file each from `composer.compose`
    (the same seed for both); returns the corpus paths. Each pair is named on stdout unless `quiet`."""
    out.mkdir(parents=True, exist_ok=True)
    corpora = []
    for s in seeds:
        world = generator.generate(seed=s, sensor_range=sensor_range)
        world_path = out / f"{world.name}.yaml"
        dump_world(world.raw, world_path)
        corpus_path = out / f"{world.name}.corpus.yaml"
        floor_directions.write_corpus(world, world_path, composer.compose(world, per_world, seed=s), corpus_path)
        corpora.append(corpus_path)
        if not quiet:
            print(f"{corpus_path}: {per_world} directions on {world.name} ({len(world.places.nodes)} places, "
                  f"{len(world.objects)} objects, {len(world.regions)} regions)", flush=True)
    return corpora


def write_floors(out: Path, floors: int, per_floor: int, seed: int = 0, sensor_range=None) -> list[Path]:
    """Office floors with one corpus file each; returns the corpus paths."""
    return write_pairs(out, range(seed, seed + floors), per_floor, office_floor, floor_directions, sensor_range)


def run(args) -> int:
    if args.generator == "office-floor":
        if args.floors < 1 or args.directions < 1:
            print("langmap worlds office-floor: --floors and --directions must be at least 1", file=sys.stderr)
            return 2
        try:
            write_floors(Path(args.out), args.floors, args.directions, args.seed, args.range)
        except ValueError as exc:
            print(f"langmap worlds office-floor: {exc}", file=sys.stderr)
            return 2
        return 0
    if args.generator == "hallways" and args.corpus:
        if args.count < 1 or args.directions < 1:
            print("langmap worlds hallways: --count and --directions must be at least 1", file=sys.stderr)
            return 2
        try:
            write_pairs(Path(args.out), range(args.seed, args.seed + args.count), args.directions,
                        hallways, hallway_directions, args.range)
        except ValueError as exc:
            print(f"langmap worlds hallways: {exc}", file=sys.stderr)
            return 2
        return 0
    if args.count < 1:
        print("langmap worlds: --count must be at least 1", file=sys.stderr)
        return 2
    out = Path(args.out)
    if args.count > 1:
        out.mkdir(parents=True, exist_ok=True)
    distances = []
    for seed in range(args.seed, args.seed + args.count):
        try:
            world = make(args, seed)
        except ValueError as exc:
            print(f"langmap worlds {args.generator}: {exc}", file=sys.stderr)
            return 2
        path = out / f"{world.name}.yaml" if args.count > 1 else out
        dump_world(world.raw, path)
        goal, known = world.goal, goal_distance(world)
        where = f"goal {goal.object or goal.region} at ({goal.x:.2f}, {goal.y:.2f})" if goal else "no goal"
        if known is not None:
            distances.append(known)
            where += f", {known:.1f} m from the start by the place graph"
        print(f"{path}: {world.name}: {len(world.objects)} objects, {len(world.regions)} regions, "
              f"{len(world.places.nodes)} places, {where}; command: {world.command!r}")
    if len(distances) > 1:
        print(f"known-map distance to the goal over {len(distances)} worlds: "
              f"{statistics.mean(distances):.1f} ± {statistics.stdev(distances):.1f} m (mean ± sd)")
    return 0
