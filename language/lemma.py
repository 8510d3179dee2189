"""Singular lemmas of nouns, so "the doors" names the landmark "door" (§3.1).

WordNet's morphology (morphy) when WordNet is available; English suffix rules otherwise.
"""

from __future__ import annotations

from functools import lru_cache

from .wordnet import LOOKUP_LOCK, wordnet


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
    wn = wordnet()
    if wn is None:
        return _rule_singular(word)
    with LOOKUP_LOCK:
        forms = [f for f in wn._morphy(word, "n") if f != word]  # every candidate, not just the first
        known = bool(forms) or bool(wn.synsets(word, "n"))
    if forms:
        return min(forms, key=len)
    return word if known or not word.endswith("s") else _rule_singular(word)
