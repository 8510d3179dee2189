"""What a later utterance does to the running command (thesis §5.1, §9.3).

While the robot follows a command the user may say more. The parser's readings stay as they
are; this module only decides what kind of utterance it is and what it adds:

- a **command** ("go to the kitchen") starts over;
- an **addition** describes the world the command is about ("it is behind the cone", "the
  kitchen is down the hall on the left"): its annotations join the running command's, the
  pronoun standing for the landmark of the clause being followed;
- a **correction** rejects what the robot heads to ("not that one", "not that hallway", "the
  other hydrant"), or asks it to stop or go back at once.

The phrase tables are in configs/language.yaml (`utterances`). A description with no command
running is a command, as it has always been ("the bathroom is on your left").
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Optional

from bridge.config import load_yaml
from bridge.messages import Annotations, Parse, Reject
from bridge.schema import WireError

from .annotate import behaviors
from .reading import read
from .sdc import read_sdcs
from .text import check, tokens
from .vocabulary import CONFIG_PATH, PhraseTable, Vocabulary, load


@dataclass(frozen=True)
class Running:
    """The command an utterance may add to, and what the robot does in it now (the policy's
    last `decision`: the clause, its landmark, the place the action targets or the robot stopped at)."""

    parse: Parse
    seq: int = 0                       # the last utterance folded into it (0: the command alone)
    sdc_index: int = 0
    landmark: Optional[str] = None
    place: Optional[str] = None

    def goal_label(self) -> Optional[str]:
        """The landmark being gone for: the action's, else the clause's."""
        if self.landmark:
            return self.landmark
        sdcs = self.parse.sdcs
        return sdcs[min(self.sdc_index, len(sdcs) - 1)].landmark if sdcs else None


@dataclass(frozen=True)
class Utterance:
    """An utterance's kind and what it carries, before anything is grounded."""

    kind: str                            # command | addition | correction
    control: Optional[str] = None        # correction: stop | back
    rejected: Optional[tuple] = None     # correction: the noun's tokens, () for "that one"
    pronoun: int = 0                     # addition: tokens of the subject that stand for the goal


@dataclass(frozen=True)
class _Tables:
    interjections: PhraseTable
    stop: frozenset
    back: frozenset
    refusals: frozenset
    markers: frozenset
    openers: frozenset
    pointers: frozenset
    ends: frozenset
    pronouns: PhraseTable


@lru_cache(maxsize=1)
def _tables() -> _Tables:
    data = load_yaml(CONFIG_PATH)["utterances"]

    def phrases(name):
        return frozenset(tuple(str(p).split()) for p in data[name])

    return _Tables(PhraseTable({p: p for p in data["interjections"]}), phrases("stop"), phrases("back"),
                   phrases("refusals"), frozenset(data["reject_markers"]), phrases("reject_openers"),
                   frozenset(data["pointers"]), frozenset(data["phrase_ends"]),
                   PhraseTable({p: p for p in data["pronouns"]}))


def _words(text: str, vocab: Vocabulary) -> list[list[str]]:
    """The utterance's clauses as word lists ("n't" split off as "not"), interjections dropped
    from each clause's start, clauses of nothing else dropped."""
    clauses, current = [], []
    for token in tokens(text, vocab):
        if token in ",;.!?:":
            clauses.append(current)
            current = []
        elif token.endswith("n't") and len(token) > 3:
            current.extend(["can" if token == "can't" else token[:-3], "not"])
        else:
            current.append(token)
    clauses.append(current)
    return [c for c in clauses if c]


def _without_interjections(words: list[str]) -> list[str]:
    table, i = _tables().interjections, 0
    while i < len(words) and (hit := table.match(words, i)):
        i += hit[1]
    return words[i:]


def classify(text: str, running: bool, vocabulary: Optional[Vocabulary] = None) -> Utterance:
    """The kind of `text` said while a command runs (`running`) or not. WireError naming `text`
    for text not worth reading (empty, too long, control characters)."""
    vocab = vocabulary or load()
    check(text, vocab)
    t = _tables()
    clauses = _words(text, vocab)
    whole = tuple(w for c in clauses for w in c)
    if whole in t.stop:
        return Utterance("correction", control="stop")
    bare = [_without_interjections(c) for c in clauses]
    said = [c for c in bare if c]
    if tuple(w for c in said for w in c) in t.back:
        return Utterance("correction", control="back")
    if not said or all(tuple(c) in t.refusals for c in said):
        refused = any(tuple(c) in t.refusals for c in clauses) or any(w in ("no", "nope", "wrong") for w in whole)
        return Utterance("correction", rejected=()) if refused else Utterance("command")
    rejected = [r for c in said if (r := _rejected(c, vocab)) is not None]
    if rejected:
        named = [r for r in rejected if r]
        return Utterance("correction", rejected=named[-1] if named else ())
    first = said[0]
    if vocab.verbs.match(first, 0):
        return Utterance("command")
    pronoun = t.pronouns.match(first, 0)
    if pronoun and vocab.copulas.match(first, pronoun[1]):
        return Utterance("addition", pronoun=pronoun[1])
    if running and _description(first, vocab):
        return Utterance("addition")
    return Utterance("command")


def _rejected(words: list[str], vocab: Vocabulary) -> Optional[tuple]:
    """The noun a correction clause rejects (() for "that one"), or None when the clause is no
    correction: a marker said after anything but an opener ("do not go ..." negates a verb)."""
    t = _tables()
    if tuple(words) in t.refusals:
        return ()
    marker = next((i for i, w in enumerate(words) if w in t.markers), None)
    if marker is None:
        return None
    opener = list(words[:marker])
    while opener and opener[-1] in vocab.determiners:     # "that is the wrong door", "the other hydrant"
        opener.pop()
    if opener and tuple(opener) not in t.openers:
        return None
    noun = []
    for w in words[marker + 1:]:
        if noun and (w in t.ends or w in t.markers):
            break
        if w not in t.pointers and w not in t.markers and w not in vocab.determiners:
            noun.append(w)
    return tuple(noun)


def _description(words: list[str], vocab: Vocabulary) -> bool:
    """A clause that says where something is ("the kitchen is down the hall"): a subject, then a
    copula, no verb first."""
    return any(vocab.copulas.match(words, i) for i in range(1, len(words)))


def label_of(noun: tuple, vocabulary: Optional[Vocabulary] = None) -> Optional[str]:
    """The map label a noun phrase names, read as the parser reads a landmark ("hallways" → hallway)."""
    if not noun:
        return None
    sdcs = read_sdcs("go to the " + " ".join(noun), vocabulary or load()).sdcs
    return sdcs[0].landmark if sdcs and sdcs[0].landmark else None


def read_utterance(text: str, running: Running, vocabulary: Optional[Vocabulary] = None) -> Parse:
    """The `Parse` of an addition or a correction to `running`: its command id, annotations seq
    `running.seq + 1`. WireError naming `text` when it refers to nothing the robot is doing."""
    vocab = vocabulary or load()
    utterance = classify(text, True, vocab)
    command_id, seq = running.parse.command_id, running.seq + 1
    if utterance.kind == "command":
        raise WireError("text", f"{text[:60]!r} is a new command, not an addition to {command_id!r}")
    if utterance.kind == "correction":
        return _correction(text, utterance, running, seq, vocab)
    if utterance.pronoun:
        goal = running.goal_label()
        if goal is None:
            raise WireError("text", f"{text[:60]!r}: nothing for the pronoun to stand for, the clause being "
                                    f"followed in command {command_id!r} names no landmark")
        words = [w for c in _words(text, vocab) for w in c]
        start = _without_interjections(words)
        text_read = " ".join(["the", goal] + start[utterance.pronoun:])
    else:
        text_read = text
    reading = read(text_read, command_id, vocab)
    if not reading.annotations.entities:
        raise WireError("text", f"{text[:60]!r} adds nothing the map can hold: " + "; ".join(reading.warnings))
    ann = reading.annotations
    return Parse(command_id=command_id, text=text, sdcs=reading.sdcs,
                 annotations=Annotations(command_id=command_id, entities=ann.entities, relations=ann.relations,
                                         seq=seq),
                 behaviors=behaviors(reading.sdcs, vocab), warnings=reading.warnings, kind="addition")


def _correction(text: str, utterance: Utterance, running: Running, seq: int, vocab: Vocabulary) -> Parse:
    command_id = running.parse.command_id
    empty = Annotations(command_id=command_id, seq=seq)
    if utterance.control is not None:
        return Parse(command_id=command_id, text=text, sdcs=[], annotations=empty, kind="correction",
                     control=utterance.control)
    label = label_of(utterance.rejected, vocab) or running.goal_label()
    if label is None:
        raise WireError("text", f"{text[:60]!r}: the robot is not going for a landmark in command "
                                f"{command_id!r}, so there is nothing to reject")
    if running.place is None:
        raise WireError("text", f"{text[:60]!r}: the robot has not headed anywhere yet in command {command_id!r}")
    return Parse(command_id=command_id, text=text, sdcs=[],
                 annotations=Annotations(command_id=command_id, seq=seq, reject=Reject(label, running.place)),
                 kind="correction")

