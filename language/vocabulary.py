"""The phrase tables of configs/language.yaml, loaded once, as longest-match phrase tables.

Everything the parser knows about English phrasing (verbs, relations, fillers, region
words) is data (thesis §3.1, §5.1); this module only turns it into fast lookups.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Optional, Sequence

from bridge.config import config_path, load_yaml

CONFIG_PATH = config_path("language.yaml")

Tokens = Sequence[str]


class PhraseTable:
    """Token sequences → values, matched longest-first at a position in a token list."""

    def __init__(self, entries: dict[str, Any]):
        self._entries = {tuple(str(k).split()): v for k, v in entries.items()}
        self._longest = max((len(k) for k in self._entries), default=0)

    def match(self, tokens: Tokens, start: int) -> Optional[tuple[Any, int]]:
        """(value, token count) of the longest phrase starting at `start`, or None."""
        for n in range(min(self._longest, len(tokens) - start), 0, -1):
            key = tuple(tokens[start:start + n])
            if key in self._entries:
                return self._entries[key], n
        return None

    def match_end(self, tokens: Tokens) -> Optional[tuple[Any, int]]:
        """(value, token count) of the longest phrase ending the token list, or None."""
        for n in range(min(self._longest, len(tokens)), 0, -1):
            key = tuple(tokens[len(tokens) - n:])
            if key in self._entries:
                return self._entries[key], n
        return None


def _table(values) -> PhraseTable:
    return PhraseTable(values if isinstance(values, dict) else {v: v for v in values})


@dataclass(frozen=True)
class Vocabulary:
    """The language tables, one attribute per section of configs/language.yaml."""

    filler_words: frozenset[str]
    filler_prefixes: PhraseTable
    filler_suffixes: PhraseTable
    separators: PhraseTable
    rewrites: dict[str, tuple[str, ...]]
    verbs: PhraseTable
    implied_relations: dict[str, str]
    landmark_stop_verbs: frozenset[str]
    default_relation: str
    path_relations: PhraseTable
    nav_relations: PhraseTable
    path_only_relations: frozenset[str]
    preconditions: PhraseTable
    relative_markers: PhraseTable
    side_phrases: PhraseTable
    determiners: frozenset[str]
    counts: PhraseTable  # cardinals and ordinals: stripped from landmarks
    repeats: PhraseTable
    max_repeats: int
    distance_units: frozenset[str]
    region_words: frozenset[str]
    constraint_kinds: dict[str, str]
    verb_headings: dict[str, str]
    max_chars: int
    similarity: dict[str, Any]


def from_config(data: dict) -> Vocabulary:
    """Build the tables from the parsed YAML; a missing section raises KeyError naming it."""
    relations = dict(data["relations"])
    numbers = {k: int(v) for k, v in data["numbers"].items()}
    digits = {str(n): n for n in range(0, 1000)}
    return Vocabulary(
        filler_words=frozenset(data["filler_words"]),
        filler_prefixes=_table(data["filler_prefixes"]),
        filler_suffixes=_table(data["filler_suffixes"]),
        separators=_table(data["clause_separators"]),
        rewrites={k: tuple(str(v).split()) for k, v in data["rewrites"].items()},
        verbs=_table(data["verbs"]),
        implied_relations=dict(data["implied_relations"]),
        landmark_stop_verbs=frozenset(data["landmark_stop_verbs"]),
        default_relation=data["default_relation"],
        path_relations=_table({**relations, **data["path_relations"]}),
        nav_relations=_table({**relations, **data["nav_relations"]}),
        path_only_relations=frozenset(data["path_only_relations"]),
        preconditions=_table(data["preconditions"]),
        relative_markers=_table(data["relative_markers"]),
        side_phrases=_table(data["side_phrases"]),
        determiners=frozenset(data["determiners"]),
        counts=_table({**digits, **numbers, **{k: int(v) for k, v in data["ordinals"].items()}}),
        repeats=_table({**{k: int(v) for k, v in data["repeats"].items()},
                        **{f"{w} times": n for w, n in {**numbers, **digits}.items()}}),
        max_repeats=int(data["max_repeats"]),
        distance_units=frozenset(data["distance_units"]),
        region_words=frozenset(data["region_words"]),
        constraint_kinds=dict(data["constraint_kinds"]),
        verb_headings=dict(data["verb_headings"]),
        max_chars=int(data["max_chars"]),
        similarity=dict(data["similarity"]),
    )


@lru_cache(maxsize=4)
def load(path: Path = CONFIG_PATH) -> Vocabulary:
    """The vocabulary of `path` (configs/language.yaml by default), read once per process."""
    return from_config(load_yaml(path))
