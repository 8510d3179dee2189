"""Directions → extended spatial description clauses, annotations and behaviors.

The pure core of the language peer (thesis §3.1, §5.1, §5.2): `parse` (extended SDCs),
`read` (the wire `Parse`: SDCs, annotations, behaviors) and `similarity` (WordNet
grounding features). `language.peer` is the only module that touches Zenoh.

The similarity names are imported on first use: they need nltk's WordNet reader, which takes
seconds to import and open, and reading a direction does not (language/lexicon.py).
"""

from .reading import read
from .sdc import parse

_SIMILARITY = {"SIMILARITY_FEATURES": "SIMILARITY_FEATURES", "relatedness": "relatedness",
               "similarity": "similarity",
               "similarity_features": "similarity"}  # the name the policy's features use (contracts.md)


def __getattr__(name: str):
    if name in _SIMILARITY:
        from . import word_similarity
        return getattr(word_similarity, _SIMILARITY[name])
    raise AttributeError(f"module 'language' has no attribute {name!r}")


__all__ = ["SIMILARITY_FEATURES", "parse", "read", "relatedness", "similarity", "similarity_features"]
