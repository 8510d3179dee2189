"""`langmap bench ch8`: Table 8.1's commands in held-out towns, with and without their constraints.

For every town (seeds 0..N-1; `train-costmaps` learns on seeds from 100) and every command
shape of Table 8.1 in both modes, three runs of `policy.runs.episode.run_episode` (the language,
mapper, simulator and the policy peer's decision code): ours (the command as the language
package reads it, the town unknown, the learned cost maps), the same clause with its
constraints and mode ignored (the same planner, only the `base` term), and ours with the known map. Each run is scored on the true world:
success (stopped within `SUCCESS_RADIUS_M` of the goal, of a building's walls or a car's
footprint), the constraint (the fraction of the travelled path alongside the landmark that is on
the commanded side; satisfied at `SIDE_SATISFIED`), the path's mean exposure to the plaza
(policy/costmaps/expert.py), distance and replans. Covert runs are compared with the quick run of
the same shape in the same town, and so are the demonstrator's own paths over the true costs of
the whole town, and the least exposed path to each goal (exposure priced far above length): what
a covert path could gain there at best. The thesis' robot: 35 of 46 runs successful (76%), Table 8.2.
"""

from __future__ import annotations

import dataclasses
import json
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Optional

import numpy as np
from matplotlib.path import Path as MplPath

from bridge.sim import geometry as geo
from bridge.sim.worlds import town

import language

from ..costmaps import expert
from ..costmaps.clauses import ConstrainedClauses
from ..costmaps.features import settings
from ..costmaps.goals import goal_cells
from ..costmaps.model import DEFAULT_MODEL, CostModel
from ..costmaps.pictures import figure_8_6, figure_8_7
from ..costmaps.planner import shortest_path
from ..decision import Policy
from ..runs.episode import run_episode
from ..runs.record import SUCCESS_RADIUS_M, Run

SIDE_SATISFIED = 0.95        # a run obeys "left of X" when this much of its path alongside X is on X's left
SAMPLE_M = 0.25              # the travelled path is scored at this spacing
CONDITIONS = ("ours", "ignored", "known")
DEMONSTRATED = "demonstrated"   # the demonstrator's path over the true costs: how much covertly can gain
LEAST_EXPOSED = "least exposed"  # a path over the true costs with exposure weighted far above length
LEAST_EXPOSED_WEIGHT = 10.0      # × the demonstrator's covert price of exposure (expert.EXPOSED)
THESIS = {"runs": 46, "successful": 35, "distance": (21.0, 14.3)}   # thesis Table 8.2 (real robot)


def densify(poses) -> np.ndarray:
    pts = np.asarray([p[:2] for p in poses], dtype=float)
    out = [pts[:1]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, int(np.ceil(np.hypot(*(b - a)) / SAMPLE_M)))
        out.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.vstack(out)


def outline(world, obj) -> list:
    """What the robot can come up to of an object with a body: a building's walls (its footprint
    lies `town.FOOTPRINT_INSET` inside them), a car's footprint."""
    for wall in world.walls[1:]:
        if MplPath(wall).contains_path(MplPath(obj.footprint)):
            return wall
    return obj.footprint


def goal_distance(world, task: dict, goal: tuple, end) -> float:
    """Metres from where the run stopped to its goal: to the outline of an object with a body
    (reaching a building is coming up to its walls), else to the goal point."""
    if "object" in task["goal"]:
        o = world.object(task["goal"]["object"])
        if o.footprint:
            shape = outline(world, o)
            if MplPath(shape).contains_point(end):
                return 0.0
            return float(geo.point_segment_distance(tuple(end), geo.polygon_edges(shape)).min())
    return float(np.hypot(end[0] - goal[0], end[1] - goal[1]))


def side_fraction(world, task: dict, path: np.ndarray, goal: tuple) -> Optional[float]:
    """The fraction of the path alongside each constraint landmark that is on its commanded side
    (the lowest over the constraints); None when the clause has none or never passes its landmark."""
    fractions = []
    start = path[0]
    route = np.subtract(goal, start)
    d = route / max(float(np.hypot(*route)), 1e-9)
    for c in task["constraints"]:
        o = world.object(c["landmark"])
        rel = path - [o.x, o.y]
        lateral = d[0] * rel[:, 1] - d[1] * rel[:, 0]
        alongside = np.abs(rel @ d) <= expert.extent_along(world, o.id, d) + expert.SIDE_MARGIN_M
        if alongside.any():
            right_side = lateral[alongside] > 0 if c["relation"] == "left of" else lateral[alongside] < 0
            fractions.append(float(right_side.mean()))
    return min(fractions) if fractions else None


def exposure(truth: expert.Truth, path: np.ndarray) -> float:
    rc = truth.scene.grid.index(path)
    return float(truth.exposure[rc[:, 0], rc[:, 1]].mean())


def poses(run: Run) -> list:
    """The true poses of a run: its start, then after every decision."""
    return [run.start_pose] + [s.pose for s in run.steps]


def follow(world, task: dict, condition: str, model_path: str, policy: Policy, seed: int,
           max_steps: int) -> tuple[Run, ConstrainedClauses]:
    """One task under one condition through the episode loop; the clauses keep its planning state."""
    parse = language.read(task["text"], f"ch8-{world.name}-{task['id']}-{condition}")
    if condition == "ignored":
        parse = dataclasses.replace(parse, sdcs=[dataclasses.replace(s, constraints=[], mode=None)
                                                 for s in parse.sdcs])
    clauses = ConstrainedClauses(model_path, every_clause=condition == "ignored")
    run = run_episode(world, task["text"], policy, seed=seed, known_map=condition == "known", max_steps=max_steps,
                      parse=parse, clauses=clauses)
    return run, clauses


def least_exposed_path(truth: expert.Truth, task: dict, start) -> list[int]:
    """The path of a task's command over its true costs without a mode, plus exposure at
    `LEAST_EXPOSED_WEIGHT` times the covert price: near the least exposure any path to the goal
    can have in this town, whatever its length. How much covertly could gain here at best."""
    goal = expert.goal_point(truth, task, start)
    g = truth.scene.grid
    cost = expert.true_cost(truth, dict(task, mode=None), start, goal) + \
        LEAST_EXPOSED_WEIGHT * expert.EXPOSED * truth.exposure
    return shortest_path(cost, truth.scene.blocked, g.cell, int(g.flat(start)),
                         goal_cells(truth.scene, goal, settings("planner")["goal_radius"]))


def town_runs(args) -> list[dict]:
    """Every task of one town under every condition, scored."""
    seed, model_path, max_steps = args
    world = town.generate(seed=seed)
    truth = expert.truth(world)
    policy = Policy()
    start = tuple(world.robot[:2])
    rows = [{"town": seed, "task": d.task["id"], "shape": d.task["shape"], "mode": d.task["mode"],
             "condition": DEMONSTRATED, "exposure": round(exposure(truth, truth.scene.grid.point(d.path)), 4)}
            for d in expert.demonstrations(world, truth)]
    rows += [{"town": seed, "task": task["id"], "shape": task["shape"], "mode": task["mode"],
              "condition": LEAST_EXPOSED,
              "exposure": round(exposure(truth, truth.scene.grid.point(least_exposed_path(truth, task, start))), 4)}
             for task in world.raw["tasks"] if task["mode"] == "covertly"]
    for task in world.raw["tasks"]:
        goal = expert.goal_point(truth, task, start)
        for condition in CONDITIONS:
            started = time.monotonic()
            run, clauses = follow(world, task, condition, model_path, policy, seed, max_steps)
            states = [clauses.state(run.command_id, k) for k in range(len(run.parse.sdcs))]
            path = densify(poses(run))
            miss = goal_distance(world, task, goal, run.end_pose[:2])
            rows.append({"town": seed, "task": task["id"], "shape": task["shape"], "mode": task["mode"],
                         "condition": condition, "success": run.end_event == "arrived" and miss <= SUCCESS_RADIUS_M,
                         "end": run.end_event, "miss": round(miss, 2), "side": side_fraction(world, task, path, goal),
                         "exposure": round(exposure(truth, path), 4), "distance": round(run.distance, 2),
                         "replans": sum(s.replans for s in states if s), "decisions": run.decisions,
                         "seconds": round(time.monotonic() - started, 2)})
    return rows


def summary(rows: list[dict]) -> dict:
    """Per condition, shape and mode: success, constraint satisfied, distance, replans; covert/quick exposure."""
    out = {}
    for condition in CONDITIONS:
        mine = [r for r in rows if r["condition"] == condition]
        groups = {}
        for r in mine:
            groups.setdefault((r["shape"], r["mode"]), []).append(r)
        table = {}
        for (shape, mode), rs in sorted(groups.items()):
            sides = [r["side"] for r in rs if r["side"] is not None]
            table[f"{shape}/{mode}"] = {
                "runs": len(rs), "success": sum(r["success"] for r in rs) / len(rs),
                "constraint": (sum(s >= SIDE_SATISFIED for s in sides) / len(sides)) if sides else None,
                "distance": statistics.mean(r["distance"] for r in rs),
                "replans": statistics.mean(r["replans"] for r in rs)}
        ratios = covert_ratios(mine)
        sides = [r["side"] for r in mine if r["side"] is not None]
        out[condition] = {
            "rows": table, "runs": len(mine), "success": sum(r["success"] for r in mine) / max(len(mine), 1),
            "constraint": (sum(s >= SIDE_SATISFIED for s in sides) / len(sides)) if sides else None,
            "covert_exposure_ratio": statistics.median(ratios) if ratios else None,
            "covert_at_most_half": (sum(x <= 0.5 for x in ratios) / len(ratios)) if ratios else None}
    demonstrated = [r for r in rows if r["condition"] == DEMONSTRATED]
    least = [r for r in rows if r["condition"] == LEAST_EXPOSED]
    for name, covert in ((DEMONSTRATED, demonstrated), (LEAST_EXPOSED, least)):
        ratios = covert_ratios([r for r in demonstrated if r["mode"] == "quickly"] +
                               [r for r in covert if r["mode"] == "covertly"])
        out[name] = {"covert_exposure_ratio": statistics.median(ratios) if ratios else None}
    return out


def covert_ratios(rows: list[dict]) -> list[float]:
    """Per town and shape, the covert run's exposure over the quick run's."""
    quick = {(r["town"], r["shape"]): r["exposure"] for r in rows if r["mode"] == "quickly"}
    return [r["exposure"] / quick[(r["town"], r["shape"])] for r in rows
            if r["mode"] == "covertly" and quick.get((r["town"], r["shape"]))]


def pictures(prefix: str, model_path: str, max_steps: int) -> None:
    """Fig. 8.6 and Fig. 8.7 for town 0."""
    world = town.generate(seed=0)
    figure_8_6(world, CostModel.load(model_path), f"{prefix}_fig8_6.png")
    task = next(t for t in world.raw["tasks"] if t["shape"] == "left-building-barrel-behind")
    run, clauses = follow(world, task, "ours", model_path, Policy(), 0, max_steps)
    figure_8_7(world, clauses.state(run.command_id, 0).frames, poses(run), task["text"], f"{prefix}_fig8_7.png")
    print(f"wrote {prefix}_fig8_6.png and {prefix}_fig8_7.png", file=sys.stderr, flush=True)


def configure(parser, command: str) -> None:
    parser.add_argument("--towns", type=int, default=2, help="held-out towns, seeds 0..N-1 (default %(default)s: about 15 min "
                        "with 2 jobs on this 2-core machine)")
    parser.add_argument("--model", default=str(DEFAULT_MODEL), help="cost-map model (default the shipped one)")
    parser.add_argument("--max-steps", type=int, default=30, help="decisions per run before giving up")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes, one town each (default %(default)s)")
    parser.add_argument("--json", action="store_true", help="print the summary and every run as JSON")
    parser.add_argument("--pictures", default="ch8", metavar="PREFIX",
                        help="write PREFIX_fig8_6.png (learned cost maps of town 0) and PREFIX_fig8_7.png (its "
                             "'left of' run with replans); '' skips them (default %(default)s)")


def _pct(x: Optional[float]) -> str:
    return "  -  " if x is None else f"{100 * x:5.1f}%"


def run(args) -> int:
    if args.towns < 1 or args.jobs < 1:
        print("langmap bench ch8: --towns and --jobs must be at least 1", file=sys.stderr)
        return 2
    CostModel.load(args.model)        # refuse a bad model before starting workers
    started = time.monotonic()
    work = [(s, args.model, args.max_steps) for s in range(args.towns)]
    rows = []
    with ProcessPoolExecutor(args.jobs) as pool:
        for town_rows in pool.map(town_runs, work):
            rows += town_rows
            runs = [r for r in town_rows if r["condition"] in CONDITIONS]
            if not args.json:
                print(f"town {runs[0]['town']}: {sum(r['success'] for r in runs)}/{len(runs)} "
                      f"runs successful ({time.monotonic() - started:.0f} s)", flush=True)
    result = summary(rows)
    if args.pictures:
        pictures(args.pictures, args.model, args.max_steps)
    wall = time.monotonic() - started
    if args.json:
        print(json.dumps({"summary": result, "runs": rows, "wall_seconds": round(wall, 1)}, indent=1))
        return 0
    for condition in CONDITIONS:
        s = result[condition]
        ratio = s["covert_exposure_ratio"]
        print(f"\n{condition}: {s['runs']} runs, success {_pct(s['success'])}, constraint satisfied "
              f"{_pct(s['constraint'])}, covert/quick exposure (median) {'-' if ratio is None else f'{ratio:.2f}'}, "
              f"covert runs at most half the quick exposure {_pct(s['covert_at_most_half'])}")
        print(f"  {'shape/mode':<40} {'runs':>4} {'success':>8} {'constr.':>8} {'dist m':>7} {'replans':>7}")
        for name, r in s["rows"].items():
            print(f"  {name:<40} {r['runs']:>4} {_pct(r['success']):>8} {_pct(r['constraint']):>8} "
                  f"{r['distance']:>7.1f} {r['replans']:>7.1f}")
    ratio, least = (result[k]["covert_exposure_ratio"] for k in (DEMONSTRATED, LEAST_EXPOSED))
    print(f"\ndemonstrator over the true costs of the whole town: covert/quick exposure (median) "
          f"{'-' if ratio is None else f'{ratio:.2f}'}; with exposure priced {LEAST_EXPOSED_WEIGHT:g}x higher "
          f"(the least exposed path to each goal) {'-' if least is None else f'{least:.2f}'}")
    print(f"thesis Table 8.2 (real robot): {THESIS['successful']}/{THESIS['runs']} successful "
          f"({100 * THESIS['successful'] / THESIS['runs']:.0f}%), {THESIS['distance'][0]} ± {THESIS['distance'][1]} m per run")
    print(f"wall time {wall:.0f} s")
    return 0
