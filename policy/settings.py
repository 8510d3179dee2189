"""The policy's parameters, read once from configs/policy.yaml (thresholds live in config, not code)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import yaml

CONFIG_PATH = Path(__file__).resolve().parent.parent / "configs" / "policy.yaml"
SECTIONS = ("features", "learning", "episode", "peer")


@lru_cache(maxsize=None)
def _load(path: str) -> dict:
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f) or {}
    missing = [s for s in SECTIONS if s not in data]
    if missing:
        raise ValueError(f"{path}: missing section(s) {', '.join(missing)}")
    return data


def settings(section: str, path: str | Path | None = None) -> dict:
    """One section of the policy configuration as a fresh dict (callers may override keys)."""
    if section not in SECTIONS:
        raise ValueError(f"unknown policy config section {section!r}; expected one of {SECTIONS}")
    return dict(_load(str(path or CONFIG_PATH))[section])
