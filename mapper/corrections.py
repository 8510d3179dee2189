"""A correction folded into the map distribution: negative information on the goal (thesis §9.3).

"Not that one" said while the robot heads for an instance of label L says, in every particle,
that the instance nearest the place the robot heads to is not what the command means. The
goal is grounded again by the same Dirichlet (CRP) prior as the command's (Eq. 5.11), the
rejected instances no option: a particle whose only L was the rejected one now needs a new L
(prior α, placed anywhere around the robot in unobserved space) and loses weight by
Σ options / Σ priors (Eq. 5.13).
Each particle records the outcome as edges (goal, rejected, OTHER_THAN), which the policy
reads as "do not ground the clause's landmark there"; what the command's relations had said
of a rejected instance ("behind the cone") no longer holds of it and is dropped.

The correction is about a place in the world: an instance the robot observes only afterwards
within `corrections.radius` of that place (a detection that a hypothesis took, or a new one)
is rejected too, as the observation is folded (`keep_rejecting`).

The new goal is placed on the speaker's side of every wall seen so far (`ThisSide`), and placed
again when a wall seen later stands between it and where the correction was said: from behind
a wall the robot cannot see it, and in a closed room never would, so such a hypothesis kept its
mass for the rest of the run and the policy spent its decisions driving at the wall.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Optional

import numpy as np

from bridge.messages import OTHER_THAN, Entity, Reject

from .footprint import ObservedSpace
from .grounding import Context, ground_entity, place, speaker_of
from .particles import HYPOTHESIZED, Particle
from .relations import RelationModel

OBSERVED_RELATION = "connected"    # an edge the robot's own traversal made (mapper/filter.py), never language


def fold_reject(particles: list[Particle], reject: Reject, at: tuple[float, float], ctx: Context) -> list[Particle]:
    """Every particle after the correction `reject`, whose place lies at `at` (map frame)."""
    out = []
    for p in particles:
        q = p.copy()
        q.log_weight += reject_in(q, reject.label, np.asarray(at, dtype=float), ctx)
        out.append(q)
    return out


@dataclass(frozen=True)
class ThisSide:
    """Space a correction's new goal is not placed in: what the robot has observed, and what a
    wall seen so far hides from `origin` (where the correction was said)."""

    space: ObservedSpace
    origin: tuple[float, float]

    def unseen(self, points: np.ndarray, model, include_regions: bool = False) -> np.ndarray:
        return self.space.unseen(points, model, include_regions) * ~self.space.behind_walls(self.origin, points)


def around(ctx: Context, speaker: tuple) -> Context:
    """The grounding context with a new goal placed anywhere around the robot (mapper.yaml
    `corrections.placement`) instead of ahead of it, on its side of the walls seen (`ThisSide`)."""
    models = {kind: RelationModel(f"rejected {kind}", "view", np.asarray(spec["mean"], dtype=float),
                                  np.asarray(spec["cov"], dtype=float))
              for kind, spec in ctx.config["corrections"]["placement"].items()}
    return dataclasses.replace(ctx, unanchored=models, space=ThisSide(ctx.space, tuple(speaker[:2])))


def rejected_of(particle: Particle) -> set[str]:
    """The nodes earlier corrections rejected in this particle."""
    return {ground for _, ground, relation in particle.edges if relation == OTHER_THAN}


def nearest_instance(particle: Particle, label: str, at: np.ndarray, ctx: Context) -> Optional[str]:
    """The instance of `label` nearest `at` and within `corrections.radius` of it: what the robot
    heads to in this particle (the policy grounds a landmark at the instance nearest the path end,
    policy/features.py), or None."""
    instances = particle.of_label(label)
    if not instances:
        return None
    distances = [float(np.hypot(*(particle.marginal(n.id, ctx.sigma)[0] - at))) for n in instances]
    nearest = int(np.argmin(distances))
    return instances[nearest].id if distances[nearest] <= float(ctx.config["corrections"]["radius"]) else None


def reject_in(particle: Particle, label: str, at: np.ndarray, ctx: Context) -> float:
    """Fold the correction into one particle in place; returns its log likelihood (Eq. 5.13)."""
    target = nearest_instance(particle, label, at, ctx)
    if target is None:
        return 0.0      # nothing of the label there in this map (yet: `keep_rejecting`)
    node = particle.nodes[target]
    return ground_goal(particle, node.label, node.kind, rejected_of(particle) | {target}, ctx)


def ground_goal(particle: Particle, label: str, kind: str, rejected: set[str], ctx: Context) -> float:
    """Ground the goal among the instances of `label` that are not `rejected`, or a new one (CRP,
    Eq. 5.11), and record it as (goal, rejected, OTHER_THAN) edges; returns the log likelihood."""
    speaker, _ = speaker_of(particle)
    goal, log_lik = ground_entity(particle, Entity(ref="goal", label=label, kind=kind), around(ctx, speaker),
                                  frozenset(rejected))
    if hidden(particle, goal, ctx):       # a hypothesis the command placed behind a wall seen since
        place_again(particle, goal, ctx)
    particle.edges = [e for e in particle.edges
                      if not (e[0] in rejected and e[2] != OBSERVED_RELATION) and e[2] != OTHER_THAN]
    particle.edges.extend((goal, r, OTHER_THAN) for r in sorted(rejected) if r in particle.nodes)
    return log_lik


Rejection = tuple[str, tuple[float, float]]    # (label, map-frame point of the place a correction named)


def hidden(particle: Particle, node_id: str, ctx: Context) -> bool:
    """Whether a hypothesized node lies behind a wall seen so far from where it was placed."""
    node = particle.nodes[node_id]
    return (node.status == HYPOTHESIZED and node.placement is not None
            and bool(ctx.space.behind_walls(node.placement.speaker, particle.mean(node_id))[0]))


def hidden_goals(particle: Particle, ctx: Context) -> list[str]:
    """The hypothesized goals of corrections in this particle that a wall seen hides."""
    goals = dict.fromkeys(goal for goal, _, relation in particle.edges if relation == OTHER_THAN)
    return [g for g in goals if g in particle.nodes and hidden(particle, g, ctx)]


def place_again(particle: Particle, goal: str, ctx: Context) -> None:
    """Sample a hidden goal's place anew around the same pose, on this side of the walls seen."""
    node = particle.nodes[goal]
    local = around(ctx, node.placement.speaker)
    place(particle, node, node.placement, local.unanchored[node.kind], local)


def keep_rejecting(particles: list[Particle], rejections: list[Rejection], ctx: Context) -> list[Particle]:
    """After an observation, in each particle: an observed instance nearest a rejected place and
    within `corrections.radius` of it that no correction rejects (yet, or any more: pruning a goal
    hypothesis drops its edges) is rejected, and the goal grounded again; a goal hypothesis a wall
    now hides is placed again. The particle's weight is left as it is: the correction was weighed
    when it was folded, and where it left the goal open was this side of the walls."""
    out = []
    for p in particles:
        q = p
        for label, at in rejections:
            point = np.asarray(at, dtype=float)
            target = nearest_instance(q, label, point, ctx)
            if target is not None and q.nodes[target].key is not None and target not in rejected_of(q):
                q = p.copy() if q is p else q
                reject_in(q, label, point, ctx)
        for goal in hidden_goals(q, ctx):
            q = p.copy() if q is p else q
            place_again(q, goal, ctx)
        out.append(q)
    return out
