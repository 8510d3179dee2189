"""Fig 7.6's layout for a detector that errs: one run with a missed look and a false detection.

The thesis' Fig 7.6 shows the hydrant hypotheses of "go to the hydrant behind the cone" move
from one cone to the other as the robot looks and sees nothing. Here the detector also misses
and invents: the picture follows one seeded run whose camera, at some decision, missed the
hydrant in plain view and, at another, reported an object where there is none, with the
mapper expecting those faults (mapper/observe.py). Each panel shows the hypotheses (open,
sized by particle weight) and the observed objects shaded by the share of the weight that
holds them, so the hypothesis that survives the miss and the false object that fades can be
read off, with the shares printed in the titles.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from bridge.sim import geometry as geo  # noqa: E402
from bridge.sim import sensing  # noqa: E402
from bridge.sim.config import load_config as sim_config  # noqa: E402
from bridge.sim.detector import characterization, with_faults  # noqa: E402
from bridge.sim.render import color, draw_robot, draw_world  # noqa: E402
from bridge.sim.worlds import hydrant_cone  # noqa: E402
from bridge.sim.worlds.hydrant_cone import COMMANDS  # noqa: E402

from ..decision import Policy  # noqa: E402
from ..runs.episode import run_episode  # noqa: E402
from ..runs.record import reached, score_against  # noqa: E402

FAULTS = {"miss_rate": 0.3, "false_rate": 0.2}   # high enough that a short run shows both faults
NEAR_M = 1.0                                      # a node this close to a spot is "at" it
SEEDS = 40                                        # runs tried for one that shows both faults


@dataclass
class Look:
    """One decision: the distribution, the true pose, what the camera missed and invented there."""

    distribution: object
    pose: tuple
    missed: list = field(default_factory=list)      # (x, y) of visible objects not reported
    invented: list = field(default_factory=list)    # (label, x, y) of reports far from every object


def _looks(world, seed: int, model):
    """Run one episode, recording each decision's Look; returns (looks, episode)."""
    looks: list[Look] = []
    min_range = sim_config()["sensor"]["min_range"]

    def observer(decision, distribution, k, robot):
        pose = robot.pose
        seen = robot.latest.detections if robot.latest else []
        reported = [(d.label, *geo.from_frame(pose, d.x, d.y)) for d in seen]
        look = Look(distribution, pose)
        for o in sensing.visible_objects(world, pose):
            if math.hypot(o.x - pose[0], o.y - pose[1]) >= min_range and \
                    not any(math.hypot(o.x - x, o.y - y) < NEAR_M for _, x, y in reported):
                look.missed.append((o.x, o.y))
        look.invented = [r for r in reported if all(math.hypot(o.x - r[1], o.y - r[2]) >= NEAR_M
                                                     for o in world.objects)]
        looks.append(look)
        return None

    episode = run_episode(world, COMMANDS["behind"], Policy(model),
                          {"detector": characterization(world, sim_config())}, seed=seed, observer=observer)
    return looks, score_against(episode, world)


def share_near(distribution, origin, spot, label=None, status=None) -> float:
    """The weight of the particles holding a node (of `label`, `status`) within NEAR_M of `spot`."""
    total = 0.0
    for particle in distribution.particles:
        for node in particle.nodes:
            x, y = geo.from_frame(origin, *node.mean)
            if (label is None or node.label == label) and (status is None or node.status == status) \
                    and math.hypot(x - spot[0], y - spot[1]) < NEAR_M:
                total += particle.weight
                break
    return total


def _panel(ax, world, look: Look, title: str) -> None:
    draw_world(ax, world, places=False, labels=False, truth_alpha=0.25)
    origin = world.robot
    shares: dict[str, list] = {}
    for particle in look.distribution.particles:
        for node in particle.nodes:
            x, y = geo.from_frame(origin, *node.mean)
            if node.status == "hypothesized":
                ax.scatter([x], [y], s=15 + 400 * particle.weight, marker="o", facecolor="none",
                           edgecolor=color(node.label), linewidth=1.0, alpha=0.8, zorder=7)
            else:
                entry = shares.setdefault(node.id, [0.0, node.label, x, y])
                entry[0] += particle.weight
    for weight, label, x, y in shares.values():
        ax.scatter([x], [y], s=80, marker="s" if label == "cone" else "o", color=color(label),
                   alpha=max(0.08, min(1.0, weight)), edgecolor="black", zorder=8)
    for x, y in look.missed:
        ax.scatter([x], [y], s=260, marker="x", color="red", zorder=9)
    for _, x, y in look.invented:
        ax.scatter([x], [y], s=260, marker="+", color="purple", zorder=9)
    draw_robot(ax, look.pose, color="tab:cyan")
    ax.set_title(title, fontsize=8)
    ax.set_aspect("equal")


def draw(path: str, seed: int = 0, model=None) -> str:
    """Find a run (world 1H2C "behind", 3 m) whose camera missed the hydrant in view at one decision
    and invented an object at another, draw four decisions of it, and say what it shows."""
    for k in range(seed, seed + SEEDS):
        world = with_faults(hydrant_cone.generate("1H2C", seed=k % 10, sensor_range=3.0, relation="behind"), FAULTS)
        hydrant = next(o for o in world.objects if o.label == "hydrant")
        looks, episode = _looks(world, k, model)
        at_hydrant = [share_near(lk.distribution, world.robot, (hydrant.x, hydrant.y), "hydrant") for lk in looks]
        miss = next((i for i, lk in enumerate(looks) if i and (hydrant.x, hydrant.y) in lk.missed
                     and at_hydrant[i - 1] >= 0.1), None)   # missed where the map expected it
        false = next((i for i, lk in enumerate(looks) if lk.invented), None)
        if miss is not None and false is not None and reached(episode):
            break
    else:
        raise RuntimeError(f"no run among seeds {seed}..{seed + SEEDS - 1} shows both a miss and a false detection")
    origin, spot = world.robot, looks[false].invented[0]
    later = min(len(looks) - 1, false + 2)
    hyp = at_hydrant[miss - 1: miss + 1]
    fade = [share_near(looks[i].distribution, origin, spot[1:], spot[0], "observed") for i in (false, later)]
    panels = [(miss, f"decision {miss}: the hydrant in view is missed (x);\n"
                     f"a hydrant there in {hyp[0]:.0%} of the weight before, {hyp[1]:.0%} after"),
              (false, f"decision {false}: a false {spot[0]} (+);\n{fade[0]:.0%} of the weight holds it"),
              (later, f"decision {later}: looked again;\nthe false {spot[0]} is held by {fade[1]:.0%}"),
              (len(looks) - 1, f"decision {len(looks) - 1}: the last; "
                               f"{'reached' if reached(episode) else 'missed'} the hydrant")]
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.4))
    for ax, (i, title) in zip(axes, sorted(panels, key=lambda panel: panel[0])):
        _panel(ax, world, looks[i], title)
    fig.suptitle(f'"{COMMANDS["behind"]}", {world.name}, run seed {k}: camera missing {FAULTS["miss_rate"]:.0%} '
                 f'and inventing {FAULTS["false_rate"]:g} objects per look; the mapper expects it', fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return (f"run seed {k}: the hydrant missed at decision {miss} had {hyp[0]:.0%} of the weight, {hyp[1]:.0%} "
            f"after; the false "
            f"{spot[0]} at decision {false} held {fade[0]:.0%}, {fade[1]:.0%} two decisions later")
