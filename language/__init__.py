"""Directions → extended spatial description clauses, annotations and behaviors.

The pure core of the language peer (thesis §3.1, §5.1, §5.2): `parse` (extended SDCs),
`read` (the wire `Parse`: SDCs, annotations, behaviors) and `similarity` (WordNet
grounding features). `language.peer` is the only module that touches Zenoh.
"""

from .reading import read
from .sdc import parse
from .word_similarity import SIMILARITY_FEATURES, relatedness, similarity

similarity_features = similarity  # the name the policy's linguistic features use (docs/contracts.md)

__all__ = ["SIMILARITY_FEATURES", "parse", "read", "relatedness", "similarity", "similarity_features"]
