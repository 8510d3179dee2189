"""The object detector's error model: misses, false detections and wrong labels.

One model for both sides of the wire (docs/contracts.md, "The detector model"): the simulated
robot draws its faults from it (bridge/sim/detector.py) and the mapper weighs its
observations by it (mapper/observe.py, thesis §5.3 "Re-weighting particles", Eq. 5.13), so a
mapper configured with a robot's characterization expects exactly the faults it gets.

- Misses: an object in range, field of view and line of sight is missed with a probability
  that grows with range and towards the edge of the field of view,
  p_miss(r, b) = min(1, miss_rate · (1 + range_gain·(r/R)²)(1 + edge_gain·(|b|/(fov/2))⁴) / c),
  with c = (1 + range_gain/2)(1 + edge_gain/5), so that `miss_rate` is the mean miss
  probability of an object placed uniformly over the footprint (the sector's area).
  Nothing nearer than `min_range` is detected (a camera does not see under its own nose).
- False detections: a Poisson number per observation with mean `false_rate`, each carrying
  one of `false_labels` (uniformly) at a spot uniform over the footprint's area.
- Confusions: `confusion[true][reported]` is the probability that an object of label `true` is
  reported as `reported`; the rest of the row is the right label.

All rates zero is a perfect detector: `perfect` says so, and both sides then do exactly what
they did before the model existed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Mapping, Optional

import numpy as np

_FIELDS = ("miss_rate", "range_gain", "edge_gain", "min_range", "false_rate", "false_labels", "confusion")


def _tag(label: str) -> str:
    return " ".join(label.lower().split())


@dataclass(frozen=True)
class DetectorModel:
    miss_rate: float = 0.0
    range_gain: float = 1.0
    edge_gain: float = 1.0
    min_range: float = 0.0
    false_rate: float = 0.0
    false_labels: Optional[tuple[str, ...]] = None    # None: the labels of the world's objects (simulator)
    confusion: Mapping[str, Mapping[str, float]] = field(default_factory=dict)

    @classmethod
    def from_dict(cls, data: Optional[Mapping[str, Any]], where: str = "detector") -> "DetectorModel":
        """Validated: a bad value raises ValueError naming `where.<field>` and the problem."""
        data = dict(data or {})
        unknown = sorted(set(data) - set(_FIELDS))
        if unknown:
            raise ValueError(f"{where}.{unknown[0]}: unknown field (known: {', '.join(_FIELDS)})")

        def number(key, default, low=0.0, high=math.inf):
            value = data.get(key, default)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
                    or not low <= value <= high:
                raise ValueError(f"{where}.{key}: must be a number in [{low:g}, {high:g}], got {value!r}")
            return float(value)

        labels = data.get("false_labels")
        if labels is not None:
            if not isinstance(labels, (list, tuple)) or not all(isinstance(v, str) and v.strip() for v in labels):
                raise ValueError(f"{where}.false_labels: must be a list of non-empty labels, got {labels!r}")
            labels = tuple(labels)
        model = cls(number("miss_rate", 0.0, high=1.0), number("range_gain", 1.0), number("edge_gain", 1.0),
                    number("min_range", 0.0), number("false_rate", 0.0), labels,
                    _confusion(data.get("confusion") or {}, f"{where}.confusion"))
        if model.false_rate > 0 and model.false_labels == ():
            raise ValueError(f"{where}.false_labels: empty, but false_rate is {model.false_rate:g}")
        return model

    def to_dict(self) -> dict:
        return {"miss_rate": self.miss_rate, "range_gain": self.range_gain, "edge_gain": self.edge_gain,
                "min_range": self.min_range, "false_rate": self.false_rate,
                "false_labels": None if self.false_labels is None else list(self.false_labels),
                "confusion": {k: dict(v) for k, v in self.confusion.items()}}

    @property
    def perfect(self) -> bool:
        """No misses, no false detections, no confusions."""
        return self.miss_rate == 0 and self.false_rate == 0 and not self.confusion

    # ------------------------------------------------------------ misses

    def miss(self, x, y, sensor_range: float, fov: float, near: bool = True) -> np.ndarray:
        """p_miss of objects at robot-frame (x, y) inside the footprint (arrays broadcast);
        `near=False` leaves out `min_range` (for a detection that was made, wherever it was measured)."""
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        r = np.hypot(x, y)
        shape = 1.0 + self.range_gain * np.square(r / sensor_range)
        norm = 1.0 + self.range_gain / 2
        if fov < 2 * math.pi - 1e-9:   # an all-round sensor has no edge
            shape = shape * (1.0 + self.edge_gain * (np.abs(np.arctan2(y, x)) / (fov / 2)) ** 4)
            norm *= 1.0 + self.edge_gain / 5
        miss = np.minimum(1.0, self.miss_rate * shape / norm)
        return np.where(r < self.min_range, 1.0, miss) if near else miss

    # ------------------------------------------------------------ false detections

    def false_rate_of(self, label: str, labels: Optional[tuple[str, ...]] = None) -> float:
        """False detections of `label` per observation; `labels` stands in for `false_labels` when None."""
        pool = self.false_labels if self.false_labels is not None else labels
        if not self.false_rate or not pool:
            return 0.0
        tags = [_tag(v) for v in pool]
        return self.false_rate * tags.count(_tag(label)) / len(tags)

    # ------------------------------------------------------------ confusions

    def reported(self, true_label: str, reported_label: str) -> float:
        """p(reported label | true label): 1 - Σ confusions for the right one."""
        row = self.confusion.get(_tag(true_label), {})
        if _tag(true_label) == _tag(reported_label):
            return 1.0 - sum(row.values()) if row else 1.0
        return row.get(_tag(reported_label), 0.0)

    def sources(self, reported_label: str) -> list[str]:
        """Labels (tags) an object reported as `reported_label` may truly have: itself first."""
        t = _tag(reported_label)
        return [t] + sorted(true for true, row in self.confusion.items() if true != t and row.get(t, 0.0) > 0)


def _confusion(data: Any, where: str) -> dict[str, dict[str, float]]:
    """{true: {reported: p}}, labels compared as tags, each row's sum at most 1."""
    if not isinstance(data, Mapping):
        raise ValueError(f"{where}: must be a mapping true label → {{reported label: probability}}")
    out: dict[str, dict[str, float]] = {}
    for true, row in data.items():
        if not isinstance(true, str) or not true.strip():
            raise ValueError(f"{where}: labels must be non-empty strings, got {true!r}")
        if not isinstance(row, Mapping):
            raise ValueError(f"{where}.{true}: must be a mapping reported label → probability")
        clean = {}
        for reported, p in row.items():
            if not isinstance(reported, str) or not reported.strip():
                raise ValueError(f"{where}.{true}: labels must be non-empty strings, got {reported!r}")
            if isinstance(p, bool) or not isinstance(p, (int, float)) or not 0 <= p <= 1:
                raise ValueError(f"{where}.{true}.{reported}: must be a probability in [0, 1], got {p!r}")
            if _tag(reported) == _tag(true):
                raise ValueError(f"{where}.{true}.{reported}: a label is not confused with itself "
                                 "(the right label takes what the row leaves)")
            if p:
                clean[_tag(reported)] = float(p)
        if sum(clean.values()) > 1 + 1e-9:
            raise ValueError(f"{where}.{true}: probabilities sum to {sum(clean.values()):g}, more than 1")
        if clean:
            out[_tag(true)] = clean
    return out
