"""`langmap bench loop`: the decision loop's stages timed against their floors (thesis §7.2-7.3).

Real follows on generated office floors (bridge.sim.worlds.office_floor, sized to about N places):
the simulated robot senses, the mapper core folds, the policy fetches the distribution over
a real Zenoh query (the mapper's answer serialized, sent, decoded and validated, as
`policy.peer` does on a silent stream) and decides on what it decoded with `Policy.evaluate`,
which times its own stages, so the numbers are those of the code that runs.

A step is what the robot waits for between its last observation of a move and the next
action: the fold of that observation (the published distribution refreshed), the query
round trip, enumeration (place graph + Eq. 6.1), features (Eq. 6.3-6.8) and cost (Eq. 6.9).
After a stop on a non-final SDC the policy decides again on the same distribution (no fold,
no query), as on the wire. Floors, measured in the same run: the bare-GTSAM update of
`mapper.bench` on the run's own graph and observations, the round trip of an empty query,
and one matrix product of the step's precomputed features with the model's weights.
"""

from __future__ import annotations

import copy
import dataclasses
import gc
import itertools
import json
import sys
import time
import tracemalloc
from dataclasses import dataclass, field

import numpy as np

from bridge import keys
from bridge.messages import MapDistribution
from bridge.session import Peer, free_tcp_endpoint, open_hub
from bridge.sim.config import load_config
from bridge.sim.robot import SimRobot
from bridge.sim.world import load_world
from bridge.sim.worlds import floor_directions, office_floor
import language
from mapper import Mapper
from mapper.bench import bare_latency

from ..decision import Policy

STAGES = ("mapper_update", "map_query", "enumeration", "features", "cost", "step")
FLOOR_OF = {"mapper_update": "bare_gtsam", "map_query": "empty_query", "cost": "matmul"}
# (places, exponents) are fitted against the place count the policy saw, not the target
EMPTY_KEY_SUFFIX = "bench/empty"
QUERY_TIMEOUT_S = 10.0
TARGET = {"particles": 100, "places": 200, "step_p95_ms": 150.0}   # the target on a 2-core machine (README)
MIN_STEPS = 2                   # a row over its --budget still measures this many decisions
_COMMANDS = itertools.count()   # every followed direction its own command id (the policy keys SDC starts by it)


def configure(parser, command: str) -> None:
    parser.add_argument("--particles", default="10,50,100,200", help="map particle counts, comma-separated (default %(default)s)")
    parser.add_argument("--places", default="50,200,800", help="world sizes in places, comma-separated (default %(default)s)")
    parser.add_argument("--world", default=None, metavar="FILE",
                        help="time follows on this world file instead of generated office floors (--places is then "
                             "ignored); the directions go to its command, its object labels and its region labels")
    parser.add_argument("--steps", type=int, default=6, help="measured decisions per (world, particles) row (default %(default)s)")
    parser.add_argument("--budget", type=float, default=30.0,
                        help="seconds per row after which it stops at MIN_STEPS decisions or more (default %(default)s)")
    parser.add_argument("--floor-updates", type=int, default=6,
                        help="observations replayed into bare ISAM2s for the mapper floor (default %(default)s)")
    parser.add_argument("--unknown-map", action="store_true",
                        help="start with an unknown map (default: the world is revealed at the start, so the policy's "
                             "place graph and the particles hold the whole world)")
    parser.add_argument("--seed", type=int, default=0, help="world, mapper and simulator seed (default %(default)s)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def int_list(text: str, what: str) -> list[int]:
    try:
        values = [int(v) for v in str(text).split(",") if v.strip()]
    except ValueError:
        raise ValueError(f"--{what}: expected comma-separated integers, got {text!r}") from None
    if not values or min(values) < 1:
        raise ValueError(f"--{what}: expected positive integers, got {text!r}")
    return values


def progress(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


# ---------------------------------------------------------------- worlds

def floor_world(places: int, seed: int):
    """An office floor of about `places` 1 m places (cells ≈ places; aspect 3:2, at least the
    12 × 5 cells a floor's rooms need) with directions composed on it."""

    params = copy.deepcopy(load_config()["generators"]["office-floor"])
    width = max(int(round((places * 1.5) ** 0.5)), 12)
    height = max(int(round(places / width)), 5)
    params["size"] = [[width, width], [height, height]]
    try:
        world = office_floor.generate(seed=seed, params=params)
        directions = [d["text"] for d in floor_directions.compose(world, 3, seed=seed)]
    except ValueError as exc:
        raise ValueError(f"no {width} x {height} m office floor for {places} places (seed {seed}): {exc}") from None
    return world, directions


WORLD_DIRECTIONS = 3             # directions followed on a --world file, cycled until the row has its steps


def world_directions(world, seed: int) -> list[str]:
    """Directions any world affords: its own command, then "go to the L" for labels of its objects
    and regions (a seeded choice), so a world file with no corpus is timed as readily as a floor."""
    labels = sorted({o.label for o in world.objects} | {r.label for r in world.regions})
    if not labels and not world.command:
        raise ValueError(f"--world: {world.name} has no command, objects or regions to give directions to")
    rng = np.random.default_rng(seed)
    chosen = [labels[i] for i in rng.permutation(len(labels))[:WORLD_DIRECTIONS]]
    return ([world.command] if world.command else []) + [f"go to the {label}" for label in chosen]


def worlds(args):
    """(places target, world, directions) per row group: the --world file, or a floor per --places."""
    if args.world:
        try:
            world = load_world(args.world)
        except OSError as exc:
            raise ValueError(f"--world: cannot read {args.world}: {exc.strerror or exc}") from None
        except ValueError as exc:
            raise ValueError(f"--world: {exc}") from None
        return [(len(world.places.nodes), world, world_directions(world, args.seed))]
    return [(target, *floor_world(target, args.seed)) for target in int_list(args.places, "places")]


# ---------------------------------------------------------------- the wire

class Wire:
    """A private hub, a mapper-side peer answering the map query from the bench's mapper as the
    daemon does (`Mapper.payload`, built once per update), and a policy-side peer asking it: the
    same query `policy.peer` makes (the compact encoding, `?format=compact`), in one process."""

    def __init__(self, robot: str = keys.DEFAULT_ROBOT):
        endpoint = free_tcp_endpoint()
        self.hub = open_hub(endpoint)
        self.mapper_peer = Peer("mapper", robot, listen=["tcp/127.0.0.1:0"], connect=[endpoint])
        self.policy_peer = Peer("policy", robot, listen=["tcp/127.0.0.1:0"], connect=[endpoint])
        for peer in (self.mapper_peer, self.policy_peer):
            if not peer.wait_for_peer(5.0):
                raise RuntimeError("bench loop: a peer did not connect to the private hub")
        self.mapper = None
        self.map_key = f"{keys.map_query(robot)}?format=compact"
        self.empty_key = f"{keys.PREFIX}/{robot}/{EMPTY_KEY_SUFFIX}"
        self.mapper_peer.queryable(keys.map_query(robot),
                                   lambda key, params: self.mapper.payload(params.get("format", "v1")))
        self.mapper_peer.queryable(self.empty_key, lambda key, params: "")

    def ask(self, key: str) -> bytes:
        for reply in self.policy_peer.query(key, timeout=QUERY_TIMEOUT_S):
            if reply.ok:
                return reply.payload
            raise RuntimeError(f"bench loop: query {key} failed: {reply.payload.decode('utf-8', 'replace')}")
        raise RuntimeError(f"bench loop: query {key} got no reply within {QUERY_TIMEOUT_S:g} s")

    def distribution(self) -> MapDistribution:
        return MapDistribution.from_json(self.ask(self.map_key))

    def close(self) -> None:
        self.policy_peer.close()
        self.mapper_peer.close()
        self.hub.close()


# ---------------------------------------------------------------- measuring

def timed(call, *args):
    t = time.perf_counter()
    out = call(*args)
    return out, time.perf_counter() - t


def heap_bytes(world, text: str, particles: int, args) -> int:
    """Python heap (tracemalloc) held by a mapper of `particles` that has folded the start
    observation and the direction, plus its distribution decoded as the policy holds it.
    GTSAM's C++ memory is not counted; the fit over particle counts removes what is fixed."""

    gc.collect()
    tracemalloc.start()
    try:
        mapper = Mapper({"particles": particles}, seed=args.seed)
        mapper.fold_observation(SimRobot(world, seed=args.seed, known_map=not args.unknown_map).initial_observation())
        mapper.fold_annotations(language.read(text, "bench-memory").annotations)
        held = (mapper, MapDistribution.from_json(mapper.distribution().to_json()))
        gc.collect()
        current, _ = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    del held
    return current


@dataclass
class Row:
    places_target: int
    particles: int
    samples: dict = field(default_factory=lambda: {s: [] for s in STAGES})
    floors: dict = field(default_factory=lambda: {"bare_gtsam": [], "empty_query": [], "matmul": []})
    places_seen: list = field(default_factory=list)
    actions_seen: list = field(default_factory=list)
    wire_bytes: list = field(default_factory=list)
    keep: bool = False                                 # keep each decision's inputs (tests check them)
    decisions: list = field(default_factory=list)      # (sdcs, sdc_index, distribution, action)
    heap_bytes: int = 0


def decide_timed(policy, sdcs, k, dist, row: Row, matmul_repeats: int = 5):
    """Policy.evaluate with its stage times recorded; also the matmul floor on the same features."""
    decision = policy.evaluate(sdcs, k, dist)
    weights = policy.model.effective(decision.blocks) * policy.model.mask
    best = float("inf")
    for _ in range(matmul_repeats):
        t = time.perf_counter()
        decision.features @ weights
        best = min(best, time.perf_counter() - t)
    row.floors["matmul"].append(best)
    for stage, seconds in decision.seconds.items():
        row.samples[stage].append(seconds)
    row.actions_seen.append(len(decision.candidates))
    row.places_seen.append(len(dist.places.nodes))
    return decision, sum(decision.seconds.values())


def follow_row(world, directions, particles: int, steps: int, wire: Wire, policy, args, row: Row) -> list:
    """Follow directions (the next one when a run ends) until `steps` decisions are measured, or
    MIN_STEPS once the row's --budget is spent; returns the observations of the longest follow
    (the mapper floor replays them: each follow starts a new mapper, its seq from 0)."""

    runs, began = [], time.perf_counter()

    def enough() -> bool:
        done = len(row.samples["step"])
        return done >= steps or (done >= MIN_STEPS and time.perf_counter() - began > args.budget)

    for n, text in enumerate(directions * steps):
        if enough():
            break
        parse = language.read(text, f"bench-{next(_COMMANDS)}")
        policy.reset()
        mapper = Mapper({"particles": particles}, seed=args.seed + n)
        wire.mapper = mapper
        robot = SimRobot(world, seed=args.seed + n, noise=True, known_map=not args.unknown_map)
        first = robot.initial_observation()
        mapper.fold_observation(first)
        mapper.fold_annotations(parse.annotations)
        policy.prepare(parse, mapper.distribution())   # as the peer does while the mapper folds the parse
        folded = [first]
        runs.append(folded)
        dist, k, last_fold = None, 0, None
        while k < len(parse.sdcs) and not enough():
            if dist is None:
                payload, query_s = timed(wire.ask, wire.map_key)
                dist, decode_s = timed(MapDistribution.from_json, payload)
                query_s += decode_s
                row.samples["map_query"].append(query_s)
                row.wire_bytes.append(len(payload) / max(len(dist.particles), 1))
            else:
                query_s = 0.0
            if dist.places.visited is None:
                break
            decision, decide_s = decide_timed(policy, parse.sdcs, k, dist, row)
            action = decision.action(dist.command_id, k)
            if row.keep:
                row.decisions.append((parse.sdcs, k, dist, action))
            row.samples["step"].append((last_fold or 0.0) + query_s + decide_s)
            if action.kind == "stop":
                k, last_fold = k + 1, None
                continue
            for obs in robot.execute(action):
                _, last_fold = timed(mapper.fold_observation, obs)
                row.samples["mapper_update"].append(last_fold)
                folded.append(obs)
            dist = None
    return max(runs, key=len, default=[])


def mapper_floor(mapper_particles: int, observations, args, seed: int) -> list[float]:
    """mapper.bench's bare-GTSAM update (N independent ISAM2s, no mapper logic) on this run's
    graph: a mapper refolded with the run's first observations, then the next ones replayed."""

    mapper = Mapper({"particles": 1}, seed=seed)
    head = max(len(observations) - args.floor_updates, 1)
    for obs in observations[:head]:
        mapper.fold_observation(obs)
    has_keys = any(n.key is not None and n.kind == "object" for n in mapper.particles[0].nodes.values())
    replay = [o if has_keys else dataclasses.replace(o, detections=[]) for o in observations[head:]]
    return bare_latency(mapper, replay, mapper_particles) if replay else []


def empty_query_floor(wire: Wire, repeats: int) -> list[float]:
    return [timed(wire.ask, wire.empty_key)[1] for _ in range(repeats)]


# ---------------------------------------------------------------- summary

def percentile_ms(samples, q: float):
    return None if not len(samples) else float(np.percentile(np.asarray(samples) * 1000.0, q))


def fit_exponent(xs, ys):
    """Slope of log y on log x (None with fewer than two distinct x)."""
    pts = [(x, y) for x, y in zip(xs, ys) if x and y and x > 0 and y > 0]
    if len({x for x, _ in pts}) < 2:
        return None
    lx, ly = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    return float(np.polyfit(lx, ly, 1)[0])


def summarize(row: Row) -> dict:
    stages = {s: {"p50_ms": percentile_ms(v, 50), "p95_ms": percentile_ms(v, 95), "n": len(v)}
              for s, v in row.samples.items()}
    floors = {f: {"p50_ms": percentile_ms(v, 50), "p95_ms": percentile_ms(v, 95), "n": len(v)}
              for f, v in row.floors.items()}
    ratios = {}
    for stage, floor in {**FLOOR_OF, "features": "matmul", "enumeration": "matmul"}.items():
        a, b = stages[stage]["p50_ms"], floors[floor]["p50_ms"]
        ratios[stage] = None if a is None or not b else a / b
    return {"places_target": row.places_target, "particles": row.particles,
            "places": float(np.mean(row.places_seen)) if row.places_seen else 0.0,
            "actions": float(np.mean(row.actions_seen)) if row.actions_seen else 0.0,
            "stages": stages, "floors": floors, "ratio_to_floor_p50": ratios,
            "wire_bytes_per_particle": float(np.mean(row.wire_bytes)) if row.wire_bytes else 0.0,
            "heap_mb": row.heap_bytes / 2 ** 20}


def scaling(rows: list[dict]) -> dict:
    """Exponents of step p50 in particles (per world) and in places (per particle count)."""
    in_particles, in_places, memory = {}, {}, {}
    for target in sorted({r["places_target"] for r in rows}):
        sel = [r for r in rows if r["places_target"] == target]
        in_particles[str(target)] = fit_exponent([r["particles"] for r in sel], [r["stages"]["step"]["p50_ms"] for r in sel])
        if len(sel) > 1:
            memory[str(target)] = float(np.polyfit([r["particles"] for r in sel], [r["heap_mb"] * 1024 for r in sel], 1)[0])
    for n in sorted({r["particles"] for r in rows}):
        sel = [r for r in rows if r["particles"] == n]
        in_places[str(n)] = fit_exponent([r["places"] for r in sel], [r["stages"]["step"]["p50_ms"] for r in sel])
    return {"step_exponent_in_particles": in_particles, "step_exponent_in_places": in_places,
            "heap_kb_per_particle": memory}


# ---------------------------------------------------------------- run

def measure(args, keep_decisions: bool = False) -> dict:
    particle_counts = int_list(args.particles, "particles")
    if args.steps < 1 or args.budget <= 0:
        raise ValueError("--steps and --budget: need at least one measured decision and a positive budget")
    groups = worlds(args)
    policy = Policy()
    wire = Wire()
    rows, raw = [], []
    try:
        for i, (target, world, directions) in enumerate(groups):
            progress(f"world {world.name} sized for {target} places: {len(world.places.nodes)} places, "
                     f"{len(world.objects)} objects, {len({o.label for o in world.objects})} object labels")
            # load what loads lazily (WordNet synsets, similarity caches) before memory and time are measured
            for text in directions:
                language.read(text, "bench-warm-up")
            if i == 0:
                follow_row(world, directions, 1, 1, wire, policy, args, Row(target, 1))
            for n in particle_counts:
                row = Row(target, n, keep=keep_decisions)
                t = time.perf_counter()
                observations = follow_row(world, directions, n, args.steps, wire, policy, args, row)
                row.heap_bytes = heap_bytes(world, directions[0], n, args)
                row.floors["bare_gtsam"] = mapper_floor(n, observations, args, args.seed)
                row.floors["empty_query"] = empty_query_floor(wire, max(args.steps, 10))
                rows.append(summarize(row))
                raw.append(row)
                s = rows[-1]["stages"]["step"]
                progress(f"  {n:>4} particles: {s['n']} steps, step p50 {s['p50_ms']:.1f} ms p95 {s['p95_ms']:.1f} ms "
                         f"({time.perf_counter() - t:.1f} s)")
    finally:
        wire.close()
    return {"schema": "langmap.bench.loop/1", "known_map": not args.unknown_map, "steps": args.steps,
            "world": args.world,
            "seed": args.seed, "rows": rows, "scaling": scaling(rows), "_raw": raw}


def fmt(v, unit="") -> str:
    return "-" if v is None else f"{v:.1f}{unit}"


def print_table(result: dict) -> None:
    print(f"decision loop per step, p50/p95 ms (up to {result['steps']} decisions per row, 'steps' measured; "
          f"{'known' if result['known_map'] else 'unknown'} map at start)")
    head = f"{'places':>6} {'parts':>5} {'acts':>5} {'steps':>5}"
    for s in STAGES:
        head += f" {s[:12]:>13}"
    print(head + f" {'KB/part wire':>12}")
    for r in result["rows"]:
        line = f"{r['places']:>6.0f} {r['particles']:>5} {r['actions']:>5.0f} {r['stages']['step']['n']:>5}"
        for s in STAGES:
            st = r["stages"][s]
            line += f" {fmt(st['p50_ms']):>6}/{fmt(st['p95_ms']):<6}"
        print(line + f" {r['wire_bytes_per_particle'] / 1024:>12.1f}")
    print("\nfloors p50 ms and stage multiples of them (p50 / floor p50)")
    print(f"{'places':>6} {'parts':>5} {'bareGTSAM':>9} {'×':>6} {'emptyQ':>7} {'×':>6} {'matmul':>8} "
          f"{'enum×':>8} {'feat×':>8} {'cost×':>8} {'heap MB':>7}")
    for r in result["rows"]:
        f, x = r["floors"], r["ratio_to_floor_p50"]
        print(f"{r['places']:>6.0f} {r['particles']:>5} {fmt(f['bare_gtsam']['p50_ms']):>9} {fmt(x['mapper_update']):>6} "
              f"{f['empty_query']['p50_ms']:>7.2f} {fmt(x['map_query']):>6} {f['matmul']['p50_ms']:>8.3f} "
              f"{fmt(x['enumeration']):>8} {fmt(x['features']):>8} {fmt(x['cost']):>8} {r['heap_mb']:>7.1f}")
    sc = result["scaling"]
    print("\nstep-time exponent (log-log fit of step p50)")
    print("  in particles, per world: " + ", ".join(f"{k} places: {fmt(v)}" if v is None else f"{k} places: {v:.2f}"
                                                    for k, v in sc["step_exponent_in_particles"].items()))
    print("  in places, per particle count: " + ", ".join(f"{k}: {'-' if v is None else f'{v:.2f}'}"
                                                        for k, v in sc["step_exponent_in_places"].items()))
    for r in result["rows"]:
        if r["particles"] == TARGET["particles"] and r["places_target"] == TARGET["places"]:
            p95 = r["stages"]["step"]["p95_ms"]
            print(f"  target: {TARGET['particles']} particles x {TARGET['places']} places, step p95 "
                  f"<= {TARGET['step_p95_ms']:g} ms: measured {p95:.0f} ms "
                  f"({'met' if p95 <= TARGET['step_p95_ms'] else 'not met'})")
    if sc["heap_kb_per_particle"]:
        print("  memory (slope of Python heap in particles): " +
              ", ".join(f"{v:.0f} KB per particle ({k} places)" for k, v in sc["heap_kb_per_particle"].items()))


def run(args) -> int:
    try:
        result = measure(args)
    except ValueError as exc:
        print(f"langmap bench loop: {exc}", file=sys.stderr)
        return 2
    result.pop("_raw")
    if args.json:
        print(json.dumps(result))
    else:
        print_table(result)
    return 0
