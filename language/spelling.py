"""Small spelling errors in the words the parser keys on ("trun left", "teh second door").

A token is corrected only when WordNet does not know it as an English word and exactly one
word of the phrase tables (verbs, relations, determiners, numbers, sides, ...) is one edit
away: two letters swapped for any word of three letters or more, one letter added, dropped
or changed for four or more. Landmark words are never touched (a word WordNet knows, or one
with no keyword that near, stays as written: "flurbometer"). Without WordNet nothing is
corrected, since a real noun cannot then be told from a misspelling.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Optional

from .vocabulary import Vocabulary
from .lexicon import lexicon

_LETTERS = "abcdefghijklmnopqrstuvwxyz"


def corrected(tokens: list[str], vocab: Vocabulary) -> tuple[list[str], list[str]]:
    """The tokens with misspelt keywords replaced, and a note for each replacement."""
    if lexicon() is None:
        return tokens, []
    out, notes = [], []
    for token in tokens:
        fix = _correction(token, vocab.keywords)
        if fix is not None:
            notes.append(f"read {token!r} as {fix!r}")
        out.append(fix or token)
    return out, notes


@lru_cache(maxsize=8192)
def _correction(token: str, keywords: frozenset[str]) -> Optional[str]:
    if len(token) < 3 or not token.isalpha() or token in keywords or _known(token):
        return None
    swaps = {token[:i] + token[i + 1] + token[i] + token[i + 2:] for i in range(len(token) - 1)} & keywords
    if swaps:
        return next(iter(swaps)) if len(swaps) == 1 else None
    if len(token) < 4:
        return None
    edits = ({token[:i] + token[i + 1:] for i in range(len(token))}
             | {token[:i] + c + token[i:] for i in range(len(token) + 1) for c in _LETTERS}
             | {token[:i] + c + token[i + 1:] for i in range(len(token)) for c in _LETTERS}) & keywords
    return next(iter(edits)) if len(edits) == 1 else None


def _known(word: str) -> bool:
    return lexicon().known(word)
