"""Pictures of Chapter 8: learned cost maps per term (Fig. 8.6) and a run with its replans (Fig. 8.7).

Cost maps are drawn from `CostMap` messages by bridge/sim/render.py, the same drawing
`langmap render --costmap` applies to one recorded from `policy/costmap`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from bridge.messages import CostMap
from bridge.sim.render import costmap_picture
from bridge.sim.world import World

from . import expert
from .features import cell_features, settings
from .goals import goal_cells
from .model import BASE, CostModel
from .planner import shortest_path

FIGURE_TERMS = ("constraint:left of", "mode:covertly")   # the two cost maps of thesis Fig. 8.6


def term_costmaps(world: World, model: CostModel) -> tuple[list[CostMap], list[str]]:
    """On the true town: per term of `FIGURE_TERMS`, its learned cost map (base + that term) and
    the minimum-cost path under it, for the first task that uses the term."""
    t = expert.truth(world)
    g = t.scene.grid
    start = tuple(world.robot[:2])
    maps, titles = [], []
    for term in FIGURE_TERMS:
        task = next((k for k in world.raw["tasks"]
                     if term in [name for name, _ in expert.term_landmarks(k, world)]), None)
        if task is None or model.weight(term) is None:
            continue
        goal = expert.goal_point(t, task, start)
        landmark = dict(expert.term_landmarks(task, world))[term]
        phi = cell_features(t.scene, start, goal, landmark)
        cost = np.maximum(phi @ model.weights[BASE] + phi @ model.weights[term], settings("planner")["min_cost"])
        goals = goal_cells(t.scene, goal, settings("planner")["goal_radius"])
        path = shortest_path(cost, t.scene.blocked, g.cell, int(g.flat(start)), goals)
        maps.append(CostMap.of_grid(None, 0, [BASE, term], g.x0, g.y0, g.cell, np.where(t.scene.blocked, -1.0, cost),
                                    [tuple(q) for q in g.point(path)], goal))
        titles.append(f"learned cost: {term.split(':', 1)[1]!r} ({task['text'][:40]}...)")
    return maps, titles


def figure_8_6(world: World, model: CostModel, out: str | Path) -> None:
    maps, titles = term_costmaps(world, model)
    costmap_picture(world, maps, out, titles)


def figure_8_7(world: World, frames: list[CostMap], poses, text: str, out: str | Path, panels: int = 3) -> None:
    """A clause's cost maps (`ClauseState.frames`) at its first decision, its replans and its last,
    with the true poses travelled (map frame: the world is drawn shifted to the robot's start)."""
    picks = sorted({0, *np.linspace(0, len(frames) - 1, panels).round().astype(int).tolist()})[:panels]
    x0, y0 = world.robot[0], world.robot[1]
    trail = [(p[0] - x0, p[1] - y0) for p in poses]
    costmap_picture(None, [frames[i] for i in picks], out,
                    [f"decision {i + 1} of {len(frames)}: {text[:50]}" for i in picks], trail)
