"""Grounding language annotations in one particle: the Dirichlet (CRP) prior (thesis §5.3, Eq. 5.11).

An entity of label L refers to each existing L-node with prior weight 1, or to a new node with
weight α. For a relation (figure, ground) the pair is sampled jointly with weight
prior(figure) · prior(ground) · p(relation | figure, ground), so an existing pair that agrees
with the relation wins over one that does not, and the ground (a landmark the speaker expects
the listener to find) is new only "if necessary" (its own, smaller α). The particle's weight
is multiplied by Σ prior·likelihood / Σ prior, the annotation's likelihood under the map
(Eq. 5.13). A new node is placed by sampling the relation model relative to its ground and the
robot's pose at utterance time; samples in observed space are rejected, and a new node with
no sample in unobserved space (the whole map known) is no option while an existing node is.
With a detector that misses, a sample where the robot has looked is accepted with the
probability that it missed the object there (ObservedSpace.unseen), and a hypothesized object
looked through is taken for an observed one or placed again, rather than only pruned
(`rehypothesize`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import Optional

import numpy as np

from bridge.detection import DetectorModel

from .footprint import ObservedSpace
from .observe import detector_of, draw_index
from .particles import HYPOTHESIZED, Node, Particle, Placement
from .relations import RelationModel, RelationModels, frame_rotation, normalize

NEW = None
MIN_LIKELIHOOD = 1e-12


@dataclass
class Context:
    """What grounding needs besides the particle: models, observed space, randomness, config."""

    models: RelationModels
    unanchored: dict[str, RelationModel]   # kind → placement model relative to the robot
    space: ObservedSpace
    rng: np.random.Generator
    config: dict

    @property
    def sigma(self) -> float:
        return self.config["noise"]["hypothesis_sigma"]

    @cached_property
    def detector(self) -> DetectorModel:
        return detector_of(self.config)


def speaker_of(particle: Particle) -> tuple[tuple[float, float, float], str]:
    """The robot pose at utterance time and the anchor id of that pose."""
    pose = particle.track.pose()
    return (pose.x(), pose.y(), pose.theta()), f"X{particle.track.base}"   # its keyframe (§3.2 places)


def relation_likelihood(particle: Particle, model: RelationModel, figure: str, ground: str,
                        speaker, ctx: Context) -> float:
    """p(relation | figure, ground) for two existing nodes (§6.3 model, or "nearest" semantics)."""
    f_mean, f_cov = particle.marginal(figure, ctx.sigma)
    g_mean, g_cov = particle.marginal(ground, ctx.sigma)
    if model.nearest:
        label = particle.nodes[figure].label
        others = [n.id for n in particle.of_label(label) if n.id not in (figure, ground)]
        d = np.hypot(*(f_mean - g_mean))
        closest = all(d <= np.hypot(*(particle.mean(o) - g_mean)) for o in others)
        return 1.0 if closest else ctx.config["nearest_not_closest"]
    rot = frame_rotation(model, g_mean, speaker, particle.extent(ground))
    return model.likelihood(rot, f_mean - g_mean, f_cov + g_cov)


def _nearest_ok(particle: Particle, points: np.ndarray, label: str, ground_at: Optional[np.ndarray],
                figure_at: Optional[np.ndarray], exclude: set, ctx: Context) -> np.ndarray:
    """For "nearest": the figure must be closer to the ground than every other node of its label."""
    others = [particle.mean(n.id) for n in particle.of_label(label) if n.id not in exclude]
    if not others:
        return np.ones(len(points), dtype=bool)
    others = np.asarray(others)
    if ground_at is not None:   # new figures at `points`, ground fixed
        d = np.hypot(*(points - ground_at).T)
        return np.all(d[:, None] < np.hypot(*(others[None, :, :] - ground_at).transpose(2, 0, 1)), axis=1)
    d = np.hypot(*(points - figure_at).T)   # new grounds at `points`, figure fixed
    return np.all(d[:, None] < np.hypot(*(others[None, :, :] - points[:, None, :]).transpose(2, 0, 1)), axis=1)


def draw(particle: Particle, kind: str, placement: Placement, model: RelationModel, ctx: Context,
         nearest_label: Optional[str] = None, moving: Optional[str] = None) -> tuple[np.ndarray, np.ndarray]:
    """Candidate offsets from `placement.other` for a new node and, per offset, the probability
    that a node there is still unseen (0 or 1 for a detector that never misses)."""
    anchor_mean = particle.mean(placement.other)
    rot = frame_rotation(model, anchor_mean, placement.speaker, particle.extent(placement.other))
    offsets = model.sample(rot, ctx.rng, ctx.config["placement"]["max_tries"])
    if placement.inverse:
        offsets = -offsets
    points = anchor_mean + offsets
    unseen = ctx.space.unseen(points, ctx.detector, include_regions=kind == "region")
    if model.nearest and nearest_label is not None:
        fixed = (None, anchor_mean) if placement.inverse else (anchor_mean, None)
        unseen = unseen * _nearest_ok(particle, points, nearest_label, *fixed, {placement.other, moving}, ctx)
    return offsets, unseen


def accepted(unseen: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Rejection sampling: each sample kept with its probability of being unseen. Uniforms are
    drawn only for the probabilities strictly between 0 and 1, so a hard observed space (a
    detector that never misses) draws nothing."""
    out = unseen >= 1.0
    soft = (unseen > 0.0) & ~out
    if soft.any():
        out[soft] = rng.random(int(soft.sum())) < unseen[soft]
    return out


def commit(node: Node, placement: Placement, offsets: np.ndarray, unseen: np.ndarray, ctx: Context) -> float:
    """Hang `node` from its anchor by the first sample accepted (`accepted`); returns the log factor.

    When no sample is accepted the proposal keeps the likeliest unseen one; when every sample
    landed where the robot could not have missed it, the first, and the particle pays
    `reject_likelihood`: the relation can hardly hold where the robot has looked.
    """
    kept = accepted(unseen, ctx.rng)
    chosen = int(np.argmax(kept)) if kept.any() else int(np.argmax(unseen))
    node.anchor, node.offset, node.placement = placement.other, offsets[chosen], placement
    return 0.0 if unseen.any() else math.log(ctx.config["placement"]["reject_likelihood"])


def place(particle: Particle, node: Node, placement: Placement, model: RelationModel, ctx: Context,
          nearest_label: Optional[str] = None) -> float:
    """Sample node's offset from `placement.other`, rejecting observed space (§5.3)."""
    return commit(node, placement, *draw(particle, node.kind, placement, model, ctx, nearest_label, node.id), ctx)


def _new_node(particle: Particle, entity) -> Node:
    node = Node(particle.hypothesis_id(), entity.kind, entity.label)
    particle.nodes[node.id] = node
    return node


def _choose(weights: list[float], priors: list[float], ctx: Context) -> tuple[int, float]:
    """Sample an index ∝ weights; the log of Σ weights / Σ priors is the annotation likelihood."""
    w = np.asarray(weights, dtype=float)
    index = draw_index(ctx.rng, w)
    return index, math.log(w.sum() / sum(priors))


def ground_relation(particle: Particle, relation, figure, ground, assigned: dict, ctx: Context) -> float:
    """Ground (figure, ground) of one relation jointly and hypothesize what is new.

    A pair that needs a new node is weighted by the share of its sampled places that lie in
    unobserved space: the relation cannot hold through a node the robot would have seen.
    """
    model = ctx.models.get(relation.relation)
    speaker, pose_id = speaker_of(particle)
    nearest_label = figure.label if model.nearest else None

    def candidates(entity):
        if entity.ref in assigned:
            return [assigned[entity.ref]], False
        return [n.id for n in particle.of_label(entity.label, entity.kind)] + [NEW], True

    fig_cands, fig_free = candidates(figure)
    gnd_cands, gnd_free = candidates(ground)
    pairs, weights, priors, drawn = [], [], [], []
    for f in fig_cands:
        for g in gnd_cands:
            if f is not NEW and f == g:
                continue
            prior = (ctx.config["alpha"] if f is NEW and fig_free else 1.0) * \
                    (ctx.config["ground_alpha"] if g is NEW and gnd_free else 1.0)
            if g is NEW and f is NEW:     # the ground hangs from the robot, the figure from the ground
                placement = Placement("unanchored", pose_id, speaker)
                samples = draw(particle, ground.kind, placement, ctx.unanchored[ground.kind], ctx)
            elif g is NEW:
                placement = Placement(model.name, f, speaker, inverse=True)
                samples = draw(particle, ground.kind, placement, model, ctx, nearest_label)
            elif f is NEW:
                placement = Placement(model.name, g, speaker)
                samples = draw(particle, figure.kind, placement, model, ctx, nearest_label)
            else:
                placement, samples = None, None
            lik = relation_likelihood(particle, model, f, g, speaker, ctx) if samples is None else samples[1].mean()
            pairs.append((f, g, placement, samples))
            priors.append(prior)
            weights.append(prior * max(lik, MIN_LIKELIHOOD))   # every weight stays positive: no underflow
    if not pairs:   # figure and ground were both grounded to the same node earlier: nothing to add
        return 0.0
    # a new node needs unobserved space to be in (§5.3): with the whole map known, only existing nodes
    possible = [samples is None or samples[1].any() for _, _, _, samples in pairs]
    if any(possible) and not all(possible):
        pairs, weights = ([x for x, ok in zip(xs, possible) if ok] for xs in (pairs, weights))
    index, log_lik = _choose(weights, priors, ctx)
    f, g, placement, samples = pairs[index]
    if g is NEW:
        g_node = _new_node(particle, ground)
        log_lik += commit(g_node, placement, *samples, ctx)
        g = g_node.id
    if f is NEW:
        f_node = _new_node(particle, figure)
        if samples is not None and placement.other == g:
            log_lik += commit(f_node, placement, *samples, ctx)
        else:
            log_lik += place(particle, f_node, Placement(model.name, g, speaker), model, ctx, nearest_label)
        f = f_node.id
    assigned[figure.ref], assigned[ground.ref] = f, g
    edge = (f, g, normalize(relation.relation))
    if edge not in particle.edges:
        particle.edges.append(edge)
    return log_lik


def ground_entity(particle: Particle, entity, ctx: Context, rejected: frozenset = frozenset()) -> tuple[str, float]:
    """A standalone entity (or the figure of a goal-only relation): CRP over existing L-nodes and new.

    `rejected` nodes are instances the user said it is not (§9.3): they keep their prior mass,
    so the particle pays for losing them, but are no option."""
    existing = [n.id for n in particle.of_label(entity.label, entity.kind)]
    speaker, pose_id = speaker_of(particle)
    placement = Placement("unanchored", pose_id, speaker)
    samples = draw(particle, entity.kind, placement, ctx.unanchored[entity.kind], ctx)
    # a new node needs unobserved space to be in (§5.3): with the whole map known, only existing nodes
    priors = [1.0] * len(existing) + [ctx.config["alpha"]]
    options = [0.0 if node_id in rejected else 1.0 for node_id in existing]
    weights = options + [priors[-1] if samples[1].any() or not any(options) else 0.0]
    index, log_lik = _choose(weights, priors, ctx)
    if index < len(existing):
        return existing[index], log_lik
    node = _new_node(particle, entity)
    return node.id, log_lik + commit(node, placement, *samples, ctx)


def ground_annotations(particle: Particle, annotations, ctx: Context) -> float:
    """Eq. 5.11 for one particle: modify its topology; returns log p(α | S) (Eq. 5.13)."""
    entities = {e.ref: e for e in annotations.entities}
    assigned: dict[str, str] = {}
    log_lik = 0.0
    for relation in annotations.relations:
        if relation.ground is not None:
            log_lik += ground_relation(particle, relation, entities[relation.figure], entities[relation.ground],
                                       assigned, ctx)
    for entity in annotations.entities:
        if entity.ref not in assigned:
            assigned[entity.ref], lik = ground_entity(particle, entity, ctx)
            log_lik += lik
    return log_lik


def rehypothesize(particle: Particle, ctx: Context) -> float:
    """§5.3 negative information for a detector that misses: a hypothesized object whose
    existence the misses took below `prune_floor` is the named object not found where it was
    placed. It is either one of the observed objects of its label (each with prior 1 times its
    relation's likelihood, as in `ground_relation`): then it is pruned, as a perfect detector's
    is; or one still unseen (prior α times the mean probability that a draw from its relation is
    unseen, `draw`: a spot looked at k times keeps Π p_miss): then it is placed again there, and
    the particle's weight for it becomes that mean instead of the product of the misses it paid
    (its existence). With nowhere unseen left, or its anchor gone, it is pruned. Returns the log
    weight change."""
    floor = ctx.config["negative_information"]["prune_floor"]
    log_lik = 0.0
    for node in [n for n in particle.nodes.values() if n.status == HYPOTHESIZED and n.existence < floor]:
        p = node.placement
        anchored = p.other in particle.nodes or (p.other.startswith("X") and p.other[1:].isdigit())
        unanchored = p.relation == "unanchored"
        model = ctx.unanchored[node.kind] if unanchored else ctx.models.get(p.relation)
        unseen = None
        if anchored:
            nearest_label = (particle.nodes[p.other].label if p.inverse else node.label) if model.nearest else None
            offsets, unseen = draw(particle, node.kind, p, model, ctx, nearest_label, node.id)
        if unseen is None or not unseen.any() or _found(particle, node, model, unanchored, float(unseen.mean()), ctx):
            particle.remove(node.id, ctx.sigma)
            continue
        log_lik += math.log(float(unseen.mean())) - math.log(node.existence)
        node.existence = 1.0
        commit(node, p, offsets, unseen, ctx)
    return log_lik


def _found(particle: Particle, node: Node, model: RelationModel, unanchored: bool, unseen: float,
           ctx: Context) -> bool:
    """Whether a looked-through hypothesis is drawn to be an observed object of its label (the
    CRP of `ground_relation` over those and one still unseen; module docstring)."""
    p = node.placement
    observed = [n.id for n in particle.of_label(node.label, node.kind) if n.key is not None and n.id != p.other]
    if not observed:
        return False
    if unanchored:
        likelihoods = [1.0] * len(observed)
    else:
        pairs = [(p.other, o) if p.inverse else (o, p.other) for o in observed]
        likelihoods = [relation_likelihood(particle, model, f, g, p.speaker, ctx) for f, g in pairs]
    alpha = ctx.config["ground_alpha" if p.inverse else "alpha"]
    weights = np.array([max(v, MIN_LIKELIHOOD) for v in likelihoods] + [alpha * unseen])
    return draw_index(ctx.rng, weights) < len(observed)


def replace_dependents(particle: Particle, observed_id: str, ctx: Context) -> float:
    """Re-sample hypothesized nodes placed relative to a node that just became observed (§5.3)."""
    log_lik = 0.0
    for node in list(particle.nodes.values()):
        p = node.placement
        if node.status == HYPOTHESIZED and p is not None and p.other == observed_id and node.anchor == observed_id:
            model = ctx.models.get(p.relation)
            nearest_label = None
            if model.nearest:
                nearest_label = particle.nodes[observed_id].label if p.inverse else node.label
            log_lik += place(particle, node, p, model, ctx, nearest_label)
    return log_lik
