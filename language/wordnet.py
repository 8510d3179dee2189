"""The one WordNet reader of the process (DESIGN.md, WordNet): loaded once, or None.

Loading takes seconds, so it happens once, lazily, under a lock; lookups hold
`LOOKUP_LOCK`. When no WordNet can be had the reason is logged loudly once and callers
fall back to string matching.
"""

from __future__ import annotations

import logging
import threading
import warnings
from pathlib import Path
from typing import Optional

from .wordnet_setup import DEFAULT_CACHE, provision

log = logging.getLogger(__name__)

_lock = threading.Lock()
_loaded = False
_reader = None
# nltk's reader seeks and reads shared file handles: two threads (the language peer and the
# policy in one `langmap follow` process) must not interleave WordNet lookups.
LOOKUP_LOCK = threading.RLock()


def open_wordnet(root: Path):
    """A WordNet reader over the database directory `root`, or None (with a loud warning)."""
    try:
        from nltk.corpus.reader.wordnet import WordNetCorpusReader

        with warnings.catch_warnings():  # "multilingual functions not available": no OMW, by design
            warnings.simplefilter("ignore", UserWarning)
            reader = WordNetCorpusReader(str(root), None)
        reader.synsets("door")  # forces the index to load: fail here, not mid-parse
        return reader
    except Exception as exc:  # any failure means "no WordNet", never a crash
        log.warning("*** WordNet unavailable (%s: %s) at %s: landmark similarity falls back to "
                    "string matching; run `make setup` or `python -m language.wordnet_setup` ***",
                    type(exc).__name__, exc, root)
        return None


def default_root() -> Path:
    """The provisioned cache (DESIGN.md), else nltk's own data, else the cache path anyway."""
    cache = provision()
    if cache is not None:
        import nltk

        if str(cache) not in nltk.data.path:
            nltk.data.path.insert(0, str(cache))
        return cache / "corpora" / "wordnet"
    try:
        import nltk

        return Path(str(nltk.data.find("corpora/wordnet")))
    except LookupError:
        return DEFAULT_CACHE / "corpora" / "wordnet"


def wordnet() -> Optional[object]:
    """The process-wide WordNet reader, or None when unavailable (warned once)."""
    global _loaded, _reader
    with _lock:
        if not _loaded:
            _reader = open_wordnet(default_root())
            _loaded = True
        return _reader
