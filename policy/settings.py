"""The policy's parameters, read once from configs/policy.yaml (thresholds live in config, not code)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from bridge.config import config_path, load_yaml

CONFIG_PATH = config_path("policy.yaml")
SECTIONS = ("features", "learning", "episode", "peer", "confirmation", "questions", "across")


@lru_cache(maxsize=None)
def _load(path: str) -> dict:
    data = load_yaml(path)
    missing = [s for s in SECTIONS if s not in data]
    if missing:
        raise ValueError(f"{path}: missing section(s) {', '.join(missing)}")
    return data


def settings(section: str, path: str | Path | None = None) -> dict:
    """One section of the policy configuration as a fresh dict (callers may override keys)."""
    if section not in SECTIONS:
        raise ValueError(f"unknown policy config section {section!r}; expected one of {SECTIONS}")
    return dict(_load(str(path or CONFIG_PATH))[section])
