"""The simulator's parameters (configs/sim.yaml), loaded once and overridable per world."""

from __future__ import annotations

import copy
from functools import lru_cache
from pathlib import Path

from ..config import config_path, load_yaml

DEFAULT_PATH = config_path("sim.yaml")


@lru_cache(maxsize=8)
def _read(path: str) -> dict:
    return load_yaml(path)


def load_config(path: str | Path | None = None) -> dict:
    """A fresh copy of the config (callers may modify it)."""
    return copy.deepcopy(_read(str(path or DEFAULT_PATH)))
