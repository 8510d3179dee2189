"""Directions → extended spatial description clauses (thesis §3.1 Eq. 3.6, §5.1 Table 5.2, Ch. 8).

A direction is cut into sentences and clauses (punctuation, "and", "then", "but"; "while",
"without", "staying ..." open a clause of their own), and each clause is read left to right as

    [precondition] verb [precondition] [relation] landmark [[that is] nav_relation nav_landmark]

keeping what people add (docs/contracts.md, "What a clause carries"): a distance and a mode
anywhere in it, an ordinal and a side on its landmark, a heading when it turns with no
landmark. A description ("the bathroom is on your left", "the lab is the second door") sends
the robot to what it describes. A clause that only constrains the path or sets a mode
("stay left of the building", "don't go into the kitchen", "quickly") is joined to a clause
that moves: the one it is said with, else the next, else the one before (`_attach`; the
Tactical Behavior Specification of thesis Fig. 8.3). Every phrase is looked up, longest first,
in configs/language.yaml; a landmark is whatever noun phrase stands there, its modifiers
kept ("blue tiled hall"), "the picture of a fish" read as "fish picture", its head
lemmatized, so it need not be in any vocabulary. What cannot be placed is named in warnings.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Optional

from bridge.messages import (MAX_CONSTRAINTS, MAX_DISTANCE_M, MAX_ORDINAL, MAX_VERIFICATIONS, SDC, Distance,
                             PathConstraint, Verification)

from . import amounts
from . import text as text_mod
from .annotate import kind_of
from .lemma import singular
from .spelling import corrected
from .vocabulary import Vocabulary, load, ordinal_suffix

Tokens = list[str]
OPPOSITE = {"left": "right", "right": "left"}

# Where a clause that only constrains the path goes (module docstring).
WITH_CLAUSE = "with clause"   # "..., staying left of X": the clause before in its sentence, else the next
NEXT = "next"                 # "stay left of X; go to Y": the next clause, else the one before
BEFORE = "before"             # "go to Y, but avoid X": the clause before
REMARK = "remark"             # "you'll pass a couch": the clause before, when it says where it ends


@dataclass
class Reading:
    """The SDCs of a direction and what the parser had to drop or could not represent."""

    sdcs: list[SDC] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


@dataclass
class Clause:
    words: Tokens
    sentence: int
    opener: Optional[str] = None   # the separator that started it ("but")


@dataclass
class NounPhrase:
    label: Optional[str] = None
    ordinal: Optional[int] = None
    side: Optional[str] = None
    nav_relation: Optional[str] = None
    nav_landmark: Optional[str] = None
    turn: Optional[str] = None     # "the second left" names a turn, not a thing


@dataclass
class Extras:
    """What a clause says besides its SDC: said anywhere in it, given to its main SDC."""

    mode: Optional[str] = None
    distance: Optional[Distance] = None
    side: Optional[str] = None
    constraints: list[PathConstraint] = field(default_factory=list)
    verifications: list[Verification] = field(default_factory=list)


@dataclass
class Piece:
    """One clause's reading: the SDCs it moves by, or only constraints, a mode or a remark for
    another. A remark keeps the clause it reads as (`instead`) for when nothing before it says
    where it ends."""

    sdcs: list[SDC]
    extras: Extras
    attach: str
    sentence: int
    instead: list["Piece"] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)   # the warnings of reading it as `instead`


def read_sdcs(direction: str, vocabulary: Optional[Vocabulary] = None) -> Reading:
    """The extended SDCs of `direction` in order; raises WireError on input not worth parsing."""
    vocab = vocabulary or load()
    direction = text_mod.check(direction, vocab)
    reading = Reading()
    tokens, notes = corrected(text_mod.tokens(direction, vocab), vocab)
    reading.warnings.extend(notes)
    reader = _Reader(vocab, reading.warnings)
    tokens = reader.facing_turns(tokens)
    pieces = [p for clause in split_clauses(tokens, vocab) for p in reader.pieces(clause)]
    reading.sdcs = reader.attach(pieces)
    if not reading.sdcs:
        reading.warnings.append(
            f"no direction recognized in {_excerpt(direction)!r}: nothing to follow "
            "(directions are English, e.g. 'go to the kitchen')")
    return reading


def parse(direction: str) -> list[SDC]:
    """`language.parse`: the ordered extended SDCs of a direction (§3.1, §5.1)."""
    return read_sdcs(direction).sdcs


def split_clauses(tokens: Tokens, vocab: Vocabulary) -> list[Clause]:
    """Cut at clause punctuation and separators ("and", "then", "but"); sentences end at . ; ! ? :
    A clause opener ("while", "without", "staying") starts a clause and stays in it."""
    clauses = [Clause([], 0)]

    def cut(sentence: int, opener: Optional[str] = None) -> None:
        if clauses[-1].words:
            clauses.append(Clause([], sentence, opener))
        else:
            clauses[-1].sentence, clauses[-1].opener = sentence, opener or clauses[-1].opener

    i = 0
    while i < len(tokens):
        token = tokens[i]
        if token in text_mod.SENTENCE_END:
            cut(clauses[-1].sentence + 1)
            i += 1
        elif token in text_mod.CLAUSE_PUNCTUATION:
            # ", which is across from ..." stays with its landmark (", that's it" does not);
            # "if you reach X, you've gone too far" is one clause
            relative = _relative_after(tokens, i + 1, vocab) and not vocab.closing_remarks.match(tokens, i + 1)
            if not relative and not _bound_goes_on(clauses[-1].words, tokens, i + 1, vocab):
                cut(clauses[-1].sentence)
            i += 1
        elif (sep := vocab.separators.match(tokens, i)) and not _bound_goes_on(clauses[-1].words, tokens, i, vocab):
            cut(clauses[-1].sentence, sep[0])
            i += sep[1]
        else:
            if token in vocab.clause_openers:
                cut(clauses[-1].sentence)
            clauses[-1].words.append(token)
            i += 1
    return [c for c in clauses if c.words]


def _bound_goes_on(clause: Tokens, tokens: Tokens, i: int, vocab: Vocabulary) -> bool:
    """"if you reach the stairs, (then) you've gone too far" is one clause: its ending starts at `i`."""
    return bool(vocab.too_far_openers.match(clause, 0) and vocab.too_far_endings.match(tokens, i))


def _relative_after(tokens: Tokens, i: int, vocab: Vocabulary) -> bool:
    """A relative clause opens at `i` ("which is", "that is located"; a bare "that" may open anything)."""
    marker = vocab.relative_markers.match(tokens, i)
    return marker is not None and (marker[1] > 1 or tokens[i] != "that")


class _Reader:
    """Reads the clauses of one direction; remembers the last landmark for "it", "the next one"."""

    def __init__(self, vocab: Vocabulary, warnings: list[str]):
        self.vocab = vocab
        self.warnings = warnings
        self.last_landmark: Optional[str] = None
        self.last_followed: Optional[str] = None   # the last hall or floor gone along: what "it" ends
        self.turned_around = False                 # the last clause read turned around
        self.last_move: Optional[tuple[SDC, int]] = None   # the last clause's last SDC, and its sentence

    # ------------------------------------------------------------ clauses into pieces

    def pieces(self, clause: Clause) -> list[Piece]:
        """The pieces of one clause: a remark, or leading constraints, then the SDCs of the rest."""
        closing = self.vocab.closing_remarks.match(clause.words, 0)
        if closing and closing[1] == len(clause.words):   # "..., that's it"
            return []
        remark = self._remark(clause.words)
        if remark is None:
            return self._read_pieces(clause)
        kept, self.warnings = self.warnings, []
        try:
            read = self._read_pieces(clause)
        finally:
            notes, self.warnings = self.warnings, kept
        return [Piece([], Extras(verifications=[remark]), REMARK, clause.sentence, instead=read, notes=notes)]

    def _read_pieces(self, clause: Clause) -> list[Piece]:
        words, extras, subordinate = self.clean(clause.words)
        attach = WITH_CLAUSE if subordinate else BEFORE if clause.opener in ("but", "but then") else NEXT
        if bound := self._too_far(words):
            return [Piece([], Extras(constraints=[bound]), BEFORE, clause.sentence)]
        if clause.opener == "and" and (again := self._passed_again(words, clause.sentence)):
            words = again   # "go past the tree and the bench"
        out: list[Piece] = []
        while words and (got := self._constraint(words)):
            out.append(Piece([], Extras(constraints=[got[0]]), attach, clause.sentence))
            words = words[got[1]:]
        sdcs = self._clause(words, extras) if words else []
        if not words and not out and extras.distance:  # "then two more blocks": a move of its own
            sdcs = [SDC("go", distance=extras.distance)]
        if sdcs:
            for sdc in sdcs:
                sdc.mode = sdc.mode or extras.mode
            out.append(Piece(sdcs, Extras(), attach, clause.sentence))
        elif extras.mode or extras.distance or extras.constraints:
            if out:
                out[0].extras.mode, out[0].extras.distance = extras.mode, extras.distance
                out[0].extras.constraints.extend(extras.constraints)
            else:
                out.append(Piece([], extras, WITH_CLAUSE, clause.sentence))
        for sdc in sdcs:
            if sdc.landmark:
                self.last_landmark = sdc.landmark
        if sdcs:
            self.turned_around = sdcs[-1].verb == "turn around"
            self.last_move = (sdcs[-1], clause.sentence)
        return out

    def _passed_again(self, words: Tokens, sentence: int) -> Optional[Tokens]:
        """A landmark alone after "and" in the sentence of a clause that passes one ("go past the
        tree and the bench"): the words of passing it the same way; None otherwise."""
        if self.last_move is None:
            return None
        sdc, said = self.last_move
        if said != sentence or sdc.relation not in self.vocab.repeated_relations or self._starts_clause(words, 0):
            return None
        np, end = self._phrase_quietly(words, 0)
        if np.label is None or np.turn or end != len(words):
            return None
        return [*sdc.verb.split(), *sdc.relation.split(), *words]

    def _too_far(self, words: Tokens) -> Optional[PathConstraint]:
        """"if you reach the stairs you've gone too far": the path stops short of the stairs."""
        vocab = self.vocab
        opener, ending = vocab.too_far_openers.match(words, 0), vocab.too_far_endings.match_end(words)
        if not opener or not ending:
            return None
        named = words[:len(words) - ending[1]]
        np, end = self._noun_phrase(named, opener[1])
        if np.label is None or end != len(named):
            return None
        return PathConstraint(ending[0], np.label, None, True)

    def attach(self, pieces: list[Piece]) -> list[SDC]:
        """Join each constraint-only piece to a piece that moves (module docstring); with none
        that moves, they make one SDC of their own."""
        pieces = _remarks_placed(pieces, self.warnings)
        moving = [i for i, p in enumerate(pieces) if p.sdcs]
        if not moving:
            if not pieces:
                return []
            alone = SDC("go")
            for p in pieces:
                self._give(p.extras, alone)
            return [alone]
        for i, p in enumerate(pieces):
            if p.sdcs:
                continue
            before = [j for j in moving if j < i]
            after = [j for j in moving if j > i]
            same = [j for j in before if pieces[j].sentence == p.sentence]
            if p.attach == WITH_CLAUSE and same:
                self._give(p.extras, pieces[same[-1]].sdcs[-1])
            elif p.attach in (BEFORE, REMARK) and before:
                self._give(p.extras, pieces[before[-1]].sdcs[-1])
            elif after:
                self._give(p.extras, pieces[after[0]].sdcs[0])
            else:
                self._give(p.extras, pieces[before[-1]].sdcs[-1])
        return [sdc for p in pieces for sdc in p.sdcs]

    def _give(self, extras: Extras, sdc: SDC) -> None:
        room = MAX_CONSTRAINTS - len(sdc.constraints)
        if len(extras.constraints) > room:
            self.warnings.append(f"more than {MAX_CONSTRAINTS} path constraints on one clause; "
                                 f"{len(extras.constraints) - room} ignored")
        sdc.constraints.extend(extras.constraints[:max(room, 0)])
        room = MAX_VERIFICATIONS - len(sdc.verifications)
        if len(extras.verifications) > room:
            self.warnings.append(f"more than {MAX_VERIFICATIONS} remarks on one clause; "
                                 f"{len(extras.verifications) - room} ignored")
        sdc.verifications.extend(extras.verifications[:max(room, 0)])
        for name in ("mode", "distance"):
            given, had = getattr(extras, name), getattr(sdc, name)
            if given is not None and had not in (None, given):
                self.warnings.append(f"second {name} {_said(given)!r} for one clause; kept {_said(had)!r}")
            setattr(sdc, name, had or given)

    # ------------------------------------------------------------ remarks and turns for facing

    def facing_turns(self, tokens: Tokens) -> Tokens:
        """A turn said with what it is for, as the `face` it asks: "turn so that the lamp is on your
        right" → "face the lamp on your right", "turn so you are looking down the hall" → "face the
        hall"; "turn (around) so you face the other way" → "turn around"."""
        vocab = self.vocab
        out: Tokens = []
        i = 0
        while i < len(tokens):
            verb = vocab.turn_so_verbs.match(tokens, i)
            so = vocab.turn_so_markers.match(tokens, i + verb[1]) if verb else None
            said = self._facing(tokens, i + verb[1] + so[1]) if so else None
            if said is None:
                out.append(tokens[i])
                i += 1
                continue
            out.extend(said[0])
            i = said[1]
        return out

    def _facing(self, tokens: Tokens, k: int) -> Optional[tuple[Tokens, int]]:
        """What to say instead of "turn so ..." whose purpose starts at `k`, and where it ends; None
        when the words after "so" do not say where to face."""
        vocab = self.vocab
        if face := vocab.facing_phrases.match(tokens, k):
            j = k + face[1]
            if other := vocab.other_way.match(tokens, j):
                return ["turn", "around"], j + other[1]
            return ["face"], j
        for m in range(k + 1, len(tokens)):
            if tokens[m] in text_mod.CLAUSE_PUNCTUATION or vocab.separators.match(tokens, m):
                return None
            if cop := vocab.copulas.match(tokens, m):   # "the lamp is on your right", "... is in front of you"
                j = m + cop[1]
                if side := vocab.side_phrases.match(tokens, j):
                    return ["face", *tokens[k:m], *tokens[j:j + side[1]]], j + side[1]
                if ahead := vocab.in_front.match(tokens, j):
                    return ["face", *tokens[k:m]], j + ahead[1]
                if behind := vocab.behind_you.match(tokens, j):
                    return ["face", "away", "from", *tokens[k:m]], j + behind[1]
                return None
        return None

    def _remark(self, words: Tokens) -> Optional[Verification]:
        """The verification a remark says ("you'll pass a couch on your right", "there is a lamp
        on your left along the way", "the floor there is concrete", "that hall has blue tiles",
        "the lamp should be on your left", "you are at position 4"), else None."""
        vocab = self.vocab
        words, on_the_way = _cut(words, vocab.remark_on_the_way)
        if there := vocab.remark_there.match(words, 0):
            return self._verified("past", words[there[1]:]) if on_the_way else None
        plain = [w for w in words if w not in vocab.filler_words]
        for said in (words, plain):
            if got := vocab.remark_openers.match(said, 0):
                return self._verified("past" if on_the_way else got[0], said[got[1]:])
        has = next((k for k, w in enumerate(plain) if w in vocab.remark_has), None)
        if has and plain[has - 1] in vocab.region_words:   # "that hall has blue tiles"
            return self._had(plain[has + 1:])
        subject, j = self._phrase_quietly(plain, 0)
        if subject.label is None:
            return None
        if cop := vocab.remark_copulas.match(plain, j):   # "the lamp should be on your right"
            return self._verified("at", plain[:j] + plain[j + cop[1]:])
        floor_word = subject.label.split()[-1]
        if floor_word in vocab.remark_floor_subjects and (cop := vocab.copulas.match(plain, j)):
            floor, end = self._phrase_quietly(plain, j + cop[1])   # "the floor there is concrete"
            if floor.label is None or end < len(plain):
                return None
            named = floor.label.split()[-1] in vocab.region_words
            return Verification("in", floor.label if named else f"{floor.label} {floor_word}")
        return None

    def _verified(self, relation: str, words: Tokens) -> Optional[Verification]:
        """The verification of `relation` on the noun phrase `words` says, with its side; of a
        hall "with" something, what it has (`_had`). None unless the words are only that."""
        vocab = self.vocab
        while cut := (vocab.in_front.match_end(words) or vocab.at_hand.match_end(words)):
            words = words[:-cut[1]]
        if relation == "at" and (one := vocab.one_with.match(words, 0)):   # "it's the one with the red door"
            thing, i = self._phrase_quietly(words, one[1])
            side = self._side_at(words, i)
            if thing.label is None or i + (side[1] if side else 0) < len(words):
                return None
            return Verification("at", thing.label, side[0] if side else thing.side)
        np, i = self._phrase_quietly(words, 0)
        if np.label is None or np.turn or (np.ordinal is not None and relation == "at"
                                            and np.label.split()[0] not in vocab.count_nouns):
            return None   # "it is the second door": where to go, not a remark
        if i < len(words) and words[i] == "with":
            return self._had(words[i + 1:])
        side = self._side_at(words, i)
        if i + (side[1] if side else 0) < len(words):
            return None
        return Verification(relation, np.label, side[0] if side else np.side)

    def _had(self, words: Tokens) -> Optional[Verification]:
        """What a hall has ("with the fish picture", "has blue tiles"): its floor (`in`) when it is a
        region or a floor material, else a thing passed on the way (`past`)."""
        vocab = self.vocab
        thing, i = self._phrase_quietly(words, 0)
        side = self._side_at(words, i)
        if thing.label is None or i + (side[1] if side else 0) < len(words):
            return None
        floor = thing.label.split()[-1] in vocab.floor_materials or kind_of(thing.label, vocab) == "region"
        return Verification("in" if floor else "past", thing.label, side[0] if side else thing.side)

    def _phrase_quietly(self, words: Tokens, i: int) -> tuple[NounPhrase, int]:
        """`_noun_phrase` with its warnings dropped, for a reading that may be discarded."""
        kept, self.warnings = self.warnings, []
        try:
            return self._noun_phrase(words, i)
        finally:
            self.warnings = kept

    # ------------------------------------------------------------ cleaning a clause

    def clean(self, clause: Tokens) -> tuple[Tokens, Extras, bool]:
        """Drop filler and politeness; take out the mode, an angle and a distance.
        Returns the words left, what was taken out, and whether the clause is subordinate
        ("while ...", "without ...", a gerund: it goes with the clause it is said with)."""
        vocab = self.vocab
        words = list(clause)
        subordinate = False
        while words and words[0] in vocab.subordinate_markers:
            words, subordinate = words[1:], True
        extras = Extras()
        words = self._modes([t for t in words if t not in vocab.filler_words], extras)
        words = self._rephrased(words)
        words = self._trim(words)
        if words and (words[0] in vocab.clause_openers or words[0].endswith("ing")):
            subordinate = True
        words = self._ends(words)
        words = self._degrees(words)
        words = self._distances(words, extras)
        return words, extras, subordinate

    def _rephrased(self, words: Tokens) -> Tokens:
        """Phrases read as plainer ones: "all the way" dropped, "as far as you can" → "to the end",
        "the floor turns to brick" → "the brick floor", "where it meets another hall" (what the end
        looks like) ends the clause, and "around the corner" dropped with a warning (a bend in the
        path, not something to go around)."""
        vocab = self.vocab
        out: Tokens = []
        i = 0
        while i < len(words):
            if got := vocab.filler_phrases.match(words, i):
                i += got[1]
            elif got := vocab.to_the_end.match(words, i):
                out.extend(["to", "the", "end"])
                i += got[1]
            elif (got := vocab.becomes.match(words, i)) and i > 0 and words[i - 1] in vocab.region_words:
                np, end = self._noun_phrase(words, i + got[1])
                if np.label is None:
                    out.append(words[i])
                    i += 1
                    continue
                named = words[i + got[1]:end]
                out[-1:] = named if named[-1] in vocab.region_words else [*named, words[i - 1]]
                i = end
            elif out and vocab.end_descriptions.match(words, i):   # "... the hall where it meets another hall"
                break
            elif words[i] in vocab.bend_relations and (bend := self._bend(words, i + 1)):
                self.warnings.append(f"{' '.join(words[i:bend])!r} says how the path bends; ignored")
                i = bend
            else:
                out.append(words[i])
                i += 1
        return out

    def _bend(self, words: Tokens, k: int) -> int:
        """The end of "the corner" at `k` when a bend word ends that noun phrase, else 0."""
        while k < len(words) and words[k] in self.vocab.determiners:
            k += 1
        return k + 1 if k < len(words) and words[k] in self.vocab.bend_words else 0

    def _trim(self, words: Tokens) -> Tokens:
        vocab = self.vocab
        while cut := vocab.filler_prefixes.match(words, 0):
            words = words[cut[1]:]
        while cut := vocab.filler_suffixes.match_end(words):
            words = words[:-cut[1]]
        return words

    def _modes(self, words: Tokens, extras: Extras) -> Tokens:
        """Thesis Ch. 8 navigation modes, said anywhere ("navigate covertly to", "as fast as you can")."""
        kept: Tokens = []
        i = 0
        while i < len(words):
            got = self.vocab.modes.match(words, i)
            if got is None:
                kept.append(words[i])
                i += 1
                continue
            self._set_mode(extras, got[0], " ".join(words[i:i + got[1]]))
            i += got[1]
        return kept

    def _set_mode(self, extras: Extras, mode: str, said: str) -> None:
        if extras.mode not in (None, mode):
            self.warnings.append(f"mode {said!r} after {extras.mode!r} in one clause; kept {extras.mode!r}")
        extras.mode = extras.mode or mode

    def _ends(self, words: Tokens) -> Tokens:
        """"until the hall ends" → "until the end of the hall" (and "when ..." → "at the end of");
        "until you reach the end", with nothing named, is "until it ends": the end of what was
        gone down ("it" read by `_noun_phrase`)."""
        vocab = self.vocab
        until = next((k for k, w in enumerate(words[:-2]) if vocab.ends_openers.get(w, ())[:1] == ("until",)), None)
        if until is not None and words[-1] in vocab.end_words and words[-2] in vocab.determiners \
                and (self.last_followed or any((got := vocab.path_relations.match(words, j)) and
                                               got[0] in vocab.followed_relations for j in range(until))):
            return [*words, "of", "it"]
        for k, word in enumerate(words):
            if word not in vocab.end_words:
                continue
            said = k - 1 if k > 0 and words[k - 1] in vocab.end_modifiers else k   # "it dead-ends"
            for o in range(said - 2, -1, -1):
                between = words[o + 1:said]
                if words[o] in vocab.ends_openers and any(w not in vocab.determiners for w in between) \
                        and not vocab.verbs.match(words, o + 1) and "you" not in between:
                    return words[:o] + list(vocab.ends_openers[words[o]]) + between + words[k + 1:]
        return words

    def _degrees(self, words: Tokens) -> Tokens:
        """"turn 90 degrees to the left" → "turn to the left"; 180 degrees turn around."""
        for i in range(len(words)):
            if got := amounts.degrees_at(words, i, self.vocab):
                around = ["around"] if abs(got[0] - self.vocab.around_degrees) < 1e-9 else []
                return words[:i] + around + self._degrees(words[i + got[1]:])
        return words

    def _distances(self, words: Tokens, extras: Extras) -> Tokens:
        """Take out "for about 10 feet", "two blocks", "three doors down" into the distance; a
        count of landmarks after "past" or "through" stays (the N-th one passed)."""
        vocab = self.vocab
        kept: Tokens = []
        i = 0
        while i < len(words):
            if spent := amounts.duration_at(words, i, vocab):   # "for about 5 minutes"
                while cut := vocab.distance_before.match_end(kept):
                    kept = kept[:-cut[1]]
                self.warnings.append(f"time {' '.join(words[i:i + spent])!r} says no distance; ignored")
                i += spent
                continue
            got = amounts.distance_at(words, i, vocab)
            before = [w for w in kept if w not in vocab.determiners]
            if got is None or (got[0].unit in vocab.landmark_units and before and before[-1] in vocab.counted_after):
                kept.append(words[i])
                i += 1
                continue
            distance, end = got[0], i + got[1]
            while cut := vocab.distance_before.match_end(kept):
                kept = kept[:-cut[1]]
            while cut := vocab.distance_after.match(words, end):
                end += cut[1]
            if end == len(words) - 1 and words[end] in vocab.distance_after_at_end:
                end += 1
            said = " ".join(words[i:end])
            if distance.value > MAX_DISTANCE_M:
                self.warnings.append(f"distance {said!r} is more than {MAX_DISTANCE_M:g}; ignored")
            elif extras.distance is not None:
                self.warnings.append(f"second distance {said!r} in one clause; ignored")
            else:
                extras.distance = distance
            i = end
        return kept

    # ------------------------------------------------------------ path constraints

    def _constraint(self, words: Tokens) -> Optional[tuple[PathConstraint, int]]:
        """A path constraint at the start of `words` and its length (thesis Ch. 8): "don't go
        into X", "avoid X", "without passing X", "stay left of X", "keep X on your left",
        "go around X", "along the wall"; None when the words do not start one."""
        vocab = self.vocab
        if neg := (vocab.negations.match(words, 0) or (("without", 1) if words[0] == "without" else None)):
            return self._avoided(words, neg[1], None)
        if avoid := vocab.avoid_words.match(words, 0):
            return self._avoided(words, avoid[1], "near")
        if keep := vocab.keep_verbs.match(words, 0):
            k = keep[1]
            if got := vocab.keep_relations.match(words, k):
                (relation, negated), k = got[0], k + got[1]
                np, end = self._noun_phrase(words, k)
                if np.label is None:
                    return None
                return PathConstraint(relation, np.label, vocab.constraint_sides.get(relation), bool(negated)), end
            return self._kept_on(words, k)
        if words[0] in vocab.side_keepers:
            return self._kept_on(words, 1)
        k = 0
        if verb := (vocab.constraint_verbs_positive.match(words, 0)):
            relation, k = verb[0], verb[1]
        else:
            if verb := vocab.verbs.match(words, 0):
                k = verb[1]
            got = vocab.constraint_relations.match(words, k)
            if got is None:
                return None
            relation, k = got[0], k + got[1]
        np, end = self._noun_phrase(words, k)
        if np.label is None or (relation == "along" and kind_of(np.label, vocab) == "region"):
            return None   # along a hall is "down" it
        return PathConstraint(relation, np.label), end

    def _avoided(self, words: Tokens, k: int, default: Optional[str]) -> Optional[tuple[PathConstraint, int]]:
        """What the path must not do after a negation at `k`: [verb] [relation] landmark."""
        vocab = self.vocab
        relation = default
        if verb := vocab.constraint_verbs.match(words, k):
            relation, k = verb[0] or relation, k + verb[1]
        if got := vocab.avoided_relations.match(words, k):
            relation, k = got[0], k + got[1]
        if relation is None:
            return None
        np, end = self._noun_phrase(words, k)
        if np.label is None and k == len(words) and relation != default and self.last_landmark:
            return PathConstraint(relation, self.last_landmark, None, True), k   # "... but don't go in": the one just named
        if np.label is None:
            return None
        return PathConstraint(relation, np.label, None, True), end

    def _kept_on(self, words: Tokens, k: int) -> Optional[tuple[PathConstraint, int]]:
        """"keep the building on your left": the path passes the building on its right."""
        np, end = self._noun_phrase(words, k)
        side = self._side_at(words, end)
        if np.label is None or side is None:
            return None
        other = OPPOSITE[side[0]]
        return PathConstraint(f"{other} of", np.label, other, False), end + side[1]

    # ------------------------------------------------------------ one clause

    def _clause(self, words: Tokens, extras: Extras) -> list[SDC]:
        """The SDCs of one clause: usually one; a precondition or a second path relation adds one."""
        vocab = self.vocab
        if not words:
            return []
        repeat, repeated = 1, False
        if (rep := vocab.repeats.match_end(words)) and rep[1] < len(words):
            words, repeat, repeated = words[:-rep[1]], rep[0], True
            if repeat > vocab.max_repeats:
                self.warnings.append(f"repeat count {repeat} is more than {vocab.max_repeats}; following once")
                repeat, repeated = 1, False
        if (side := self._side_at(words, 0)) and side[1] < len(words):  # "on your left you will see X"
            extras.side, words = side[0], self._trim(words[side[1]:])
        words = self._described(words) or words
        if back := vocab.way_back.match(words, 0):
            return self._way_back(words[back[1]:], extras)
        out: list[SDC] = []
        verb = implied = None
        i = 0
        opening = vocab.opening_preconditions.match(words, 0)
        if not _precondition_at(words, 0, vocab) and not opening and (got := self._verb(words)):
            verb, i = got
            said = " ".join(words[:i])
            implied = vocab.implied_relations.get(said)
            if mode := vocab.verb_modes.get(said):
                self._set_mode(extras, mode, said)
        if verb is not None and i < len(words) and words[i] in vocab.compass_words:
            self.warnings.append(f"compass direction {words[i]!r} is not known on the map; ignored")
            words = words[:i] + words[i + 1:]
        relation = None
        if verb is not None and (away := vocab.away_from.match(words, i)):
            if verb == "face":   # "face away from the sofa"
                relation, i = "away from", i + away[1]
            else:                # "walk away from the sofa": a move that avoids it
                np, end = self._noun_phrase(words, i + away[1])
                if np.label is None:
                    self.warnings.append(f"{' '.join(words[i:end])!r} names nothing to keep away from; ignored")
                else:
                    extras.constraints.append(PathConstraint("near", np.label, None, True))
                words, implied = words[:i] + words[end:], None
        pre = _precondition_at(words, i, vocab) or (opening if i == 0 else None)
        if pre and implied:  # "stop at the printer": "at" is the verb's own relation
            relation, i, pre = pre[0], i + pre[1], None
        if pre:
            pre_relation, j = self._end_of(pre[0], words, i + pre[1])
            landmark, i = self._landmark_phrase(words, j, extras, ending=pre_relation == "at the end of")
            if landmark.label:
                out.append(self._sdc("go", pre_relation, landmark))
            if verb is None:  # "at the elevator turn left": the rest is the clause proper
                return out + self._clause(words[i:], extras)
        if relation is None and verb in vocab.turn_headings and i < len(words) and words[i] in vocab.turned_onto:
            relation, i = "to", i + 1   # "make a right on Oak Ave"
        if relation is None:
            table = vocab.nav_relations if " ".join(words[:i]) in vocab.stop_verbs else vocab.path_relations
            if got := table.match(words, i):
                relation, i = got[0], i + got[1]
        relation, i = self._end_of(relation, words, i)
        landmark, i = self._landmark_phrase(words, i, extras, relation in vocab.traversal_relations,
                                            ending=relation == "at the end of")
        if verb == "face" and relation in vocab.faced_relations:   # "face down the hall": face the hall
            relation = implied
        if landmark.turn:  # "take the second left"
            verb, relation, implied = landmark.turn, None, None
        if landmark.label is None and relation is not None:
            self.warnings.append(f"relation {relation!r} has no landmark in {' '.join(words)!r}; ignored")
            relation = None
        if verb is None and relation is None:
            self.warnings.append(f"clause {' '.join(words)!r} has no verb or spatial relation; ignored")
            return out
        if implied and landmark.label is None:  # "stop", "enter": nothing to do without a landmark
            self.warnings.append(f"{' '.join(words)!r} names no landmark; ignored")
            return out
        if landmark.label is not None and relation is None:
            relation = implied or vocab.default_relation
        main = self._sdc(verb or "go", relation, landmark)
        main.side = main.side or extras.side
        if repeated and main.verb in vocab.repeated_moves and landmark.label is None and extras.distance is None:
            extras.distance, repeat = Distance(float(repeat), vocab.repeat_unit), 1   # "walk forward twice"
        self._give(extras, main)
        self.last_landmark = main.landmark or self.last_landmark   # "follow the hall until it ends"
        if main.landmark and main.relation in vocab.followed_relations:
            self.last_followed = main.landmark
        out.extend([main] + [dataclasses.replace(main, constraints=list(main.constraints)) for _ in range(repeat - 1)])
        while i < len(words):
            if got := self._constraint(words[i:]):  # "go to the car around the building"
                self._give(Extras(constraints=[got[0]]), main)
                i += got[1]
                continue
            notes: list[str] = []
            rest = self._clause_quietly(words[i:], notes) if self._starts_clause(words, i) else []
            if rest:  # "head down the hall to the lab": a second path relation, a second SDC
                out.extend(rest)
                self.warnings.extend(notes)
            else:
                self.warnings.append(f"words {' '.join(words[i:])!r} were not understood; ignored")
            break
        return out

    def _way_back(self, rest: Tokens, extras: Extras) -> list[SDC]:
        """"go back the way you came [to the lobby]": a turn around, then the rest as a move; right
        after a turn around, that same turn."""
        moves = self._clause(["go", *rest], extras) if rest or extras.distance else []
        if self.turned_around:
            return moves or [SDC("go")]
        turn = self._sdc("turn around", None, NounPhrase())
        if not moves:
            self._give(extras, turn)
        return [turn, *moves]

    def _clause_quietly(self, words: Tokens, notes: list[str]) -> list[SDC]:
        """`_clause` with its warnings kept in `notes`, for a reading that may be discarded."""
        kept, self.warnings = self.warnings, notes
        try:
            return self._clause(words, Extras())
        finally:
            self.warnings = kept

    def _described(self, words: Tokens) -> Optional[Tokens]:
        """A description as the clause it asks for: "the bathroom is on your left" → "stop at the
        bathroom on your left"; "the lab is the second door" → "stop the second door"."""
        vocab = self.vocab
        if vocab.verbs.match(words, 0) or _precondition_at(words, 0, vocab) or vocab.path_relations.match(words, 0):
            return None
        if cop := vocab.copulas.match(words, 0):
            return ["stop", *self._predicate(words[cop[1]:])]
        subject, said = self._noun_phrase(words, 0)
        sought = vocab.sought_phrases.match(words, said)   # "the room you are looking for is ..."
        j = said + (sought[1] if sought else 0)
        cop = vocab.copulas.match(words, j)
        pronoun = said > 0 and " ".join(words[:said]) in vocab.anaphora   # "it is the last door": nothing before it
        if (subject.label is None and not pronoun) or cop is None:
            return None
        predicate = self._predicate(words[j + cop[1]:])
        if len(predicate) >= 2 and predicate[0] in vocab.count_nouns \
                and (count := amounts.number_at(predicate, 1, vocab)) and count[1] + 1 == len(predicate):
            return ["stop", "at", f"{int(count[0])}{ordinal_suffix(int(count[0]))}", *words[:said]]   # "the chair is number 4"
        if predicate and (predicate[0] in vocab.determiners or amounts.ordinal_at(predicate, 0, vocab)
                          or amounts.number_at(predicate, 0, vocab)):
            self.last_landmark = subject.label or self.last_landmark  # "the kitchen is the one on the left"
            return ["stop", *predicate]
        return ["stop", "at", *words[:said], *predicate]

    def _predicate(self, words: Tokens) -> Tokens:
        """What follows a copula, without "right" in "right there" and without "there" itself."""
        vocab = self.vocab
        while words and words[0] in vocab.intensifiers:
            words = words[1:]
        return [] if (here := vocab.at_hand.match(words, 0)) and here[1] == len(words) else words

    def _starts_clause(self, words: Tokens, i: int) -> bool:
        """A verb, a precondition or a path relation can start a clause; a nested navigation
        relation ("the door near the desk behind the stairs") cannot."""
        vocab = self.vocab
        relation = vocab.path_relations.match(words, i)
        return bool(vocab.verbs.match(words, i) or _precondition_at(words, i, vocab)
                    or (relation and relation[0] in vocab.path_only_relations))

    def _end_of(self, relation: Optional[str], words: Tokens, j: int) -> tuple[Optional[str], int]:
        """"to the end of the hall" → ("at the end of", after "end of")."""
        if relation != "to":
            return relation, j
        k = j
        while k < len(words) and words[k] in self.vocab.determiners:
            k += 1
        if got := self.vocab.end_of.match(words, k):
            return "at the end of", k + got[1]
        return relation, j

    def _sdc(self, verb: str, relation: Optional[str], np: NounPhrase) -> SDC:
        ordinal = np.ordinal
        if ordinal is not None and ordinal > MAX_ORDINAL:
            self.warnings.append(f"ordinal {ordinal} is more than {MAX_ORDINAL}; ignored")
            ordinal = None
        heading = self.vocab.turn_headings.get(verb) if np.label is None else None
        return SDC(verb, relation, np.label, np.nav_relation, np.nav_landmark,
                   ordinal=ordinal, side=np.side, heading=heading)

    # ------------------------------------------------------------ landmarks

    def _verb(self, words: Tokens) -> Optional[tuple[str, int]]:
        """The verb phrase at the start; a turn phrase ending in a side that is the adjective of
        a noun gives way to its verb ("take the right hallway": take, not "take the right")."""
        vocab = self.vocab
        got = vocab.verbs.match(words, 0)
        if got and got[1] > 1 and vocab.side_adjectives.match(words, got[1] - 1) and got[1] < len(words) \
                and not self._ends_noun_phrase(words, got[1], False) and words[got[1]] not in vocab.determiners:
            return vocab.verbs.match(words[:got[1] - 1], 0) or got
        if got and got[1] > 1 and words[got[1] - 1] in vocab.turned_onto and got[1] < len(words) \
                and not self._starts_clause(words, got[1]):   # "walk on Main Street": walk, on it
            return vocab.verbs.match(words[:got[1] - 1], 0) or got
        return got

    def _landmark_phrase(self, words: Tokens, i: int, extras: Extras, traversing: bool = False,
                         ending: bool = False) -> tuple[NounPhrase, int]:
        """Landmark noun phrase at `i` with its side, navigation relation and landmark (§5.1).
        After a relation that traverses it, a path relation goes on along the path instead.
        `ending`: it is what ends ("until it ends": "it" is the last hall or floor followed)."""
        vocab = self.vocab
        np, i = self._noun_phrase(words, i, ending)
        if np.label is None:
            return np, i
        if np.ordinal is not None and i < len(words) and words[i] in vocab.counted_down \
                and (i + 1 == len(words) or self._side_at(words, i + 1)):   # "the third door down"
            i += 1
        if side := self._side_at(words, i):
            np.side, i = side[0], i + side[1]
        if ahead := vocab.in_front.match(words, i):   # "the restrooms straight ahead": where it is, seen
            i += ahead[1]
        if i + 1 < len(words) and words[i] in vocab.intensifiers and vocab.nav_relations.match(words, i + 1):
            i += 1   # "the door right after the fountain"
        start = i
        if marker := vocab.relative_markers.match(words, i):
            i += marker[1]
        nav = vocab.nav_relations.match(words, i)
        if nav is None or (nav[0] in vocab.path_only_relations and i == start):
            return np, start
        onward = vocab.path_relations.match(words, i)
        if traversing and i == start and onward and onward[0] in vocab.path_only_relations:
            return np, start
        relation, j = self._end_of(nav[0], words, i + nav[1])
        other, j = self._noun_phrase(words, j)
        if other.label is None or other.turn:
            return np, start
        if vocab.constraint_relations.match(words, i) and kind_of(other.label, vocab) != "region":
            return np, start   # "the barrel along the wall": a path constraint, read after it
        if relation == "with" and (side := self._side_at(words, j)):  # "the hall with the windows on your left"
            other_side = OPPOSITE[side[0]]
            extras.constraints.append(PathConstraint(f"{other_side} of", other.label, other_side, False))
            return np, j + side[1]
        for name, value in (("ordinal", other.ordinal), ("side", other.side)):
            if value is not None:
                self.warnings.append(f"{name} {value!r} of the navigation landmark {other.label!r} "
                                     "is not part of an SDC; ignored")
        np.nav_relation, np.nav_landmark = relation, other.label
        if np.side is None and (side := self._side_at(words, j)):  # "the door after the fountain on the left"
            np.side, j = side[0], j + side[1]
        return np, j

    def _noun_phrase(self, words: Tokens, i: int, ending: bool = False) -> tuple[NounPhrase, int]:
        """The noun phrase at `i`: determiners dropped, counts, ordinals and sides taken out,
        modifiers kept, head lemmatized; "it" and "the third" stand for the last landmark."""
        vocab = self.vocab
        np = NounPhrase()
        count = None
        while i < len(words):
            if got := amounts.number_at(words, i, vocab):
                count, i = int(got[0]), i + got[1]
            elif words[i] in vocab.determiners:
                i += 1
            elif got := amounts.ordinal_at(words, i, vocab):
                np.ordinal, i = got[0], i + got[1]
            elif (got := vocab.side_adjectives.match(words, i)) and i + got[1] < len(words) \
                    and not self._ends_noun_phrase(words, i + got[1], False):
                np.side, i = got[0], i + got[1]
            else:
                break
        if count is not None and np.ordinal in (None, 1):  # "past two doors", "the first two offices"
            np.ordinal = count
        start = i
        while i < len(words) and not self._ends_noun_phrase(words, i, i > start):
            i += 1
        label = self._label(words[start:i]) if i > start else None
        if label in vocab.anaphora and ending and self.last_followed:
            label = self.last_followed
        elif label in vocab.anaphora or (label is None and np.ordinal is not None):
            label = self.last_landmark
        if label in vocab.listener_words:
            label = None
        if np.side is not None and f"{np.side} {label}" in vocab.turn_words:   # "the first right turn"
            np.turn, np.side, label = vocab.turn_words[f"{np.side} {label}"], None, None
        elif label in vocab.turn_words:
            np.turn, label = vocab.turn_words[label], None
        if label in vocab.end_words:
            self.warnings.append("'the end' of nothing named is no landmark; ignored")
            label = None
        np.label = label
        return np, i

    def _label(self, noun: Tokens) -> str:
        """The landmark label: head singular; "picture of a fish" → "fish picture"."""
        if len(noun) == 1 and noun[0] in self.vocab.letter_landmarks:   # "a T"
            return self.vocab.letter_landmarks[noun[0]]
        noun = noun[:-1] + [singular(noun[-1])]
        if "of" in noun[1:-1]:
            k = noun.index("of")
            owner = [w for w in noun[k + 1:] if w not in self.vocab.determiners]
            if owner:
                return " ".join(owner + noun[:k - 1] + [singular(noun[k - 1])])
        return " ".join(noun)

    def _side_at(self, words: Tokens, i: int) -> Optional[tuple[str, int]]:
        """A side phrase at `i` ("on your left") unless a longer relation starts there ("to the left of")."""
        side = self.vocab.side_phrases.match(words, i)
        longer = self.vocab.nav_relations.match(words, i)
        return side if side and not (longer and longer[1] > side[1]) else None

    def _ends_noun_phrase(self, words: Tokens, i: int, after_first: bool) -> bool:
        """A relation, relative clause, precondition, side or copula ends it; so do a verb (a missing
        comma) and the listener ("you") after its first word."""
        vocab = self.vocab
        if (vocab.nav_relations.match(words, i) or vocab.path_relations.match(words, i)
                or vocab.relative_markers.match(words, i) or vocab.preconditions.match(words, i)
                or self._side_at(words, i) or vocab.copulas.match(words, i)
                or vocab.constraint_relations.match(words, i)):
            return True
        if not after_first:   # "go straight 2 blocks turn left": a verb phrase names no landmark
            return bool((verb := vocab.verbs.match(words, i)) and verb[1] > 1)
        if words[i] in vocab.listener_words or vocab.listener_clauses.match(words, i):        # "the first door you see": what follows is about the listener
            return True
        if vocab.in_front.match(words, i) or (words[i] in vocab.intensifiers and i + 1 < len(words)
                                              and vocab.nav_relations.match(words, i + 1)):
            return True   # "the restrooms straight ahead", "the door right after the fountain"
        verb = vocab.verbs.match(words, i)
        return bool(verb) and (verb[1] > 1 or words[i] in vocab.landmark_stop_verbs)


def _remarks_placed(pieces: list[Piece], warnings: list[str]) -> list[Piece]:
    """Each remark confirms the clause before it when that clause says where it ends (a landmark, a
    distance, a count or a turn); otherwise the remark is what says how far ("go straight ahead.
    You'll pass two offices") and is read as the clause it says."""
    out: list[Piece] = []
    for p in pieces:
        if p.attach != REMARK:
            out.append(p)
            continue
        before = next((q for q in reversed(out) if q.sdcs), None)
        last = before.sdcs[-1] if before else None
        ends = last is not None and bool(last.landmark or last.distance or last.heading or last.ordinal)
        out.extend([p] if ends else p.instead)
        warnings.extend([] if ends else p.notes)
    return out


def _cut(words: Tokens, table) -> tuple[Tokens, bool]:
    """`words` without the phrases of `table`, and whether any was there."""
    out: Tokens = []
    found = False
    i = 0
    while i < len(words):
        if got := table.match(words, i):
            found, i = True, i + got[1]
        else:
            out.append(words[i])
            i += 1
    return out, found


def _precondition_at(words: Tokens, i: int, vocab: Vocabulary):
    """A precondition phrase at `i` ("at", "when you reach") unless a longer relation starts there."""
    pre = vocab.preconditions.match(words, i)
    rel = vocab.path_relations.match(words, i)
    return pre if pre and (not rel or pre[1] >= rel[1]) else None


def _said(value) -> str:
    return f"{value.value:g} {value.unit}" if isinstance(value, Distance) else str(value)


def _excerpt(direction: str, limit: int = 60) -> str:
    flat = " ".join(direction.split())
    return flat if len(flat) <= limit else flat[:limit] + "…"
