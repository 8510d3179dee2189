"""Pickles stamped with the files they were built from, so a changed source rebuilds them.

WordNet's tables and the parser's lexicon are derived from the database files once and read by
every later process; the stamp (each file's size and modification time, plus what the caller
adds, such as a format number) decides whether a saved pickle still holds.
"""

from __future__ import annotations

import logging
import os
import pickle
import tempfile
from pathlib import Path
from typing import Any, Optional

log = logging.getLogger(__name__)


def files_stamp(root: Path, **extra: Any) -> dict:
    """What a pickle is built from: every file's size and modification time under `root`."""
    files = sorted(p for p in Path(root).iterdir() if p.is_file())
    return {**extra, "root": str(Path(root).resolve()),
            "files": [(p.name, p.stat().st_size, p.stat().st_mtime_ns) for p in files]}


def read_stamped(path: Path, expected: dict) -> Optional[Any]:
    """The pickled value when it was built from the same files, else None."""
    try:
        with open(path, "rb") as f:
            saved = pickle.load(f)
    except (OSError, pickle.PickleError, EOFError, AttributeError, ValueError, ImportError):
        return None
    return saved.get("tables") if isinstance(saved, dict) and saved.get("stamp") == expected else None


def write_stamped(path: Path, stamp: dict, value: Any) -> None:
    """Atomically: processes building it at once each write a whole file, the last one wins."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            pickle.dump({"stamp": stamp, "tables": value}, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
    except OSError as exc:  # a read-only home still works, just not faster next time
        log.info("not cached at %s: %s", path, exc)
