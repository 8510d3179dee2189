"""Directions → extended spatial description clauses (thesis §3.1 Eq. 3.6, §5.1 Table 5.2).

A direction is a sequence of clauses (split on punctuation and on "and"/"then"); each
clause is read left to right as

    [precondition] verb [precondition] [relation] landmark [[that is] nav_relation nav_landmark]

with every phrase looked up, longest first, in the tables of configs/language.yaml.
A landmark is whatever noun phrase stands there, determiners and counts removed and its
head lemmatized, so a landmark need not be in any vocabulary.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

from bridge.messages import SDC

from . import text as text_mod
from .lemma import singular
from .vocabulary import Vocabulary, load

Tokens = list[str]


@dataclass
class Reading:
    """The SDCs of a direction and what the parser had to drop or could not represent."""

    sdcs: list[SDC] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


@dataclass
class _Landmark:
    label: Optional[str] = None
    nav_relation: Optional[str] = None
    nav_landmark: Optional[str] = None


def read_sdcs(direction: str, vocabulary: Optional[Vocabulary] = None) -> Reading:
    """The extended SDCs of `direction` in order; raises WireError on input not worth parsing."""
    vocab = vocabulary or load()
    direction = text_mod.check(direction, vocab)
    reading = Reading()
    for clause in split_clauses(text_mod.tokens(direction, vocab), vocab):
        reading.sdcs.extend(_clause(clean(clause, vocab, reading.warnings), vocab, reading.warnings))
    if not reading.sdcs:
        reading.warnings.append(
            f"no direction recognized in {_excerpt(direction)!r}: nothing to follow "
            "(directions are English, e.g. 'go to the kitchen')")
    return reading


def parse(direction: str) -> list[SDC]:
    """`language.parse`: the ordered extended SDCs of a direction (§3.1, §5.1)."""
    return read_sdcs(direction).sdcs


def split_clauses(tokens: Tokens, vocab: Vocabulary) -> list[Tokens]:
    """Cut at clause punctuation and separators ("and", "then", "and then")."""
    clauses: list[Tokens] = [[]]
    i = 0
    while i < len(tokens):
        cut = vocab.separators.match(tokens, i)
        if tokens[i] in text_mod.CLAUSE_PUNCTUATION or cut:
            clauses.append([])
            i += cut[1] if cut else 1
            continue
        clauses[-1].append(tokens[i])
        i += 1
    return [c for c in clauses if c]


def clean(clause: Tokens, vocab: Vocabulary, warnings: list[str]) -> Tokens:
    """Drop filler and politeness, and distances (which an SDC cannot hold)."""
    words = [t for t in clause if t not in vocab.filler_words]
    while cut := vocab.filler_prefixes.match(words, 0):
        words = words[cut[1]:]
    while cut := vocab.filler_suffixes.match_end(words):
        words = words[:-cut[1]]
    kept: Tokens = []
    i = 0
    while i < len(words):
        count = vocab.counts.match(words, i)
        if count and i + count[1] < len(words) and words[i + count[1]] in vocab.distance_units:
            end = i + count[1] + 1
            if kept and kept[-1] == "for":
                kept.pop()
            warnings.append(f"distance {' '.join(words[i:end])!r} is not part of an SDC; ignored")
            i = end
            continue
        kept.append(words[i])
        i += 1
    return kept


def _clause(words: Tokens, vocab: Vocabulary, warnings: list[str]) -> list[SDC]:
    """The SDCs of one clause: usually one; a precondition or a second path relation adds one."""
    if not words:
        return []
    repeat = 1
    if (rep := vocab.repeats.match_end(words)) and rep[1] < len(words):
        words, repeat = words[:-rep[1]], rep[0]
        if repeat > vocab.max_repeats:
            warnings.append(f"repeat count {repeat} is more than {vocab.max_repeats}; following once")
            repeat = 1
    out: list[SDC] = []
    verb = implied = None
    i = 0
    if not _precondition_at(words, 0, vocab):
        if got := vocab.verbs.match(words, 0):
            verb, i = got[0], got[1]
            implied = vocab.implied_relations.get(" ".join(words[:i]))
    relation = None
    pre = _precondition_at(words, i, vocab)
    if pre and implied and pre[1] == 1:  # "stop at the printer": "at" is the verb's own relation
        relation, i, pre = implied, i + 1, None
    if pre:
        landmark, i = _landmark_phrase(words, i + pre[1], vocab, warnings)
        if landmark.label:
            out.append(SDC("go", pre[0], landmark.label, landmark.nav_relation, landmark.nav_landmark))
        if verb is None:  # "at the elevator turn left": the rest is the clause proper
            return out + _clause(words[i:], vocab, warnings)
    if relation is None and (got := vocab.path_relations.match(words, i)):
        relation, i = got[0], i + got[1]
    landmark, i = _landmark_phrase(words, i, vocab, warnings)
    if landmark.label is None and relation is not None:
        warnings.append(f"relation {relation!r} has no landmark in {' '.join(words)!r}; ignored")
        relation = None
    if verb is None and relation is None:
        warnings.append(f"clause {' '.join(words)!r} has no verb or spatial relation; ignored")
        return out
    if implied and landmark.label is None:  # "stop", "enter": nothing to do without a landmark
        warnings.append(f"{' '.join(words)!r} names no landmark; ignored")
        return out
    if landmark.label is not None and relation is None:
        relation = implied or vocab.default_relation
    out.extend(SDC(verb or "go", relation, landmark.label, landmark.nav_relation, landmark.nav_landmark)
               for _ in range(repeat))
    if i < len(words):  # "head down the hall to the lab": a second path relation, a second SDC
        notes: list[str] = []
        rest = _clause(words[i:], vocab, notes) if _starts_clause(words, i, vocab) else []
        if rest:
            out.extend(rest)
            warnings.extend(notes)
        else:
            warnings.append(f"words {' '.join(words[i:])!r} were not understood; ignored")
    return out


def _starts_clause(words: Tokens, i: int, vocab: Vocabulary) -> bool:
    """A verb, a precondition or a path relation can start a clause; a nested navigation
    relation ("the door near the desk behind the stairs") cannot."""
    relation = vocab.path_relations.match(words, i)
    return bool(vocab.verbs.match(words, i) or _precondition_at(words, i, vocab)
                or (relation and relation[0] in vocab.path_only_relations))


def _precondition_at(words: Tokens, i: int, vocab: Vocabulary):
    """A precondition phrase at `i` ("at", "when you reach") unless a longer relation starts there."""
    pre = vocab.preconditions.match(words, i)
    rel = vocab.path_relations.match(words, i)
    return pre if pre and (not rel or pre[1] >= rel[1]) else None


def _landmark_phrase(words: Tokens, i: int, vocab: Vocabulary,
                     warnings: list[str]) -> tuple[_Landmark, int]:
    """Landmark noun phrase at `i`, with its navigation relation and landmark (§5.1)."""
    label, i = _noun_phrase(words, i, vocab, warnings)
    if label is None:
        return _Landmark(), i
    if side := vocab.side_phrases.match(words, i):
        warnings.append(f"side {' '.join(words[i:i + side[1]])!r} of {label!r} is not part of an SDC; ignored")
        i += side[1]
    start = i
    if marker := vocab.relative_markers.match(words, i):
        i += marker[1]
    nav = vocab.nav_relations.match(words, i)
    if nav is None or (nav[0] in vocab.path_only_relations and i == start):
        return _Landmark(label), start
    nav_label, j = _noun_phrase(words, i + nav[1], vocab, warnings)
    if nav_label is None:
        return _Landmark(label), start
    return _Landmark(label, nav[0], nav_label), j


def _noun_phrase(words: Tokens, i: int, vocab: Vocabulary,
                 warnings: list[str]) -> tuple[Optional[str], int]:
    """The head noun phrase at `i`: determiners and counts dropped, head lemmatized."""
    while i < len(words):
        if words[i] in vocab.determiners:
            i += 1
        elif count := vocab.counts.match(words, i):
            if i + count[1] < len(words):
                warnings.append(f"count {' '.join(words[i:i + count[1]])!r} is not part of an SDC; ignored")
            i += count[1]
        else:
            break
    start = i
    while i < len(words) and not _ends_noun_phrase(words, i, vocab, i > start):
        i += 1
    if i == start:
        return None, i
    noun = words[start:i]
    return " ".join(noun[:-1] + [singular(noun[-1])]), i


def _ends_noun_phrase(words: Tokens, i: int, vocab: Vocabulary, after_first: bool) -> bool:
    """A relation, relative clause or precondition ends it; so does a verb (a missing comma)."""
    if (vocab.nav_relations.match(words, i) or vocab.path_relations.match(words, i)
            or vocab.relative_markers.match(words, i) or vocab.preconditions.match(words, i)
            or vocab.side_phrases.match(words, i)):
        return True
    if not after_first:
        return False
    verb = vocab.verbs.match(words, i)
    return bool(verb) and (verb[1] > 1 or words[i] in vocab.landmark_stop_verbs)


def _excerpt(direction: str, limit: int = 60) -> str:
    flat = " ".join(direction.split())
    return flat if len(flat) <= limit else flat[:limit] + "…"
