"""nltk's WordNet reader, opened in a fraction of a second.

nltk's reader rebuilds its lemma index, adjective satellites and exception lists from the
database text on every open (seconds), and maps every synset to WordNet 3.0 for the
multilingual functions, which langmap never calls. `TablesReader` skips that mapping and
keeps the rebuilt tables in a pickle beside the provisioned WordNet, stamped with the
database files' sizes and modification times, so every process after the first opens
WordNet in a fraction of a second and a changed database rebuilds them. Importing this
module imports nltk (language/wordnet.py does so only when a process first needs WordNet).
"""

from __future__ import annotations

import logging
import warnings
from collections import defaultdict
from pathlib import Path
from typing import Optional

from .scipy_free import nltk_without_scipy_stats

nltk = nltk_without_scipy_stats()
from nltk.corpus.reader.wordnet import ADJ, ADJ_SAT, WordNetCorpusReader  # noqa: E402

from .stamped import files_stamp, read_stamped, write_stamped
from .wordnet_setup import DEFAULT_CACHE

log = logging.getLogger(__name__)

TABLES_FILE = DEFAULT_CACHE / "wordnet-tables.pickle"
TABLES_FORMAT = 1  # bump when the pickled layout changes


def stamp(root: Path) -> dict:
    """What the tables were built from: the database files, nltk's version, the pickled layout."""
    return files_stamp(root, format=TABLES_FORMAT, nltk=nltk.__version__)


class TablesReader(WordNetCorpusReader):
    """nltk's WordNet reader whose open-time tables come from `tables` when given."""

    def __init__(self, root: Path, tables: Optional[dict] = None):
        self._tables = tables
        with warnings.catch_warnings():  # "multilingual functions not available": no OMW, by design
            warnings.simplefilter("ignore", UserWarning)
            super().__init__(str(root), None)

    def tables(self) -> dict:
        """What a later open can reuse instead of parsing the database again."""
        lemmas = {lemma: dict(by_pos) for lemma, by_pos in self._lemma_pos_offset_map.items()}
        exceptions = {pos: table for pos, table in self._exception_map.items() if pos != ADJ_SAT}
        return {"satellites": self.satellite_offsets, "lemmas": lemmas, "exceptions": exceptions}

    def _scan_satellites(self):
        if self._tables is None:
            return super()._scan_satellites()
        self.satellite_offsets = self._tables["satellites"]

    def _load_lemma_pos_offset_map(self):
        if self._tables is None:
            return super()._load_lemma_pos_offset_map()
        self._lemma_pos_offset_map = defaultdict(dict, self._tables["lemmas"])

    def _load_exception_map(self):
        if self._tables is None:
            return super()._load_exception_map()
        self._exception_map = dict(self._tables["exceptions"])
        self._exception_map[ADJ_SAT] = self._exception_map[ADJ]

    def map_wn(self, version="wordnet"):
        """No mapping to WordNet 3.0: only the multilingual (OMW) lookups read it."""
        return None


def open_wordnet(root: Path, tables_file: Path = TABLES_FILE):
    """A WordNet reader over the database directory `root`, or None (with a loud warning)."""
    try:
        expected = stamp(root)
        tables = read_stamped(tables_file, expected)
        reader = TablesReader(root, tables)
        reader.synsets("door")  # forces the index to load: fail here, not mid-parse
        if tables is None:
            write_stamped(tables_file, expected, reader.tables())
        return reader
    except Exception as exc:  # any failure means "no WordNet", never a crash
        log.warning("*** WordNet unavailable (%s: %s) at %s: landmark similarity falls back to "
                    "string matching; run `make setup` or `python -m language.wordnet_setup` ***",
                    type(exc).__name__, exc, root)
        return None
