"""WordNet's answers remembered across processes.

A direction's words are compared with the same few labels run after run ("hydrant" against
"cone"), and opening WordNet to do it costs a process about a second (nltk's import and its
tables). A function decorated `@remembered(...)` keeps what it computed from WordNet in a
pickle beside the provisioned database, stamped with the database files, so a process whose
every question was asked before never opens WordNet. Each function's answers are filed under a
digest of its own source file and the files it names (its configuration, the code it calls):
changed code asks again. New answers are written when the process exits, merged with what
other processes wrote meanwhile (the last writer's merge wins, nothing is ever wrong, at
worst asked again). Only answers given while WordNet was open are kept.
"""

from __future__ import annotations

import atexit
import functools
import hashlib
import inspect
import threading
from pathlib import Path
from typing import Callable, Optional

from . import wordnet as wordnet_state
from .stamped import files_stamp, read_stamped, write_stamped
from .wordnet_setup import DEFAULT_CACHE, provision

MEMO_FILE = DEFAULT_CACHE / "wordnet-memo.pickle"
MEMO_FORMAT = 1
_MISSING = object()


class Memo:
    """Answers keyed by (function, arguments), read from `path` when stamped `stamp`."""

    def __init__(self, path: Path, stamp: dict):
        self.path, self.stamp = path, stamp
        saved = read_stamped(path, stamp)
        self.answers: dict = saved if isinstance(saved, dict) else {}
        self.new: dict = {}
        self._lock = threading.Lock()

    def get(self, key):
        return self.answers.get(key, _MISSING)

    def put(self, key, value) -> None:
        with self._lock:
            self.answers[key] = value
            self.new[key] = value

    def save(self) -> None:
        """Write the new answers, merged with the file as it is now."""
        with self._lock:
            if not self.new:
                return
            saved = read_stamped(self.path, self.stamp)
            merged = {**(saved if isinstance(saved, dict) else {}), **self.new}
            write_stamped(self.path, self.stamp, merged)
            self.new.clear()


_shared_lock = threading.Lock()
_shared: Optional[Memo] = None
_opened = False


def shared() -> Optional[Memo]:
    """The process's memo, saved at exit; None without a provisioned WordNet."""
    global _shared, _opened
    with _shared_lock:
        if not _opened:
            _opened = True
            cache = provision()
            if cache is not None:
                _shared = Memo(MEMO_FILE, files_stamp(cache / "corpora" / "wordnet", format=MEMO_FORMAT))
                atexit.register(_shared.save)
        return _shared


def digest(files: list[Path]) -> str:
    h = hashlib.sha1()
    for path in files:
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


def remembered(*depends: Path) -> Callable:
    """Decorate a pure function of hashable arguments whose answers depend only on WordNet, its
    own source file and the files `depends`."""

    def decorate(fn: Callable) -> Callable:
        name = f"{fn.__module__}.{fn.__qualname__}@{digest([Path(inspect.getsourcefile(fn)), *depends])}"

        @functools.wraps(fn)
        def wrapper(*args):
            memo = shared()
            if memo is None:
                return fn(*args)
            key = (name, args)
            found = memo.get(key)
            if found is not _MISSING:
                return found
            value = fn(*args)
            if wordnet_state.is_open():
                memo.put(key, value)
            return value

        return wrapper

    return decorate
