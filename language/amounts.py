"""Numbers, ordinals and distances as people say them ("the 2nd door", "twenty five feet",
"two blocks"; docs/contracts.md, "What a clause carries").

Metric distances become metres (feet and yards converted, two decimals); counted ones
(blocks, segments, intersections, halls, doors, places) stay counts of what is passed.
"""

from __future__ import annotations

import re
from typing import Optional, Sequence

from bridge.messages import Distance

from .vocabulary import Vocabulary

_NUMBER = re.compile(r"\d+(?:\.\d+)?$")
ARTICLES = frozenset(("a", "an"))


def number_at(words: Sequence[str], i: int, vocab: Vocabulary) -> Optional[tuple[float, int]]:
    """(value, tokens) of the cardinal at `i`: digits, "twenty five", "a couple of"; else None."""
    if i >= len(words):
        return None
    if _NUMBER.match(words[i]):
        return float(words[i]), 1
    got = vocab.cardinals.match(words, i)
    if got is None:
        return None
    value, n = got
    if words[i + n - 1] in vocab.tens and (unit := vocab.cardinals.match(words, i + n)) and unit[1] == 1 \
            and 1 <= unit[0] <= 9:
        return float(value + unit[0]), n + 1
    return float(value), n


def ordinal_at(words: Sequence[str], i: int, vocab: Vocabulary) -> Optional[tuple[int, int]]:
    """(ordinal, tokens) at `i` ("second", "3rd", "last" = -1, "next" = 1), unless it starts a
    relation ("next to")."""
    got = vocab.ordinals.match(words, i)
    if got is None or vocab.nav_relations.match(words, i) or vocab.path_relations.match(words, i):
        return None
    return got


def distance_at(words: Sequence[str], i: int, vocab: Vocabulary) -> Optional[tuple[Distance, int]]:
    """(distance, tokens) of a count and its unit at `i` ("5 meters", "two more blocks", "a
    block"), else None.
    "a"/"an" counts one only before a unit that is never a landmark ("a block", not "a hall")."""
    unit = None
    got = number_at(words, i, vocab)   # "a few steps" is a count, before "a" is one
    if got is not None and i + got[1] < len(words):
        value, n = got
        if words[i + n] in vocab.distance_between and i + n + 1 < len(words):  # "two more blocks"
            n += 1
        unit = vocab.distance_units.get(words[i + n])
    if unit is None:
        if i >= len(words) or words[i] not in ARTICLES:
            return None
        value, n = 1.0, 1
        unit = vocab.distance_units.get(words[i + 1]) if i + 1 < len(words) else None
        if unit is None or unit[0] in vocab.landmark_units:
            return None
    name, factor = unit
    if value <= 0:
        return None
    metres = name == "m"
    return Distance(round(value * factor, 2) if metres else value, name), n + 1


def duration_at(words: Sequence[str], i: int, vocab: Vocabulary) -> int:
    """Tokens of a count of time at `i` ("5 minutes", "a minute"), else 0."""
    got = number_at(words, i, vocab) or ((1.0, 1) if i < len(words) and words[i] in ARTICLES else None)
    if got is None or i + got[1] >= len(words) or words[i + got[1]] not in vocab.time_units:
        return 0
    return got[1] + 1


def degrees_at(words: Sequence[str], i: int, vocab: Vocabulary) -> Optional[tuple[float, int]]:
    """(angle, tokens) of "90 degrees" at `i`, else None."""
    got = number_at(words, i, vocab)
    if got is None or i + got[1] >= len(words) or words[i + got[1]] not in vocab.degree_words:
        return None
    return got[0], got[1] + 1
