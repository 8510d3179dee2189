"""The simulator's parameters (configs/sim.yaml), loaded once and overridable per world."""

from __future__ import annotations

import copy
from functools import lru_cache
from pathlib import Path

import yaml

DEFAULT_PATH = Path(__file__).resolve().parents[2] / "configs" / "sim.yaml"


@lru_cache(maxsize=8)
def _read(path: str) -> dict:
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict):
        raise ValueError(f"{path}: the simulator config must be a mapping")
    return data


def load_config(path: str | Path | None = None) -> dict:
    """A fresh copy of the config (callers may modify it)."""
    return copy.deepcopy(_read(str(path or DEFAULT_PATH)))


def merged(base: dict, override: dict | None) -> dict:
    """`base` with `override`'s keys replacing it, recursively for mappings."""
    out = copy.deepcopy(base)
    for k, v in (override or {}).items():
        out[k] = merged(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out
