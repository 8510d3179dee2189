"""The picture of one run: the map distribution at chosen steps with the path so far, coloured by SDC."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from bridge.sim.render import draw_distribution, draw_path, draw_world  # noqa: E402

from .record import Run, reached  # noqa: E402


def path_by_sdc(run: Run, world) -> tuple[list[tuple[float, float]], list[int]]:
    """The places the robot passed, in the world frame, and the indices where each SDC began.

    Read from the actions' place paths (the robot moves place to place, and a path starts
    at the robot's place), so it works for any run whose world is known, in process or
    over the wire.
    """
    nodes = world.places.nodes
    points: list[tuple[float, float]] = []
    breaks, sdc = [], 0
    for step in run.steps:
        if step.action.sdc_index != sdc and points:
            breaks.append(len(points) - 1)
        sdc = step.action.sdc_index
        points += [tuple(nodes[p]) for p in step.action.path if p in nodes and (not points or tuple(nodes[p]) != points[-1])]
    if not points:
        points = [tuple(run.start_pose[:2]) if run.start_pose else tuple(world.robot[:2])]
    return points, breaks


def path_length(points) -> float:
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(points, points[1:]))


def chosen_steps(run: Run, panels: int = 3) -> list[int]:
    """Which steps to picture (thesis Figs 7.6/7.7: the start, the middle, the end)."""
    have = [i for i, s in enumerate(run.steps) if s.distribution is not None]
    if len(have) <= panels:
        return have
    return sorted({have[round(k * (len(have) - 1) / (panels - 1))] for k in range(panels)})


def draw_run(world, run: Run, path: str, panels: int = 3) -> None:
    """One PNG: the map distribution at chosen steps with the path so far, coloured by SDC."""
    points, breaks = path_by_sdc(run, world)
    chosen = chosen_steps(run, panels) or [None]
    fig, axes = plt.subplots(1, len(chosen), figsize=(max(6.0, 4.6 * len(chosen)), 5.3), squeeze=False)
    for ax, index in zip(axes[0], chosen):
        draw_world(ax, world, places=False, truth_alpha=0.3)
        if index is None:
            draw_path(ax, points, breaks)
            ax.set_title("path")
            continue
        step = run.steps[index]
        draw_distribution(ax, step.distribution, origin=run.map_origin or world.robot)
        upto = _points_before(run, index, world)
        draw_path(ax, points[:upto], [b for b in breaks if b < upto])
        ax.set_title(f"step {index + 1} of {run.decisions}: {step.action.kind}", fontsize=9)
    handles, names = axes[0][-1].get_legend_handles_labels()
    if handles:  # below the panels, where it hides nothing
        fig.legend(handles, names, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    verdict = {True: "reached", False: "not reached", None: "no goal"}[reached(run)]
    fig.suptitle(f'"{run.text}": {verdict}, {run.distance or 0:.1f} m, {run.decisions} decisions', fontsize=10)
    fig.tight_layout(rect=(0, 0.1, 1, 0.95))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _points_before(run: Run, index: int, world) -> int:
    """How many path points the robot had reached when it made decision `index` (+1: the start)."""
    before = Run(text=run.text, command_id=run.command_id, start_pose=run.start_pose, steps=run.steps[:index])
    return len(path_by_sdc(before, world)[0])
