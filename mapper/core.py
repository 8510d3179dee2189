"""`Mapper`: the distribution of semantic maps, folded from observations and annotations (thesis §5.3).

A pure core (no Zenoh): `fold_observation`, `fold_annotations`, then `distribution` and
`payload` (built by mapper/views.py) and the `label` and `summary` views the daemon serves.
An input is validated once: `fold_observation` and `fold_annotations` check what a caller built
in process, the daemon's edge checks a payload as it decodes it and folds it by `fold_admitted`.
Every fold builds its new state aside, committing only when it succeeded, so bad input raises
and changes nothing.
"""

from __future__ import annotations

import copy
import ctypes
import math
from typing import Any, Mapping, Optional

import gtsam
import numpy as np

from bridge.schema import WireError, encode, gc_paused
from bridge.messages import Annotations, MapDistribution, Observation, RobotEstimate

from . import corrections, filter as pf
from .checks import admitted
from .config import load_config
from .footprint import ObservedSpace
from .grounding import Context
from .particles import Particle, Track, rotation, same_label
from .places import PlaceMemory
from .relations import RelationModel, RelationModels
from .views import WireView


def _libc_trim():
    """glibc's `malloc_trim`, or None off glibc."""
    try:
        return ctypes.CDLL(None).malloc_trim
    except (OSError, AttributeError):
        return None


_MALLOC_TRIM = _libc_trim()


def release_freed_memory() -> None:
    """Hand the heap pages a fold freed back to the OS (glibc; nothing elsewhere).

    A fold copies ISAM2s and drops the last fold's Tracks: glibc keeps what they freed mapped, so
    resident memory grows with the most Tracks ever held, about twice what is live
    (`langmap bench soak --places 800`). A trim costs well under a millisecond a fold."""
    if _MALLOC_TRIM is not None:
        _MALLOC_TRIM(0)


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
        self.annotation_seq = 0             # the last utterance of `command_id` folded (0: the command)
        self.rejections: tuple = ()         # (label, place point) of each correction to `command_id`
        self.wire = WireView(self.config["noise"]["hypothesis_sigma"])

    def __getstate__(self) -> dict:
        """A snapshot keeps the last distribution built, not the wire view's caches (rebuilt on demand)."""
        state = {k: v for k, v in self.__dict__.items() if k != "wire"}
        state["_latest"] = self.wire.latest
        return state

    def __setstate__(self, state: dict) -> None:
        """Restore a snapshot; the wire view's caches and the Tracks' views are rebuilt."""
        state = dict(state)
        latest = state.pop("_latest", None)
        state.setdefault("annotation_seq", 0)
        state.setdefault("rejections", ())
        self.__dict__.update(state)
        self.wire = WireView(self.config["noise"]["hypothesis_sigma"], latest)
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
        """A message built in process, validated as a payload would be at the edge: the wire's full
        schema (nested fields included, by a round trip) and the mapper's limits (`checks.admitted`)."""
        if not isinstance(message, (Observation, Annotations)):
            raise TypeError(f"the mapper folds an Observation or Annotations, got {type(message).__name__}")
        return admitted(type(message).from_dict(message.to_dict()), self.config)

    def fold_observation(self, obs: Observation) -> MapDistribution:
        """Eq. 5.10–5.13 for a robot observation built in process: `checked`, then folded."""
        if not isinstance(obs, Observation):
            raise TypeError(f"fold_observation needs an Observation, got {type(obs).__name__}")
        return self._observe(self.checked(obs))

    def fold_annotations(self, annotations: Annotations) -> MapDistribution:
        """Eq. 5.11 for language built in process: `checked`, then folded."""
        if not isinstance(annotations, Annotations):
            raise TypeError(f"fold_annotations needs Annotations, got {type(annotations).__name__}")
        return self._annotate(self.checked(annotations))

    def fold_admitted(self, message: Observation | Annotations) -> MapDistribution:
        """Fold an input that passed the edge (decoded from its payload, then `checks.admitted`),
        without checking it again: the daemon's path and the journal's replay."""
        return self._observe(message) if isinstance(message, Observation) else self._annotate(message)

    def _observe(self, obs: Observation) -> MapDistribution:
        """A valid observation: a seq already folded is ignored; an older one is refused."""
        if obs.seq == self.observation_seq:
            return self.distribution()
        if obs.seq < self.observation_seq:
            raise ValueError(f"seq: observation {obs.seq} is out of order (already folded {self.observation_seq})")

        def step():
            ctx = self._context()
            particles, space = pf.observe(self.particles, self.space, obs, ctx)
            if self.rejections:
                particles = corrections.keep_rejecting(particles, list(self.rejections), ctx)
            particles, ess = pf.maybe_resample(particles, self.config["resample_ess_fraction"], self.rng)
            odom = self.odom.compose(gtsam.Pose2(obs.odometry.dx, obs.odometry.dy, obs.odometry.dtheta))
            best = max(particles, key=lambda p: p.log_weight).track.pose()
            places = self.places.updated(obs.places, best.compose(odom.inverse()))
            return particles, space, ess, odom, places

        self.particles, self.space, self.ess, self.odom, self.places = self._transaction(step)
        self.observation_seq, self.stamp = obs.seq, obs.stamp
        return self._updated()

    def _annotate(self, annotations: Annotations) -> MapDistribution:
        """Valid annotations: ground each per particle (skipped without a language prior). A later
        utterance (seq > 0) adds to the running command without resetting anything; a correction's
        `reject` then takes mass off what the robot heads to (mapper/corrections.py)."""
        at = self._addition_place(annotations)
        if self.config["language_prior"]:
            def step():
                ctx = self._context()
                particles = pf.annotate(self.particles, annotations, ctx)
                if annotations.reject is not None:
                    particles = corrections.fold_reject(particles, annotations.reject, at, ctx)
                return pf.maybe_resample(particles, self.config["resample_ess_fraction"], self.rng)

            self.particles, self.ess = self._transaction(step)
        self.command_id, self.annotation_seq = annotations.command_id, annotations.seq
        if annotations.seq == 0:
            self.rejections = ()
        elif annotations.reject is not None:
            self.rejections += ((annotations.reject.label, at),)
        return self._updated()

    def _addition_place(self, annotations: Annotations) -> Optional[tuple[float, float]]:
        """Refuse a later utterance that adds to no command of ours, or comes out of order; the
        map position of the place a correction's `reject` names."""
        if annotations.seq == 0:
            return None
        if annotations.command_id != self.command_id:
            raise WireError("command_id", f"utterance {annotations.seq} adds to command {annotations.command_id!r}, "
                                          f"but the running command is {self.command_id!r}")
        if annotations.seq <= self.annotation_seq:
            raise WireError("seq", f"utterance {annotations.seq} of command {annotations.command_id!r} is out of "
                                   f"order (already folded {self.annotation_seq})")
        if annotations.reject is None:
            return None
        place = self.places.nodes.get(annotations.reject.place)
        if place is None:
            raise WireError("reject.place", f"unknown place {annotations.reject.place!r}")
        return place[0], place[1]

    def _updated(self) -> MapDistribution:
        self.seq += 1
        self.wire.changed()
        dist = self.distribution()
        release_freed_memory()   # the last state's Tracks are gone now
        return dist

    # ---------------------------------------------------------------- views

    def weights(self) -> np.ndarray:
        w = np.exp([p.log_weight for p in self.particles])
        return w / w.sum()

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
        """The wire view of the distribution (docs/contracts.md), cached until the next fold."""
        return self.wire.distribution(self)

    def payload(self, form: str = "v1") -> str:
        """The distribution's JSON in `form` (`v1` or `compact`), built once per update (views.WireView)."""
        return self.wire.payload(self, form)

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
