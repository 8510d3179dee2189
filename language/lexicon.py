"""WordNet's lemma index and morphology for the parser, in milliseconds and without nltk.

Reading a direction asks two things of WordNet: a word's base forms (morphy: "doors" → "door")
and whether English knows the word at all (so a misspelt keyword can be told from a rare noun).
Importing nltk takes about a second (its package imports scipy.stats) before its reader opens,
which every `langmap parse` and every language peer start paid. The lemmas of each part of
speech and the exception lists are taken once from nltk's reader into a pickle beside the
provisioned WordNet, stamped with the database files, and every later process reads just that.
The detachment rules are WordNet's own (morph.c), in the order nltk's reader applies them, so
`morphy` and `known` answer as `_morphy` and `synsets` do.
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Optional

from .stamped import files_stamp, read_stamped, write_stamped
from .wordnet_setup import DEFAULT_CACHE, provision

LEXICON_FILE = DEFAULT_CACHE / "wordnet-lexicon.pickle"
LEXICON_FORMAT = 2  # bump when the pickled layout changes
POS = ("n", "v", "a", "r")
SUBSTITUTIONS = {
    "n": (("s", ""), ("ses", "s"), ("ves", "f"), ("xes", "x"), ("zes", "z"), ("ches", "ch"),
          ("shes", "sh"), ("men", "man"), ("ies", "y")),
    "v": (("s", ""), ("ies", "y"), ("es", "e"), ("es", ""), ("ed", "e"), ("ed", ""), ("ing", "e"),
          ("ing", "")),
    "a": (("er", ""), ("est", ""), ("er", "e"), ("est", "e")),
    "r": (),
}

_lock = threading.Lock()
_loaded = False
_lexicon = None


class Lexicon:
    """The lemmas WordNet lists per part of speech, and its irregular forms ("geese" → "goose")."""

    def __init__(self, lemmas: dict[str, frozenset[str]], exceptions: dict[str, dict[str, list[str]]]):
        self.lemmas = lemmas
        self.exceptions = exceptions

    def __getstate__(self) -> dict:
        """Each part of speech's lemmas as one string: unpickled and split in a third of the time
        a pickled set of 150,000 strings takes."""
        return {"lemmas": {pos: "\n".join(sorted(words)) for pos, words in self.lemmas.items()},
                "exceptions": self.exceptions}

    def __setstate__(self, state: dict) -> None:
        self.lemmas = {pos: frozenset(text.split("\n")) for pos, text in state["lemmas"].items()}
        self.exceptions = state["exceptions"]

    @classmethod
    def from_reader(cls, reader) -> "Lexicon":
        """What the parser needs of an open nltk WordNet reader."""
        by_pos: dict[str, set[str]] = {pos: set() for pos in POS}
        for lemma, offsets in reader._lemma_pos_offset_map.items():
            for pos in POS:
                if offsets.get(pos):
                    by_pos[pos].add(lemma)
        return cls({pos: frozenset(words) for pos, words in by_pos.items()},
                   {pos: dict(reader._exception_map[pos]) for pos in POS})

    def morphy(self, form: str, pos: str) -> list[str]:
        """Every base form of `form` as part of speech `pos` that WordNet lists, the form first."""
        irregular = self.exceptions[pos].get(form)
        if irregular is not None:
            candidates = [form, *irregular]
        else:
            candidates = [form] + [form[:-len(old)] + new for old, new in SUBSTITUTIONS[pos]
                                   if form.endswith(old)]
        listed = self.lemmas[pos]
        return list(dict.fromkeys(c for c in candidates if c in listed))

    def known(self, word: str, pos: Optional[str] = None) -> bool:
        """Whether WordNet has a synset for `word` (as `pos`, or as any part of speech)."""
        word = word.lower()
        return any(self.morphy(word, p) for p in ((pos,) if pos else POS))


def stamp(root: Path) -> dict:
    return files_stamp(root, format=LEXICON_FORMAT)


def open_lexicon(root: Optional[Path], lexicon_file: Path = LEXICON_FILE) -> Optional[Lexicon]:
    """The lexicon of the database at `root`: from its pickle, else built from nltk's reader
    (imported only then) and saved; None when there is no WordNet (the reader warns)."""
    if root is not None and root.is_dir():
        saved = read_stamped(lexicon_file, stamp(root))
        if isinstance(saved, Lexicon):
            return saved
    from .wordnet import default_root, wordnet  # nltk only to (re)build the pickle
    from .wordnet_reader import open_wordnet

    if root is None:
        root = default_root()
    reader = wordnet() if root == default_root() else open_wordnet(root)
    if reader is None:
        return None
    built = Lexicon.from_reader(reader)
    write_stamped(lexicon_file, stamp(root), built)
    return built


def lexicon() -> Optional[Lexicon]:
    """The process-wide lexicon, or None when no WordNet can be had."""
    global _loaded, _lexicon
    with _lock:
        if not _loaded:
            cache = provision()
            _lexicon = open_lexicon(cache / "corpora" / "wordnet" if cache is not None else None)
            _loaded = True
        return _lexicon
