"""The phrase tables of configs/language.yaml, loaded once, as longest-match phrase tables.

Everything the parser knows about English phrasing (verbs, relations, fillers, region
words, counts and units, sides, modes, constraint phrases) is data (thesis §3.1, §5.1,
Ch. 8); this module only turns it into fast lookups.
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


# Sections whose phrases are the words a misspelling is corrected to (language/spelling.py).
KEYWORD_SECTIONS = ("verbs", "relations", "nav_relations", "path_relations", "preconditions", "determiners",
                    "numbers", "ordinals", "side_phrases", "clause_separators", "distance_units", "negations",
                    "keep_verbs", "avoid_words", "modes", "copulas")


def _keywords(data: dict) -> frozenset[str]:
    words = set()
    for section in KEYWORD_SECTIONS:
        entries = data[section]
        for phrase in (entries if isinstance(entries, dict) else {e: e for e in entries}):
            words.update(w for w in str(phrase).split() if len(w) >= 3 and w.isalpha())
    return frozenset(words)


def _pairs(values: dict) -> dict[str, tuple]:
    return {k: tuple(v) for k, v in values.items()}


@dataclass(frozen=True)
class Vocabulary:
    """The language tables, one attribute per section of configs/language.yaml."""

    filler_words: frozenset[str]
    filler_prefixes: PhraseTable
    filler_suffixes: PhraseTable
    separators: PhraseTable
    clause_openers: frozenset[str]
    subordinate_markers: frozenset[str]
    rewrites: PhraseTable                 # token sequences → the tokens they are read as
    filler_phrases: PhraseTable
    compass_words: frozenset[str]
    bend_relations: frozenset[str]
    bend_words: frozenset[str]
    to_the_end: PhraseTable
    becomes: PhraseTable
    count_nouns: frozenset[str]
    letter_landmarks: dict[str, str]
    end_descriptions: PhraseTable
    turn_so_verbs: PhraseTable
    turn_so_markers: PhraseTable
    facing_phrases: PhraseTable
    other_way: PhraseTable
    in_front: PhraseTable
    remark_openers: PhraseTable
    remark_there: PhraseTable
    remark_on_the_way: PhraseTable
    remark_copulas: PhraseTable
    remark_floor_subjects: frozenset[str]
    remark_has: frozenset[str]
    floor_materials: frozenset[str]
    faced_relations: frozenset[str]
    away_from: PhraseTable
    behind_you: PhraseTable
    way_back: PhraseTable
    too_far_openers: PhraseTable
    too_far_endings: PhraseTable
    counted_down: frozenset[str]
    one_with: PhraseTable
    sought_phrases: PhraseTable
    closing_remarks: PhraseTable
    turned_onto: frozenset[str]
    listener_clauses: PhraseTable
    repeated_relations: frozenset[str]
    time_units: frozenset[str]
    repeat_unit: str
    repeated_moves: frozenset[str]
    end_modifiers: frozenset[str]
    followed_relations: frozenset[str]
    verbs: PhraseTable
    verb_modes: dict[str, str]
    implied_relations: dict[str, str]
    stop_verbs: frozenset[str]
    landmark_stop_verbs: frozenset[str]
    default_relation: str
    path_relations: PhraseTable
    nav_relations: PhraseTable
    path_only_relations: frozenset[str]
    traversal_relations: frozenset[str]
    end_of: PhraseTable
    end_words: frozenset[str]
    ends_openers: dict[str, tuple[str, ...]]
    preconditions: PhraseTable
    opening_preconditions: PhraseTable
    relative_markers: PhraseTable
    side_phrases: PhraseTable
    side_adjectives: PhraseTable
    turn_words: dict[str, str]
    copulas: PhraseTable
    intensifiers: frozenset[str]
    at_hand: PhraseTable
    listener_words: frozenset[str]
    anaphora: frozenset[str]
    determiners: frozenset[str]
    cardinals: PhraseTable
    tens: frozenset[str]
    ordinals: PhraseTable
    repeats: PhraseTable
    max_repeats: int
    distance_units: dict[str, tuple[str, float]]
    landmark_units: frozenset[str]
    counted_after: frozenset[str]
    distance_before: PhraseTable
    distance_after: PhraseTable
    distance_between: frozenset[str]
    distance_after_at_end: frozenset[str]
    degree_words: frozenset[str]
    around_degrees: float
    region_words: frozenset[str]
    modes: PhraseTable
    negations: PhraseTable
    avoid_words: PhraseTable
    keep_verbs: PhraseTable
    avoided_relations: PhraseTable
    constraint_verbs: PhraseTable
    keep_relations: PhraseTable
    constraint_relations: PhraseTable
    constraint_verbs_positive: PhraseTable
    side_keepers: frozenset[str]
    constraint_sides: dict[str, str]
    constraint_kinds: dict[str, str]
    turn_headings: dict[str, str]
    verb_headings: dict[str, str]
    keywords: frozenset[str]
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
        clause_openers=frozenset(data["clause_openers"]),
        subordinate_markers=frozenset(data["subordinate_markers"]),
        rewrites=PhraseTable({k: tuple(str(v).split()) for k, v in data["rewrites"].items()}),
        filler_phrases=_table(data["filler_phrases"]),
        compass_words=frozenset(data["compass_words"]),
        bend_relations=frozenset(data["bend_relations"]),
        bend_words=frozenset(data["bend_words"]),
        to_the_end=_table(data["to_the_end"]),
        becomes=_table(data["becomes"]),
        count_nouns=frozenset(data["count_nouns"]),
        letter_landmarks=dict(data["letter_landmarks"]),
        end_descriptions=_table(data["end_descriptions"]),
        turn_so_verbs=_table(data["turn_so_verbs"]),
        turn_so_markers=_table(data["turn_so_markers"]),
        facing_phrases=_table(data["facing_phrases"]),
        other_way=_table(data["other_way"]),
        in_front=_table(data["in_front"]),
        remark_openers=_table(data["remark_openers"]),
        remark_there=_table(data["remark_there"]),
        remark_on_the_way=_table(data["remark_on_the_way"]),
        remark_copulas=_table(data["remark_copulas"]),
        remark_floor_subjects=frozenset(data["remark_floor_subjects"]),
        remark_has=frozenset(data["remark_has"]),
        floor_materials=frozenset(data["floor_materials"]),
        faced_relations=frozenset(data["faced_relations"]),
        away_from=_table(data["away_from"]),
        behind_you=_table(data["behind_you"]),
        way_back=_table(data["way_back"]),
        too_far_openers=_table(data["too_far_openers"]),
        too_far_endings=_table(data["too_far_endings"]),
        counted_down=frozenset(data["counted_down"]),
        one_with=_table(data["one_with"]),
        sought_phrases=_table(data["sought_phrases"]),
        closing_remarks=_table(data["closing_remarks"]),
        turned_onto=frozenset(data["turned_onto"]),
        listener_clauses=_table(data["listener_clauses"]),
        repeated_relations=frozenset(data["repeated_relations"]),
        time_units=frozenset(data["time_units"]),
        repeat_unit=str(data["repeat_unit"]),
        repeated_moves=frozenset(data["repeated_moves"]),
        end_modifiers=frozenset(data["end_modifiers"]),
        followed_relations=frozenset(data["followed_relations"]),
        verbs=_table(data["verbs"]),
        verb_modes=dict(data["verb_modes"]),
        implied_relations=dict(data["implied_relations"]),
        stop_verbs=frozenset(data["stop_verbs"]),
        landmark_stop_verbs=frozenset(data["landmark_stop_verbs"]),
        default_relation=data["default_relation"],
        path_relations=_table({**relations, **data["path_relations"]}),
        nav_relations=_table({**relations, **data["nav_relations"]}),
        path_only_relations=frozenset(data["path_only_relations"]),
        traversal_relations=frozenset(data["traversal_relations"]),
        end_of=_table(data["end_of"]),
        end_words=frozenset(data["end_words"]),
        ends_openers={k: tuple(str(v).split()) for k, v in data["ends_openers"].items()},
        preconditions=_table(data["preconditions"]),
        opening_preconditions=_table(data["opening_preconditions"]),
        relative_markers=_table(data["relative_markers"]),
        side_phrases=_table(data["side_phrases"]),
        side_adjectives=_table(data["side_adjectives"]),
        turn_words=dict(data["turn_words"]),
        copulas=_table(data["copulas"]),
        intensifiers=frozenset(data["intensifiers"]),
        at_hand=_table(data["at_hand"]),
        listener_words=frozenset(data["listener_words"]),
        anaphora=frozenset(data["anaphora"]),
        determiners=frozenset(data["determiners"]),
        cardinals=_table(numbers),
        tens=frozenset(data["tens"]),
        ordinals=_table({**{k: int(v) for k, v in data["ordinals"].items()},
                         **{f"{n}{ordinal_suffix(n)}": n for n in range(1, 1000)}}),
        repeats=_table({**{k: int(v) for k, v in data["repeats"].items()},
                        **{f"{w} times": n for w, n in {**numbers, **digits}.items()}}),
        max_repeats=int(data["max_repeats"]),
        distance_units={k: (str(unit), float(factor)) for k, (unit, factor) in data["distance_units"].items()},
        landmark_units=frozenset(data["landmark_units"]),
        counted_after=frozenset(data["counted_after"]),
        distance_before=_table(data["distance_before"]),
        distance_after=_table(data["distance_after"]),
        distance_between=frozenset(data["distance_between"]),
        distance_after_at_end=frozenset(data["distance_after_at_end"]),
        degree_words=frozenset(data["degree_words"]),
        around_degrees=float(data["around_degrees"]),
        region_words=frozenset(data["region_words"]),
        modes=_table(data["modes"]),
        negations=_table(data["negations"]),
        avoid_words=_table(data["avoid_words"]),
        keep_verbs=_table(data["keep_verbs"]),
        avoided_relations=_table(data["avoided_relations"]),
        constraint_verbs=_table(data["constraint_verbs"]),
        keep_relations=_table(_pairs(data["keep_relations"])),
        constraint_relations=_table(data["constraint_relations"]),
        constraint_verbs_positive=_table(data["constraint_verbs_positive"]),
        side_keepers=frozenset(data["side_keepers"]),
        constraint_sides=dict(data["constraint_sides"]),
        constraint_kinds=dict(data["constraint_kinds"]),
        turn_headings=dict(data["turn_headings"]),
        verb_headings=dict(data["verb_headings"]),
        keywords=_keywords(data),
        max_chars=int(data["max_chars"]),
        similarity=dict(data["similarity"]),
    )


def ordinal_suffix(n: int) -> str:
    """The English ordinal suffix of n (1st, 2nd, 3rd, 4th, 11th, 21st)."""
    if n % 100 in (11, 12, 13):
        return "th"
    return {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")


@lru_cache(maxsize=4)
def load(path: Path = CONFIG_PATH) -> Vocabulary:
    """The vocabulary of `path` (configs/language.yaml by default), read once per process."""
    return from_config(load_yaml(path))
