"""The one WordNet reader of the process: opened once, when first needed, or None.

Opening means importing nltk and unpickling WordNet's tables (language/wordnet_reader.py):
about a second, which a process that finds every answer in the memo (language/wordnet_memo.py)
never pays. Loading happens once, under a lock; lookups hold `LOOKUP_LOCK`. When no WordNet can
be had the reason is logged loudly once and callers fall back to string matching.
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Optional

from .wordnet_setup import DEFAULT_CACHE, provision

_lock = threading.Lock()
_loaded = False
_reader = None
# nltk's reader seeks and reads shared file handles: two threads (the language peer and the
# policy in one `langmap follow` process) must not interleave WordNet lookups.
LOOKUP_LOCK = threading.RLock()


def default_root() -> Path:
    """The provisioned cache, else nltk's own data, else the cache path anyway."""
    from .wordnet_reader import nltk

    cache = provision()
    if cache is not None:
        if str(cache) not in nltk.data.path:
            nltk.data.path.insert(0, str(cache))
        return cache / "corpora" / "wordnet"
    try:
        return Path(str(nltk.data.find("corpora/wordnet")))
    except LookupError:
        return DEFAULT_CACHE / "corpora" / "wordnet"


def wordnet() -> Optional[object]:
    """The process-wide WordNet reader, or None when unavailable (warned once)."""
    global _loaded, _reader
    with _lock:
        if not _loaded:
            from .wordnet_reader import open_wordnet

            _reader = open_wordnet(default_root())
            _loaded = True
        return _reader


def is_open() -> bool:
    """This process has a WordNet reader (so what it computed came from WordNet)."""
    return _loaded and _reader is not None
