"""Where the shipped configuration lives, how a YAML file of it is read, how an override merges.

`configs/` sits at the top of the repository; a wheel installs it as the `bridge/configs`
directory (pyproject.toml maps it there as package data). `config_path` tries the installed
place first, then the checkout's, so every package finds the same files however langmap was
installed. Each package keeps its own defaults and validation on top of `load_yaml` and `merged`.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any, Mapping, Optional

import yaml

_HERE = Path(__file__).resolve().parent
_ROOTS = (_HERE / "configs", _HERE.parent / "configs")   # installed wheel, then checkout


def _root() -> Path:
    for root in _ROOTS:
        if root.is_dir():
            return root
    raise FileNotFoundError(f"no configs directory: looked in {', '.join(map(str, _ROOTS))}")


# libyaml's safe loader where PyYAML was built with it: the language tables parse in a tenth
# of the time, which every `langmap parse` pays at start.
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def config_path(*parts: str) -> Path:
    """The shipped file or directory `configs/<parts...>`; FileNotFoundError if it is missing."""
    root = _root()
    path = root.joinpath(*parts)
    if not path.exists():
        raise FileNotFoundError(f"no {'/'.join(parts)} in the configs directory {root}")
    return path


def load_yaml(path: str | Path) -> dict:
    """A YAML file whose top level is a mapping (an empty file reads as {})."""
    with open(path, encoding="utf-8") as f:
        data = yaml.load(f, Loader=SAFE_LOADER)
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping at the top level, found {type(data).__name__}")
    return data


def merged(base: Mapping[str, Any], override: Optional[Mapping[str, Any]]) -> dict:
    """A copy of `base` with `override`'s keys replacing its own, recursively for mappings."""
    out = copy.deepcopy(dict(base))
    for key, value in (override or {}).items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = merged(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out
