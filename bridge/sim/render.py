"""`langmap render`: pictures of a world, a map distribution and a run (matplotlib, Agg).

The distribution is drawn as thesis Figs 7.6/7.7 do: observed objects filled, hypothesized
ones as open markers sized by their particle's weight, visited regions filled and sampled
regions as small circles; the robot's path is coloured by SDC. `draw_world`,
`draw_distribution` and `draw_path` draw on a given Axes so other pictures (`langmap
follow --render`) reuse them.
"""

from __future__ import annotations

import json
import queue
import sys
import zlib
from pathlib import Path
from typing import Optional, Sequence

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402

from bridge import keys  # noqa: E402
from bridge.messages import CostMap, MapDistribution  # noqa: E402
from bridge.schema import WireError  # noqa: E402
from bridge.session import Peer  # noqa: E402

from . import geometry as geo  # noqa: E402
from .world import World, WorldError, load_world  # noqa: E402

COLORS = {"hydrant": "tab:red", "cone": "tab:orange", "kitchen": "tab:blue", "hallway": "gold",
          "office": "tab:green", "lab": "tab:green", "room": "lightgray", "elevator lobby": "tab:red"}
MARKERS = {"hydrant": "o", "cone": "s"}
PALETTE = plt.get_cmap("tab20").colors


def color(label: str):
    """A fixed colour per label (the thesis' figures: hydrant red, cone orange, kitchen blue...)."""
    return COLORS.get(label, PALETTE[zlib.crc32(label.encode()) % len(PALETTE)])


def marker(label: str) -> str:
    return MARKERS.get(label, "D")


def draw_world(ax, world: World, places: bool = True, labels: bool = True, truth_alpha: float = 1.0) -> None:
    """Regions (tinted), walls, places and their edges, objects, the start and the goal.

    `truth_alpha` < 1 fades the true objects, for drawing a robot's belief over them.
    """
    for region in world.regions:
        ax.add_patch(PolygonPatch(region.polygon, closed=True, facecolor=color(region.label), alpha=0.12,
                                  edgecolor="none", zorder=0))
        if labels:
            cx, cy = region.centroid
            ax.text(cx, cy, region.label, ha="center", va="center", fontsize=8, color="dimgray", zorder=1)
    if places:
        nodes = world.places.nodes
        ax.add_collection(LineCollection([(nodes[a], nodes[b]) for a, b in world.places.edges],
                                         colors="0.85", linewidths=0.5, zorder=1))
        xs, ys = zip(*nodes.values())
        ax.scatter(xs, ys, s=4, color="0.6", zorder=2)
    ax.add_collection(LineCollection([list(wall) for wall in world.walls], colors="black", linewidths=2.5,
                                     capstyle="butt", zorder=3))
    by_marker: dict[str, list] = {}  # one scatter call per marker shape: a floor has hundreds of objects
    for o in world.objects:
        if o.footprint:
            ax.add_patch(PolygonPatch(o.footprint, closed=True, facecolor=color(o.label), alpha=0.5, zorder=3))
        by_marker.setdefault(marker(o.label), []).append(o)
    for shape, objects in by_marker.items():
        ax.scatter([o.x for o in objects], [o.y for o in objects], s=60, marker=shape,
                   color=[color(o.label) for o in objects], edgecolor="black", linewidth=0.6, zorder=4,
                   alpha=truth_alpha)
    for o in world.objects if labels else ():
        ax.annotate(o.label, (o.x, o.y), xytext=(4, 4), textcoords="offset points", fontsize=7, zorder=5)
    if world.goal is not None:
        ax.scatter([world.goal.x], [world.goal.y], s=320, marker="*", facecolor="none", edgecolor="purple",
                   linewidth=1.2, zorder=5, label="goal")
    draw_robot(ax, world.robot, color="black", label="start")
    xmin, ymin, xmax, ymax = world.bounds()
    pad = 0.5
    ax.set_xlim(xmin - pad, xmax + pad)
    ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def draw_robot(ax, pose: Sequence[float], color="black", label: Optional[str] = None, size: float = 0.5) -> None:
    """A triangle pointing along the heading (the thesis' figures' robot)."""
    x, y, th = pose[0], pose[1], pose[2] if len(pose) > 2 else 0.0
    tri = [geo.from_frame((x, y, th), *p) for p in [(size, 0.0), (-size / 2, size / 2), (-size / 2, -size / 2)]]
    ax.add_patch(PolygonPatch(tri, closed=True, facecolor=color, edgecolor="black", zorder=6, label=label))


def draw_distribution(ax, dist: MapDistribution, origin: Sequence[float] = (0.0, 0.0, 0.0)) -> None:
    """The map distribution (thesis Figs 7.6/7.7): observed filled, hypothesized open, sized by weight.

    The distribution is in the mapper's `map` frame (the robot's start pose); `origin` is
    that frame's pose in the picture's frame (a world's `robot`), so the two overlay.
    """
    origin = tuple(origin)
    observed = {}  # id → (weight, node): each observed entity once, from its heaviest particle
    open_xy, open_size, open_edge = [], [], []  # hypothesized nodes: drawn in one scatter call
    for particle in dist.particles:
        for node in particle.nodes:
            if node.status == "observed":
                if node.id not in observed or particle.weight > observed[node.id][0]:
                    observed[node.id] = (particle.weight, node)
                continue
            open_xy.append(geo.from_frame(origin, *node.mean))
            open_size.append(15 + 400 * particle.weight)
            open_edge.append(color(node.label))
    if open_xy:
        ax.scatter([p[0] for p in open_xy], [p[1] for p in open_xy], s=open_size, marker="o",
                   facecolor="none", edgecolors=open_edge, linewidth=1.0, alpha=0.8, zorder=7)
    by_marker: dict[str, list] = {}  # observed objects: one scatter call per marker shape
    for _, node in observed.values():
        c = color(node.label)
        if node.kind == "region" and node.extent:
            poly = [geo.from_frame(origin, *p) for p in node.extent]
            ax.add_patch(PolygonPatch(poly, closed=True, facecolor=c, alpha=0.3, edgecolor=c, zorder=1))
        else:
            by_marker.setdefault(marker(node.label), []).append((*geo.from_frame(origin, *node.mean), c))
    for shape, points in by_marker.items():
        ax.scatter([p[0] for p in points], [p[1] for p in points], s=70, marker=shape,
                   color=[p[2] for p in points], edgecolor="black", zorder=7)
    r = dist.robot
    draw_robot(ax, (*geo.from_frame(origin, r.x, r.y), geo.wrap_angle(origin[2] + r.theta)), color="tab:cyan")


def draw_path(ax, points: Sequence[Sequence[float]], sdc_breaks: Sequence[int] = ()) -> None:
    """The robot's path, one colour per SDC; `sdc_breaks` are the point indices where an SDC starts."""
    if len(points) < 1:
        return
    cuts = sorted({0, *[int(b) for b in sdc_breaks if 0 < int(b) < len(points)], len(points) - 1})
    for k, (i, j) in enumerate(zip(cuts, cuts[1:] or [cuts[0]])):
        seg = points[i:j + 1]
        xs, ys = [p[0] for p in seg], [p[1] for p in seg]
        ax.plot(xs, ys, color=plt.get_cmap("tab10").colors[k % 10], lw=2.2, marker=".", zorder=8,
                label=f"SDC {k + 1}" if len(cuts) > 2 else "path")
    ax.scatter([points[0][0]], [points[0][1]], s=90, marker="o", facecolor="white", edgecolor="black",
               linewidth=1.5, zorder=9, label="path start")
    end = points[-1]
    draw_robot(ax, end if len(end) > 2 else (end[0], end[1], 0.0), color="tab:purple")


def picture(world: Optional[World], path: str | Path, distribution: Optional[MapDistribution] = None,
            trajectory: Optional[dict] = None, size: tuple[int, int] = (800, 800), title: Optional[str] = None) -> None:
    """Write one PNG of exactly `size` pixels."""
    dpi = 100
    fig, ax = plt.subplots(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
    try:
        if world is not None:
            draw_world(ax, world, truth_alpha=0.3 if distribution is not None else 1.0)
        if distribution is not None:
            draw_distribution(ax, distribution, origin=world.robot if world is not None else (0.0, 0.0, 0.0))
        if trajectory is not None:
            draw_path(ax, trajectory["points"], trajectory.get("sdc_breaks", ()))
        ax.set_aspect("equal")
        ax.set_title(title or (world.command or world.name if world is not None else "map distribution"), fontsize=10)
        handles, names = ax.get_legend_handles_labels()
        if handles:
            ax.legend(handles, names, loc="upper right", fontsize=7)
        fig.tight_layout()
        fig.savefig(path, dpi=dpi)
    finally:
        plt.close(fig)


def draw_costmap(ax, costmap: CostMap, vmax: Optional[float] = None) -> None:
    """A cost map as an image (blocked cells grey), its plan in black, its goal a star (Fig. 8.6)."""
    values = costmap.values().astype(float)
    shown = np.ma.masked_less(values, 0.0)
    half = costmap.cell / 2
    extent = [costmap.x0 - half, costmap.x0 + costmap.cell * costmap.nx - half,
              costmap.y0 - half, costmap.y0 + costmap.cell * costmap.ny - half]
    ax.imshow(np.where(values < 0, 1.0, np.nan), origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=2,
              zorder=0)
    image = ax.imshow(shown, origin="lower", extent=extent, cmap="magma_r", zorder=0.5,
                      vmax=vmax if vmax is not None else float(np.percentile(shown.compressed(), 98))
                      if shown.count() else None)
    plt.colorbar(image, ax=ax, fraction=0.04, pad=0.02, label="cost per metre")
    if costmap.path:
        xs, ys = zip(*costmap.path)
        ax.plot(xs, ys, "-", color="black", lw=1.8, zorder=5)
        ax.plot(xs[0], ys[0], "+", color="deeppink", ms=14, mew=3, zorder=6)
    if costmap.goal:
        ax.plot(*costmap.goal, "*", color="gold", mec="black", ms=16, zorder=6)


def costmap_picture(world: Optional[World], costmaps: Sequence[CostMap], path: str | Path,
                    titles: Sequence[str] = (), trajectory: Optional[Sequence[Sequence[float]]] = None,
                    size: tuple[int, int] = (1200, 600)) -> None:
    """One panel per cost map, over the world's walls and objects; the travelled path in blue."""
    n = max(1, len(costmaps))
    fig, axes = plt.subplots(1, n, figsize=(size[0] / 100, size[1] / 100), dpi=100, squeeze=False)
    for k, (ax, cm) in enumerate(zip(axes[0], costmaps)):
        draw_costmap(ax, cm)
        if world is not None:
            for w in world.walls:
                xs, ys = zip(*w)
                ax.plot(xs, ys, color="red", lw=1.2, zorder=3)
            for o in world.objects:
                ax.plot(o.x, o.y, marker(o.label), color=color(o.label), mec="black", ms=7, zorder=4)
        if trajectory:
            xs, ys = zip(*[(p[0], p[1]) for p in trajectory])
            ax.plot(xs, ys, "-", color="tab:blue", lw=2.5, alpha=0.8, zorder=4.5)
        ax.set_aspect("equal")
        ax.set_title(titles[k] if k < len(titles) else " + ".join(cm.terms), fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def read_trajectory(path: str | Path) -> dict:
    """`{"points": [[x, y, theta?], ...], "sdc_breaks": [i, ...]}` or a bare list of points."""
    data = json.loads(Path(path).read_text(encoding="utf-8"))
    if isinstance(data, list):
        data = {"points": data}
    points = data.get("points") if isinstance(data, dict) else None
    if not isinstance(points, list) or not all(isinstance(p, list) and len(p) in (2, 3) for p in points):
        raise ValueError(f"{path}: a trajectory is {{\"points\": [[x, y(, theta)], ...], \"sdc_breaks\": [...]}}")
    return data


def configure(parser, command: str) -> None:
    parser.add_argument("--world", default=None, help="world file to draw (walls, regions, objects, places)")
    parser.add_argument("-o", "--out", required=True, help="PNG to write")
    parser.add_argument("--distribution", default=None, metavar="FILE.json",
                        help="a MapDistribution JSON (langmap.map/1) to overlay")
    parser.add_argument("--live", action="store_true",
                        help="take the distribution from the robot's map stream instead of a file")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for --live (default %(default)s)")
    parser.add_argument("--trajectory", default=None, metavar="FILE.json",
                        help='the robot\'s path: {"points": [[x, y, theta], ...], "sdc_breaks": [...]}')
    parser.add_argument("--corpus", default=None, metavar="FILE.yaml",
                        help="draw a corpus direction's demonstration (its world, its path by SDC)")
    parser.add_argument("--direction", default=None, metavar="ID", help="which direction of --corpus (default: the first)")
    parser.add_argument("--costmap", action="append", default=None, metavar="FILE.json",
                        help="a langmap.costmap/1 message (as put on policy/costmap) to draw, one panel each "
                             "(repeatable; with --world, its walls and objects on top)")
    parser.add_argument("--size", default="800x800", help="picture size in pixels, WxH (default %(default)s)")
    parser.add_argument("--title", default=None)


def read_demonstration(corpus_path: str | Path, ident: Optional[str]) -> tuple[World, dict, str]:
    """A corpus direction (docs/contracts.md) as (world, trajectory by SDC, text)."""
    import yaml

    corpus_path = Path(corpus_path)
    data = yaml.safe_load(corpus_path.read_text(encoding="utf-8"))
    if not isinstance(data, dict) or "world" not in data or not isinstance(data.get("directions"), list):
        raise ValueError(f"{corpus_path}: a corpus needs `world` and a `directions` list")
    world = load_world(corpus_path.parent / data["world"])
    directions = data["directions"]
    match = [d for d in directions if ident is None or str(d.get("id")) == ident]
    if not match:
        raise ValueError(f"{corpus_path}: no direction {ident!r} (there are {len(directions)})")
    d = match[0]
    unknown = [p for p in d.get("path", []) if p not in world.places.nodes]
    if unknown or not d.get("path"):
        raise ValueError(f"{corpus_path}: direction {d.get('id')!r}: path has unknown places {unknown[:3]}")
    points = [list(world.places.nodes[p]) for p in d["path"]]
    breaks = [seg[0] for seg in d.get("segments") or []]
    return world, {"points": points, "sdc_breaks": breaks}, str(d.get("text", ""))


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise ValueError(f"--size {text!r} must look like 800x600") from None
    if not (100 <= w <= 8000 and 100 <= h <= 8000):
        raise ValueError(f"--size {text!r}: each side must be 100-8000 pixels")
    return w, h


def _live_distribution(args) -> MapDistribution:
    """The next distribution on the robot's map stream (docs/contracts.md `map/distribution`)."""
    with Peer.from_args("render", args, token=False) as peer:
        inbox = peer.subscribe(keys.map_distribution(args.robot), None, inbox=queue.Queue())
        try:
            _, payload = inbox.get(timeout=args.timeout)
        except queue.Empty:
            raise ValueError(f"no map distribution on {keys.map_distribution(args.robot)} "
                             f"within {args.timeout:g} s (is the mapper running? try --connect)") from None
    return MapDistribution.from_json(payload)


def run(args) -> int:
    try:
        size = _size(args.size)
        world = load_world(args.world) if args.world else None
        title = args.title
        trajectory = read_trajectory(args.trajectory) if args.trajectory else None
        if args.corpus:
            world, trajectory, text = read_demonstration(args.corpus, args.direction)
            title = title or text
        costmaps = [CostMap.from_json(Path(f).read_bytes()) for f in args.costmap or ()]
        dist = None
        if args.distribution:
            dist = MapDistribution.from_json(Path(args.distribution).read_bytes())
        elif args.live:
            dist = _live_distribution(args)
    except (WorldError, WireError, ValueError, OSError) as exc:
        print(f"langmap render: {exc}", file=sys.stderr)
        return 2
    if costmaps:
        costmap_picture(world, costmaps, args.out, [title] * len(costmaps) if title else (), size=size)
        print(f"wrote {args.out} ({size[0]}x{size[1]}): {len(costmaps)} cost map(s)")
        return 0
    if world is None and dist is None:
        print("langmap render: give --world, --corpus, --distribution, --costmap or --live", file=sys.stderr)
        return 2
    picture(world, args.out, dist, trajectory, size, title)
    print(f"wrote {args.out} ({size[0]}x{size[1]})")
    return 0
