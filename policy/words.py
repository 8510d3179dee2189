"""Word overlap of a described landmark and a label, modifiers included (thesis §3.4 linguistic features).

People name halls by what covers them: "the blue-tiled hall", "the hallway with the brick
floor", "the grassy hall"; perception labels them "blue tile floor", "red brick floor",
"grass floor". The language package's similarity (§5.3) scores such a pair on its head nouns
(hall ~ floor is a part-whole pair whatever the colour) and a character ratio, so two floors of
different colours look nearly alike. This score counts the content words the two share once
each word is reduced to its root forms (WordNet morphology and derivations: "tiled" → tile,
"grassy" → grass; suffix rules without WordNet), as a Dice overlap in [0, 1]: 0.67 for "the
blue-tiled hall" against "blue tile floor", 0 against "red brick floor".
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path
from typing import Optional

from language import lemma
from language.lemma import singular
from language.wordnet import LOOKUP_LOCK, wordnet
from language.wordnet_memo import remembered

_WORD = re.compile(r"[a-z]+")
STOPWORDS = frozenset("a an the of with and or on in at to by that is its which".split())
SUFFIXES = ("ed", "en", "y", "ing", "s")     # "bricked", "wooden", "stony", "tiling": root ≥ 3 letters


def content_words(phrase: str) -> list[str]:
    """The phrase's words, lowercase, hyphens and underscores split, function words dropped."""
    return [w for w in _WORD.findall(phrase.lower().replace("_", " ")) if w not in STOPWORDS]


@lru_cache(maxsize=8192)
@remembered(Path(lemma.__file__))
def root_forms(word: str) -> frozenset[str]:
    """The word and the roots it may be built on: singular, inflection stems, derivations
    (remembered across processes: language/wordnet_memo.py)."""
    forms = {word, singular(word)}
    forms |= {word[:-len(s)] for s in SUFFIXES if word.endswith(s) and len(word) - len(s) >= 3}
    wn = wordnet()
    if wn is not None:
        with LOOKUP_LOCK:
            for pos in "nva":
                forms.update(wn._morphy(word, pos))
            for synset in wn.synsets(word):
                for lemma in synset.lemmas():
                    if lemma.name() == word:
                        forms.update(d.name() for d in lemma.derivationally_related_forms() + lemma.pertainyms())
    return frozenset(forms)


@lru_cache(maxsize=65536)
def word_overlap(phrase: Optional[str], label: str) -> float:
    """Dice overlap of the two phrases' content words, a word matching another when their root
    forms meet (each word matched at most once)."""
    if phrase is None:
        return 0.0
    a, b = content_words(phrase), content_words(label)
    if not a or not b:
        return 0.0
    free = [root_forms(w) for w in b]
    shared = 0
    for word in a:
        forms = root_forms(word)
        hit = next((i for i, other in enumerate(free) if other and forms & other), None)
        if hit is not None:
            free[hit] = frozenset()
            shared += 1
    return 2.0 * shared / (len(a) + len(b))
