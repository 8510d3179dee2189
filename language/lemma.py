"""Singular lemmas of nouns, so "the doors" names the landmark "door" (§3.1).

WordNet's morphology (morphy) when WordNet is available; English suffix rules otherwise.
"""

from __future__ import annotations

from functools import lru_cache

from .lexicon import lexicon


def _rule_singular(word: str) -> str:
    if len(word) <= 3 or word.endswith(("ss", "us", "is")):
        return word
    if word.endswith("ies"):
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes", "sses", "zes")):
        return word[:-2]
    return word[:-1] if word.endswith("s") else word


@lru_cache(maxsize=8192)
def singular(word: str) -> str:
    """The singular form of the noun `word` ("stairs" → "stair", "couches" → "couch")."""
    lex = lexicon()
    if lex is None:
        return _rule_singular(word)
    forms = [f for f in lex.morphy(word, "n") if f != word]  # every candidate, not just the first
    known = bool(forms) or lex.known(word, "n")
    if forms:
        return min(forms, key=len)
    return word if known or not word.endswith("s") else _rule_singular(word)
