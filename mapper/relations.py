"""Relation spatial models: where a figure lies relative to its ground (thesis §6.3).

Each relation term is a Gaussian over the figure's offset from the ground, in a frame fixed by
the ground and the robot at utterance time (§5.3: "according to features of the location of the
regions and the location of the robot at the time of the utterance"): `view` (x along the ray
robot → ground, so "behind" is the far side as the speaker sees it) or `axis` (x along a
region's principal axis, pointing away from the robot: "down the hallway"). The parameters
come from `configs/mapper.yaml`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np


@dataclass(frozen=True)
class RelationModel:
    name: str
    frame: str            # "view" | "axis"
    mean: np.ndarray      # (2,) offset in the frame
    cov: np.ndarray       # (2, 2)
    nearest: bool = False  # the figure must be the closest node of its label to the ground

    def sample(self, rotation: np.ndarray, rng: np.random.Generator, n: int) -> np.ndarray:
        """n map-frame offsets figure − ground drawn from the model (§5.3 new-node proposal)."""
        local = rng.multivariate_normal(self.mean, self.cov, size=n)
        return local @ rotation.T

    def likelihood(self, rotation: np.ndarray, offset: np.ndarray, extra_cov: np.ndarray) -> float:
        """Unnormalized Gaussian likelihood in (0, 1] of an existing figure − ground offset (Eq. 5.13)."""
        local = rotation.T @ offset
        cov = self.cov + rotation.T @ extra_cov @ rotation
        d = local - self.mean
        return math.exp(-0.5 * float(d @ np.linalg.solve(cov, d)))


def normalize(word: str) -> str:
    return " ".join(word.lower().replace("_", " ").split())


class RelationModels:
    """The configured relation terms; an unknown word falls back to the default model."""

    def __init__(self, config: dict):
        self.models = {}
        for name, spec in config["relations"].items():
            mean = np.asarray(spec["mean"], dtype=float)
            cov = np.asarray(spec["cov"], dtype=float)
            if mean.shape != (2,) or cov.shape != (2, 2) or np.any(np.linalg.eigvalsh(cov) <= 0):
                raise ValueError(f"mapper config relations.{name}: needs mean [x, y] and a positive-definite 2x2 cov")
            if spec.get("frame", "view") not in ("view", "axis"):
                raise ValueError(f"mapper config relations.{name}.frame: must be 'view' or 'axis'")
            self.models[normalize(name)] = RelationModel(normalize(name), spec.get("frame", "view"), mean, cov,
                                                         bool(spec.get("nearest", False)))
        self.default = self.models[normalize(config["default_relation"])]

    def get(self, word: str) -> RelationModel:
        return self.models.get(normalize(word), self.default)


def principal_axis(polygon: Sequence[Sequence[float]]) -> Optional[np.ndarray]:
    """Unit vector along a polygon's longest spread, None when it has no dominant direction."""
    pts = np.asarray(polygon, dtype=float)
    if len(pts) < 3:
        return None
    evals, evecs = np.linalg.eigh(np.cov((pts - pts.mean(axis=0)).T))
    if evals[-1] <= 1e-9 or evals[-1] < 1.2 * evals[0]:
        return None
    return evecs[:, -1]


def frame_rotation(model: RelationModel, ground: np.ndarray, speaker: Sequence[float],
                   extent: Optional[Sequence[Sequence[float]]] = None) -> np.ndarray:
    """Columns: the frame's x and y axes in the map frame, for a ground at `ground`.

    `speaker` is the robot pose (x, y, theta) at utterance; a ground on top of the robot has no
    ray, so the robot's heading is used.
    """
    ray = np.asarray(ground, dtype=float) - np.asarray(speaker[:2], dtype=float)
    if np.hypot(*ray) < 1e-6:
        ray = np.array([math.cos(speaker[2]), math.sin(speaker[2])])
    x = ray / np.hypot(*ray)
    if model.frame == "axis" and extent is not None:
        axis = principal_axis(extent)
        if axis is not None:
            x = axis if axis @ ray >= 0 else -axis
    return np.array([[x[0], -x[1]], [x[1], x[0]]])
