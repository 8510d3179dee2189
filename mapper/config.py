"""The mapper's parameters: `configs/mapper.yaml`, overridden by a dict or CLI flags.

Noise, relation models and thresholds are data (STYLE.md), so they can be re-estimated from
demonstrations (thesis §6.3) without touching code.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Optional

from bridge.config import config_path, load_yaml, merged
from bridge.detection import DetectorModel

DEFAULT_PATH = config_path("mapper.yaml")


def load_config(override: Optional[Mapping[str, Any] | str | Path] = None) -> dict:
    """The default file merged with `override` (a dict, or the path of another YAML file)."""
    config = load_yaml(DEFAULT_PATH)
    if isinstance(override, (str, Path)):
        override = load_yaml(override)
    if override:
        config = merged(config, override)
    check(config)
    return config


def check(config: dict) -> None:
    """Refuse a configuration that would make the filter meaningless, naming the key."""
    def need(ok, key, reason):
        if not ok:
            raise ValueError(f"mapper config {key}: {reason}")

    need(isinstance(config["particles"], int) and config["particles"] >= 1, "particles", "must be an integer >= 1")
    need(config["alpha"] > 0, "alpha", "must be positive")
    need(config["ground_alpha"] > 0, "ground_alpha", "must be positive")
    need(0 <= config["resample_ess_fraction"] <= 1, "resample_ess_fraction", "must be in [0, 1]")
    neg = config["negative_information"]
    for key in ("miss_likelihood", "region_miss_likelihood", "prune_floor"):
        need(0 < neg[key] <= 1, f"negative_information.{key}", "must be in (0, 1]")
    need(0 < neg["region_overlap_likelihood"] <= 1, "negative_information.region_overlap_likelihood",
         "must be in (0, 1]")
    need(0 <= neg["region_overlap_fraction"] <= 1, "negative_information.region_overlap_fraction", "must be in [0, 1]")
    need(config["default_relation"] in config["relations"], "default_relation", "must name a relation model")
    DetectorModel.from_dict(config["detector"], "mapper config detector")   # raises naming the field
