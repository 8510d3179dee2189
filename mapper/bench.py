"""`langmap bench mapper` and `langmap bench soak`: the mapper's update latency, measured.

mapper: one observation update (odometry + 3 detections, the published estimates refreshed:
`distribution()`) for 10–200 particles on a map of ~200 observed objects, next to the same
factors solved by N bare, independent GTSAM ISAM2 instances (update + calculateEstimate each,
no mapper logic). soak: many observations into one mapper, latency percentiles and memory.
"""

from __future__ import annotations

import json
import math
import resource
import sys
import time

import gtsam
import numpy as np
from gtsam.symbol_shorthand import X

from bridge.messages import Annotations, Detection, Entity, Relation

from .core import Mapper
from .observe import bearing_range_noise
from .scripted import ScriptedRobot

LABELS = ["cone", "chair", "door", "table", "plant", "bin", "sign", "lamp", "box", "bench"]


def configure(parser, command: str) -> None:
    if command == "soak":
        parser.add_argument("--observations", type=int, default=20_000, help="observations to fold (default %(default)s)")
        parser.add_argument("--particles", type=int, default=100, help="particles (default %(default)s)")
        parser.add_argument("--places", type=int, default=200,
                            help="objects along the corridor, about 4 per metre (default %(default)s)")
        parser.add_argument("--keyframe-radius", type=float, default=1.0,
                            help="keyframes.radius in metres, 0 for a pose per observation (default %(default)s)")
    else:
        parser.add_argument("--particles", type=int, nargs="+", default=[10, 50, 100, 200],
                            help="particle counts (default %(default)s)")
        parser.add_argument("--nodes", type=int, default=200, help="observed objects in the map (default %(default)s)")
        parser.add_argument("--updates", type=int, default=40, help="measured updates per row (default %(default)s)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def corridor_world(nodes: int, rng: np.random.Generator) -> list[tuple[str, float, float]]:
    """`nodes` objects along a corridor 2 m either side of y = 0, about 1 per 0.25 m of length."""
    xs = np.sort(rng.uniform(1.0, 1.0 + nodes * 0.25, nodes))
    ys = rng.uniform(-2.0, 2.0, nodes)
    return [(LABELS[i % len(LABELS)], float(x), float(y)) for i, (x, y) in enumerate(zip(xs, ys))]


def three_nearest(robot: ScriptedRobot, pose) -> list[Detection]:
    """What the measured update sees: the 3 nearest objects in view."""
    seen = robot.visible(pose)
    return sorted(seen, key=lambda d: math.hypot(d.x, d.y))[:3]


def build(particles: int, nodes: int, seed: int):
    """A mapper that has driven the corridor once (every object observed) and heard one direction."""
    rng = np.random.default_rng(seed)
    world = corridor_world(nodes, rng)
    robot = ScriptedRobot(world, sensor_range=5.0)
    mapper = Mapper({"particles": particles}, seed=seed)
    length = 1.0 + nodes * 0.25
    for x in np.arange(0.0, length + 1.0, 1.0):
        mapper.fold_observation(robot.move((float(x), 0.0, 0.0)))
    mapper.fold_annotations(Annotations(command_id="bench", entities=[Entity(ref="a", label="hydrant"),
                                                                      Entity(ref="b", label="cone")],
                                        relations=[Relation(relation="behind", figure="a", ground="b")]))
    return mapper, robot, length


def measured_steps(robot: ScriptedRobot, length: float, updates: int):
    """Observations of the measured loop: back along the corridor, 3 detections each."""
    out = []
    x = robot.pose[0]
    for i in range(updates):
        x = x - 0.5 if x - 0.5 > 1.0 else length
        obs = robot.move((x, 0.0, math.pi if i % 2 else 0.0))
        obs.detections = three_nearest(robot, robot.pose)
        out.append(obs)
    return out


def mapper_latency(mapper: Mapper, steps) -> list[float]:
    out = []
    for obs in steps:
        t = time.perf_counter()
        mapper.fold_observation(obs)
        mapper.distribution()
        out.append(time.perf_counter() - t)
    return out


def bare_latency(mapper: Mapper, steps, n: int) -> list[float]:
    """N independent ISAM2s on the mapper's graph, each given the same new factors per step."""
    track = mapper.particles[0].track
    graph, estimate = track.isam.getFactorsUnsafe(), track.estimate
    solvers = []
    for _ in range(n):
        isam = gtsam.ISAM2()
        isam.update(graph, estimate)
        solvers.append(isam)
    keys = {}
    for node in mapper.particles[0].nodes.values():
        if node.key is not None and node.kind == "object":
            keys[node.key] = track.point(node.key)
    pose, k = track.pose(), track.poses
    out = []
    for obs in steps:
        odo = obs.odometry
        step = gtsam.Pose2(odo.dx, odo.dy, odo.dtheta)
        pose = pose.compose(step)
        new_graph, values = gtsam.NonlinearFactorGraph(), gtsam.Values()
        new_graph.add(gtsam.BetweenFactorPose2(X(k - 1), X(k), step, gtsam.noiseModel.Diagonal.Sigmas(np.asarray(odo.sigma))))
        values.insert(X(k), pose)
        for det in obs.detections:   # ground-truth association: the nearest mapped object
            at = np.asarray(pose.transformFrom(np.array([det.x, det.y])))
            key = min(keys, key=lambda key: float(np.sum((keys[key] - at) ** 2)))
            new_graph.add(gtsam.BearingRangeFactor2D(X(k), key, gtsam.Rot2(math.atan2(det.y, det.x)),
                                                     math.hypot(det.x, det.y), bearing_range_noise(det.x, det.y, det.sigma)))
        k += 1
        t = time.perf_counter()
        for isam in solvers:
            isam.update(new_graph, values)
            isam.calculateEstimate()
        out.append(time.perf_counter() - t)
    return out


def percentiles(samples) -> tuple[float, float]:
    ms = np.asarray(samples) * 1000.0
    return float(np.percentile(ms, 50)), float(np.percentile(ms, 95))


def bench_mapper(args) -> int:
    rows = []
    for n in args.particles:
        mapper, robot, length = build(n, args.nodes, args.seed)
        steps = measured_steps(robot, length, args.updates)
        nodes = int(np.mean([len(p.nodes) for p in mapper.particles]))
        m50, m95 = percentiles(mapper_latency(mapper, steps))
        b50, b95 = percentiles(bare_latency(mapper, steps, n))
        rows.append({"particles": n, "nodes": nodes, "mapper_p50_ms": m50, "mapper_p95_ms": m95,
                     "bare_p50_ms": b50, "bare_p95_ms": b95, "ratio_p50": m50 / b50, "ratio_p95": m95 / b95})
    if args.json:
        print(json.dumps(rows))
        return 0
    print(f"one observation update (odometry + 3 detections, distribution refreshed), {args.updates} updates per row")
    print(f"{'particles':>9} {'nodes':>6} {'mapper p50':>11} {'p95':>8} {'bare p50':>9} {'p95':>8} {'ratio p50':>10} {'p95':>6}")
    for r in rows:
        print(f"{r['particles']:>9} {r['nodes']:>6} {r['mapper_p50_ms']:>9.1f}ms {r['mapper_p95_ms']:>6.1f}ms "
              f"{r['bare_p50_ms']:>7.1f}ms {r['bare_p95_ms']:>6.1f}ms {r['ratio_p50']:>10.2f} {r['ratio_p95']:>6.2f}")
    return 0


CHECKPOINTS = (1000, 5000, 10_000, 20_000)


def bench_soak(args) -> int:
    """Back and forth along a corridor of `--places` objects (51 m for 200); latency (p50/p95 of the
    500 updates before each checkpoint), resident memory and the particles' distinct Tracks
    (factor graphs) at 1k, 5k, 10k, 20k observations."""
    if args.places < 1 or args.observations < 1 or args.particles < 1:
        print("langmap bench soak: --places, --observations and --particles must be positive", file=sys.stderr)
        return 2
    rng = np.random.default_rng(args.seed)
    world = corridor_world(args.places, rng)
    robot = ScriptedRobot(world, sensor_range=5.0)
    mapper = Mapper({"particles": args.particles, "keyframes": {"radius": args.keyframe_radius}}, seed=args.seed)
    length = 1.0 + args.places * 0.25
    latencies, rows = [], []
    checkpoints = sorted({c for c in CHECKPOINTS if c <= args.observations} | {args.observations})
    x, direction = 0.0, 1.0
    for i in range(1, args.observations + 1):
        if not 0.0 <= x + direction * 0.5 <= length:
            direction = -direction
        x += direction * 0.5
        obs = robot.move((x, 0.0, 0.0 if direction > 0 else math.pi))
        t = time.perf_counter()
        mapper.fold_observation(obs)
        mapper.distribution()
        latencies.append(time.perf_counter() - t)
        if i % 1000 == 0 and not args.json:
            print(f"  {i:>6} observations  p50 {percentiles(latencies[-1000:])[0]:.1f} ms  RSS {rss_mb():.0f} MB",
                  file=sys.stderr, flush=True)
        if i in checkpoints:
            p50, p95 = percentiles(latencies[-500:])
            rows.append({"observations": i, "p50_ms": p50, "p95_ms": p95, "rss_mb": rss_mb(),
                         "poses": max(p.track.poses for p in mapper.particles),
                         "tracks": len({id(p.track) for p in mapper.particles})})
    if args.json:
        print(json.dumps({"particles": args.particles, "places": args.places, "keyframe_radius": args.keyframe_radius,
                          "rows": rows}))
        return 0
    print(f"soak: {args.particles} particles, {args.places} objects, keyframe radius {args.keyframe_radius:g} m; "
          f"latency of the 500 updates before each point")
    print(f"{'observations':>12} {'p50':>9} {'p95':>9} {'RSS':>8} {'poses':>6} {'tracks':>6}")
    for r in rows:
        print(f"{r['observations']:>12} {r['p50_ms']:>7.1f}ms {r['p95_ms']:>7.1f}ms {r['rss_mb']:>6.0f}MB {r['poses']:>6} "
              f"{r['tracks']:>6}")
    return 0


def rss_mb() -> float:
    """Resident memory now (Linux /proc), in MB."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() / 2 ** 20


def run(args) -> int:
    return bench_soak(args) if args.command.endswith("soak") else bench_mapper(args)
