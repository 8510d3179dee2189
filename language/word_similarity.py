"""Grounding similarity between a direction's word and a perception label (thesis §5.3).

The user says "couch", perception says "sofa"; the policy and the mapper's grounding need
to know how likely the two name the same thing. `similarity(phrase, label)` is a feature
vector in [0, 1], laid out as `SIMILARITY_FEATURES`, from string matching and WordNet
(synonymy, path and Wu-Palmer similarity, hypernymy, part-whole, and gloss mentions as a
co-occurrence cue: a microwave's gloss says "kitchen"). Without WordNet the WordNet
features are 0 and the `wordnet` feature says so. Results are cached per process, and the
WordNet features across processes (language/wordnet_memo.py).
"""

from __future__ import annotations

import difflib
import re
from functools import lru_cache
from pathlib import Path
from typing import Optional

from . import lemma
from .lemma import singular
from .vocabulary import Vocabulary, load
from .wordnet import LOOKUP_LOCK, wordnet
from .wordnet_memo import remembered

SIMILARITY_FEATURES: tuple[str, ...] = (
    "exact",          # same words, ignoring case, spacing and underscores
    "lemma",          # same after singular lemmas, spaces ignored ("trash cans" = "trashcan")
    "compound",       # one names a part of the other's compound ("trash" ~ "trash can")
    "char",           # character-sequence similarity (difflib ratio)
    "synonym",        # a shared WordNet synset ("sofa" ~ "couch")
    "path",           # WordNet path similarity, best sense pair
    "wup",            # WordNet Wu-Palmer similarity, best sense pair
    "hypernymy",      # one is a kind of the other: 1 / hypernym distance
    "part_whole",     # a part/member/substance relation ("bathroom" has a "toilet")
    "gloss_mention",  # one's gloss names the other ("microwave: kitchen appliance ...")
    "gloss_overlap",  # Dice overlap of the two glosses' content words
    "wordnet",        # 1 when both phrases were found in WordNet, else the WordNet features are 0
)
_WORD = re.compile(r"[^\W_]+")   # letters and digits of any script: every wire label has one (bridge/names.py)
_STOPWORDS = frozenset(
    "a an the of or and to in on for with by from as at is it its that this which who used "
    "usually especially often something someone one any some such into out up".split())


def _words(phrase: str) -> list[str]:
    return _WORD.findall(phrase.lower().replace("_", " "))


def _lemma_words(phrase: str) -> list[str]:
    words = _words(phrase)
    return words[:-1] + [singular(words[-1])] if words else []


def _synsets(phrase: str, wn) -> list:
    """Noun senses of a phrase, most frequent first: the compound lemma, its closed form, a
    split of a closed compound ("trashcan" → "trash_can"), else the head word."""
    words = _lemma_words(phrase)
    if not words:
        return []
    joined = "".join(words)
    candidates = ["_".join(words), joined, *(f"{joined[:k]}_{joined[k:]}" for k in range(3, len(joined) - 2))]
    for lemma in candidates:
        found = wn.synsets(lemma, "n")
        if found:
            return found
    return wn.synsets(words[-1], "n") if len(words) > 1 else []


def _gloss_words(synset) -> set[str]:
    text = " ".join([synset.definition(), *synset.examples()])
    return {singular(w) for w in _words(text) if w not in _STOPWORDS and len(w) > 2}


def _names(synset) -> set[str]:
    return {name.lower().replace("_", " ") for name in synset.lemma_names()}


def _hypernym_distance(a, b) -> Optional[int]:
    """Steps from `a` up to its ancestor `b`, or None."""
    for ancestor, distance in a.hypernym_distances():
        if ancestor == b and distance > 0:
            return distance
    return None


def _parts(synset) -> set:
    related = (synset.part_meronyms() + synset.member_meronyms() + synset.substance_meronyms()
               + synset.part_holonyms() + synset.member_holonyms() + synset.substance_holonyms())
    return set(related)


def _string_features(phrase: str, label: str) -> dict[str, float]:
    a, b = " ".join(_words(phrase)), " ".join(_words(label))
    la, lb = _lemma_words(phrase), _lemma_words(label)
    ca, cb = "".join(la), "".join(lb)
    shared = set(la) & set(lb)
    compound = len(shared) / min(len(set(la)), len(set(lb))) if la and lb else 0.0
    if ca and cb and ca != cb and min(len(ca), len(cb)) >= 3 and (
            ca.startswith(cb) or ca.endswith(cb) or cb.startswith(ca) or cb.endswith(ca)):
        compound = 1.0
    return {
        "exact": float(bool(a) and a == b),
        "lemma": float(bool(ca) and ca == cb),
        "compound": compound if ca != cb else 0.0,
        "char": difflib.SequenceMatcher(None, ca, cb).ratio() if ca and cb else 0.0,
    }


def _wordnet_features(phrase: str, label: str, wn, max_senses: int) -> dict[str, float]:
    every_a, every_b = _synsets(phrase, wn), _synsets(label, wn)
    if not every_a or not every_b:
        return {}
    # Synonymy over every sense ("lift" is an elevator in its 8th); the graded features
    # over the most frequent senses only, lest rare senses relate everything.
    sa, sb = every_a[:max_senses], every_b[:max_senses]
    names_a = set().union(*(_names(s) for s in sa)) | {" ".join(_lemma_words(phrase))}
    names_b = set().union(*(_names(s) for s in sb)) | {" ".join(_lemma_words(label))}
    f = {"synonym": float(bool(set(every_a) & set(every_b))), "wordnet": 1.0}
    f["path"] = max((x.path_similarity(y) or 0.0) for x in sa for y in sb)
    f["wup"] = max((x.wup_similarity(y) or 0.0) for x in sa for y in sb)
    distances = [d for x in sa for y in sb for d in (_hypernym_distance(x, y), _hypernym_distance(y, x))
                 if d is not None]
    f["hypernymy"] = 1.0 / min(distances) if distances else 0.0
    f["part_whole"] = float(any(y in _parts(x) for x in sa for y in sb))
    gloss_a = [(_gloss_words(s), s.definition().lower()) for s in sa]
    gloss_b = [(_gloss_words(s), s.definition().lower()) for s in sb]
    mentions = any(re.search(rf"\b{re.escape(n)}s?\b", d) for n in names_b for _, d in gloss_a) or any(
        re.search(rf"\b{re.escape(n)}s?\b", d) for n in names_a for _, d in gloss_b)
    f["gloss_mention"] = float(mentions)
    f["gloss_overlap"] = max(2 * len(ga & gb) / (len(ga) + len(gb)) if ga and gb else 0.0
                             for ga, _ in gloss_a for gb, _ in gloss_b)
    return f


@remembered(Path(lemma.__file__))
def _wordnet_values(phrase: str, label: str, max_senses: int) -> dict[str, float]:
    """The pair's WordNet features ({} without WordNet)."""
    wn = wordnet()
    if wn is None:
        return {}
    with LOOKUP_LOCK:
        return _wordnet_features(phrase, label, wn, max_senses)


@lru_cache(maxsize=65536)
def _features(phrase: str, label: str, use_wordnet: bool) -> tuple[float, ...]:
    vocab = load()
    values = _string_features(phrase, label)
    if use_wordnet:
        values.update(_wordnet_values(phrase, label, int(vocab.similarity["max_senses"])))
    return tuple(min(1.0, max(0.0, float(values.get(name, 0.0)))) for name in SIMILARITY_FEATURES)


def _check(value: object, name: str) -> str:
    if not isinstance(value, str) or not _words(value):
        raise ValueError(f"{name} must be a non-empty word or phrase, got {value!r}")
    return value.strip().lower()


def similarity(phrase: str, label: str, use_wordnet: bool = True) -> list[float]:
    """Feature vector (layout `SIMILARITY_FEATURES`, values in [0, 1]) relating a direction's
    landmark `phrase` to a perception `label` (§5.3 grounding)."""
    return list(_features(_check(phrase, "phrase"), _check(label, "label"), use_wordnet))


def relatedness(phrase: str, label: str, vocabulary: Optional[Vocabulary] = None,
                use_wordnet: bool = True) -> float:
    """One score in [0, 1]: the largest configured-weight × feature (configs/language.yaml)."""
    weights = (vocabulary or load()).similarity["score_weights"]
    features = similarity(phrase, label, use_wordnet)
    return max(weights.get(name, 0.0) * value for name, value in zip(SIMILARITY_FEATURES, features))
