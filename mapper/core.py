"""`Mapper`: the distribution of semantic maps, folded from observations and annotations (thesis §5.3).

A pure core (no Zenoh): `fold_observation`, `fold_annotations`, `distribution`, plus the
`label` and `summary` views the daemon serves. Every fold validates first and builds its new
state aside, committing only when it succeeded, so bad input raises and changes nothing.
"""

from __future__ import annotations

import copy
import math
from typing import Any, Mapping, Optional

import gtsam
import numpy as np

from bridge.schema import encode, gc_paused
from bridge.messages import (Annotations, MapDistribution, MapNode, NodeTexts, Observation,
                             Particle as WireParticle, RobotEstimate)

from . import filter as pf
from .checks import check_annotations, check_observation
from .config import load_config
from .footprint import ObservedSpace
from .grounding import Context
from .particles import Node, Particle, Track, rotation, same_label
from .places import PlaceMemory
from .relations import RelationModel, RelationModels


PAYLOAD_FORMS = ("v1", "compact")
_VIEW_CACHES = ("_payloads", "_texts", "_values_before", "_values_now")


def _hypothesis_key(p: Particle, node: Node, sigma: float) -> tuple:
    """What a hypothesized node's marginal depends on within its Track (Particle.marginal, §5.3):
    the offsets along its anchor chain and the observed node or pose the chain ends at."""
    chain: list = ["hypothesized", sigma, node.id, node.kind, node.label]
    for _ in range(len(p.nodes)):
        chain.append(np.asarray(node.offset).tobytes())
        anchor = node.anchor
        if anchor.startswith("X") and anchor not in p.nodes:
            chain.append(anchor)
            return tuple(chain)
        node = p.nodes[anchor]
        if node.key is not None:
            chain.append(node.key)
            return tuple(chain)
    raise ValueError(f"node {chain[2]!r}: its anchors form a cycle")


def _cov2(cov: np.ndarray) -> tuple:
    """The symmetric part, 0.5 (C + Cᵀ), as nested tuples (in Python floats: the same IEEE sums as numpy's)."""
    (a, b), (c, d) = cov.tolist()
    off = 0.5 * (b + c)
    return ((0.5 * (a + a), off), (off, 0.5 * (d + d)))


class Mapper:
    """The map distribution p(S_t | α^t, z^t, u^t) as weighted particles (Eq. 5.8–5.9)."""

    def __init__(self, config: Optional[Mapping[str, Any] | str] = None, seed: int = 0):
        self.config = load_config(config)
        self.rng = np.random.default_rng(seed)
        self.models = RelationModels(self.config)
        self.unanchored = {kind: RelationModel(f"unanchored {kind}", "view", np.asarray(spec["mean"], dtype=float),
                                               np.asarray(spec["cov"], dtype=float))
                           for kind, spec in self.config["placement"]["unanchored"].items()}
        n = self.config["particles"]
        track = Track.start(self.config["noise"])
        self.particles = [Particle({}, track, -math.log(n)) for _ in range(n)]
        self.space = ObservedSpace()
        self.places = PlaceMemory()
        self.odom = gtsam.Pose2()           # dead-reckoned pose in the robot's odom frame
        self.ess = float(n)
        self.seq = 0                        # update counter
        self.observation_seq = -1
        self.stamp = 0.0
        self.command_id: Optional[str] = None
        self._latest: Optional[MapDistribution] = None
        self._payloads: dict[str, str] = {}     # JSON of _latest per form, built on demand
        self._texts = NodeTexts()              # node JSON texts, reused across updates
        self._values_before: dict = {}         # the last update's views by their values (Mapper._view)
        self._values_now: dict = {}

    def __getstate__(self) -> dict:
        """A snapshot leaves out the caches of the wire view (rebuilt on demand)."""
        return {k: v for k, v in self.__dict__.items() if k not in _VIEW_CACHES}

    def __setstate__(self, state: dict) -> None:
        """Restore a snapshot; the Tracks' views are rebuilt (a snapshot of older code cached them
        in another form)."""
        self.__dict__.update({"_payloads": {}, "_texts": NodeTexts(), "_values_before": {}, "_values_now": {},
                              **{k: v for k, v in state.items() if k not in _VIEW_CACHES}})
        for p in self.particles:
            p.track.views.clear()

    # ---------------------------------------------------------------- folds

    def _context(self) -> Context:
        return Context(self.models, self.unanchored, self.space, self.rng, self.config)

    def _transaction(self, step):
        """Run `step` on the current state; on any error restore the random state and re-raise.

        Cyclic GC is held off meanwhile: a fold allocates tens of thousands of short-lived
        arrays and tuples (none in a cycle) whose collections otherwise traverse the heap."""
        rng_state = copy.deepcopy(self.rng.bit_generator.state)
        try:
            with gc_paused:
                return step()
        except Exception:
            self.rng.bit_generator.state = rng_state
            raise

    def checked(self, message: Observation | Annotations) -> Observation | Annotations:
        """The input after the wire's full validation (nested fields included) and the mapper's limits."""
        if isinstance(message, Observation):
            message = Observation.from_dict(message.to_dict())
            check_observation(message, self.config["limits"], self.config["association"]["min_range"])
        elif isinstance(message, Annotations):
            message = Annotations.from_dict(message.to_dict())
            check_annotations(message, self.config["limits"])
        else:
            raise TypeError(f"the mapper folds an Observation or Annotations, got {type(message).__name__}")
        return message

    def fold_observation(self, obs: Observation) -> MapDistribution:
        """Eq. 5.10–5.13 for a robot observation. A seq already folded is ignored; an older one is refused."""
        if not isinstance(obs, Observation):
            raise TypeError(f"fold_observation needs an Observation, got {type(obs).__name__}")
        obs = self.checked(obs)
        if obs.seq == self.observation_seq:
            return self.distribution()
        if obs.seq < self.observation_seq:
            raise ValueError(f"seq: observation {obs.seq} is out of order (already folded {self.observation_seq})")

        def step():
            ctx = self._context()
            particles, space = pf.observe(self.particles, self.space, obs, ctx)
            particles, ess = pf.maybe_resample(particles, self.config["resample_ess_fraction"], self.rng)
            odom = self.odom.compose(gtsam.Pose2(obs.odometry.dx, obs.odometry.dy, obs.odometry.dtheta))
            best = max(particles, key=lambda p: p.log_weight).track.pose()
            places = self.places.updated(obs.places, best.compose(odom.inverse()))
            return particles, space, ess, odom, places

        self.particles, self.space, self.ess, self.odom, self.places = self._transaction(step)
        self.observation_seq, self.stamp = obs.seq, obs.stamp
        return self._updated()

    def fold_annotations(self, annotations: Annotations) -> MapDistribution:
        """Eq. 5.11 for language: ground each annotation per particle (skipped without a language prior)."""
        if not isinstance(annotations, Annotations):
            raise TypeError(f"fold_annotations needs Annotations, got {type(annotations).__name__}")
        annotations = self.checked(annotations)
        if self.config["language_prior"]:
            def step():
                particles = pf.annotate(self.particles, annotations, self._context())
                return pf.maybe_resample(particles, self.config["resample_ess_fraction"], self.rng)

            self.particles, self.ess = self._transaction(step)
        self.command_id = annotations.command_id
        return self._updated()

    def _updated(self) -> MapDistribution:
        self.seq += 1
        self._latest, self._payloads = None, {}
        return self.distribution()

    # ---------------------------------------------------------------- views

    def weights(self) -> np.ndarray:
        w = np.exp([p.log_weight for p in self.particles])
        return w / w.sum()

    def _nodes(self, p: Particle) -> list[MapNode]:
        """A particle's nodes for the wire. Views are kept per Track and shared by the particles
        holding it: an observed node's by its key, a hypothesized node's by what its marginal
        depends on (`_hypothesis_key`), so a view is built once per distinct node."""
        sigma = self.config["noise"]["hypothesis_sigma"]
        out, views, seen = [], p.track.views, self._values_now
        for node in p.nodes.values():
            cache_key = (node.key, node.id, node.label) if node.key is not None else _hypothesis_key(p, node, sigma)
            entry = views.get(cache_key)
            if entry is None:
                entry = views[cache_key] = self._view(p, node, sigma)
            view, values = entry
            seen[values] = view
            out.append(view)
        return out

    def _view(self, p: Particle, node: Node, sigma: float) -> tuple[MapNode, tuple]:
        """A node's view and the values it is made of. A view of the same values in this update or
        the last (another Track: ISAM2 leaves most estimates bit for bit as they were) is reused,
        so particles share it and its JSON text is not written again."""
        mean, cov = p.marginal(node.id, sigma)
        mean, cov, extent = np.asarray(mean, dtype=float), np.asarray(cov, dtype=float), p.extent(node.id)
        extent = None if extent is None else np.asarray(extent, dtype=float)
        values = (node.id, node.kind, node.label, node.status, mean.tobytes(), cov.tobytes(),
                  None if extent is None else (extent.shape, extent.tobytes()))
        view = self._values_now.get(values) or self._values_before.get(values)
        if view is None:
            view = MapNode(node.id, node.kind, node.label, node.status, tuple(mean.tolist()), _cov2(cov),
                           None if extent is None else list(map(tuple, extent.tolist())))
        return view, values

    def robot(self) -> RobotEstimate:
        """The robot pose of the heaviest particle's metric map, covariance in the map frame."""
        track = max(self.particles, key=lambda p: p.log_weight).track
        pose = track.pose()
        rot = np.eye(3)
        rot[:2, :2] = rotation(pose.theta())
        cov = rot @ track.pose_cov() @ rot.T
        cov = 0.5 * (cov + cov.T)
        return RobotEstimate(x=pose.x(), y=pose.y(), theta=pose.theta(), cov=cov.tolist())

    def distribution(self) -> MapDistribution:
        """The wire view of the distribution (DESIGN.md map distribution), cached until the next fold."""
        if self._latest is None:
            with gc_paused:     # thousands of views, none in a cycle (bridge.schema.gc_paused)
                self._latest = self._build_distribution()
        return self._latest

    def _build_distribution(self) -> MapDistribution:
        self._values_now = {}
        particles = [WireParticle(weight=float(w), nodes=self._nodes(p), edges=list(p.edges))
                     for p, w in zip(self.particles, self.weights())]
        self._values_before, self._values_now = self._values_now, {}   # this update's views, for the next
        return MapDistribution(seq=self.seq, observation_seq=self.observation_seq, stamp=self.stamp, ess=self.ess,
                               robot=self.robot(), places=self.places.message(), particles=particles,
                               command_id=self.command_id)

    def payload(self, form: str = "v1") -> str:
        """The distribution's JSON, `v1` (`MapDistribution.to_json`, the stream's; from node texts
        kept across updates) or `compact` (`to_compact_json`), each built once per update."""
        if form not in PAYLOAD_FORMS:
            raise ValueError(f"format: must be one of {', '.join(PAYLOAD_FORMS)}, got {form!r}")
        if form not in self._payloads:
            dist = self.distribution()
            if form == "compact":
                self._payloads[form] = dist.to_compact_json()
            else:
                self._texts = self._texts.renewed()     # keeps the texts of nodes still in use
                self._payloads[form] = dist.to_json(self._texts)
        return self._payloads[form]

    def label_view(self, label: str) -> dict:
        """That label's nodes per particle with the particle's weight (the `label=<l>` query)."""
        if not isinstance(label, str) or not label.strip():
            raise ValueError("label: the query parameter must be a non-empty label")
        dist = self.distribution()
        return {"schema": "langmap.map.label/1", "label": label, "seq": dist.seq,
                "observation_seq": dist.observation_seq,
                "particles": [{"weight": p.weight,
                               "nodes": [encode(m) for m in p.nodes if same_label(m.label, label)]}
                              for p in dist.particles]}

    def summary(self) -> dict:
        """Particles, ESS, node counts, last seq (the `summary` query)."""
        counts: dict[str, int] = {}
        for p in self.particles:
            for node in p.nodes.values():
                key = f"{node.kind}/{node.status}"
                counts[key] = counts.get(key, 0) + 1
        n = len(self.particles)
        return {"schema": "langmap.map.summary/1", "particles": n, "ess": self.ess, "seq": self.seq,
                "observation_seq": self.observation_seq, "command_id": self.command_id,
                "nodes_per_particle": {k: v / n for k, v in sorted(counts.items())},
                "places": len(self.places.nodes)}
