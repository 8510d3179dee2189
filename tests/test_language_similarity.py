"""language.similarity: WordNet grounding features (thesis §5.3)."""

import logging

import pytest

import language
from language import SIMILARITY_FEATURES, relatedness, similarity
from language import wordnet as wordnet_mod, wordnet_memo, wordnet_reader

RELATED = [("sofa", "couch"), ("photocopier", "copier"), ("fridge", "refrigerator"), ("elevator", "lift"),
           ("bathroom", "toilet"), ("trash", "trashcan"), ("kitchen", "microwave"), ("couches", "sofa")]
UNRELATED = [("sofa", "elevator"), ("door", "microwave"), ("hydrant", "cone"), ("trash", "door"),
             ("fridge", "sofa")]
F = {name: i for i, name in enumerate(SIMILARITY_FEATURES)}


def test_wordnet_is_real_here():
    wn = wordnet_mod.wordnet()
    assert wn is not None, "WordNet is not provisioned: run `make setup`"
    assert "couch" in wn.synset("sofa.n.01").lemma_names()


def test_the_vector_is_laid_out_as_documented_and_bounded():
    assert language.similarity_features is similarity
    for a, b in RELATED + UNRELATED:
        v = similarity(a, b)
        assert len(v) == len(SIMILARITY_FEATURES)
        assert all(0.0 <= x <= 1.0 for x in v)


@pytest.mark.parametrize("related", RELATED)
def test_related_pairs_score_clearly_above_every_unrelated_pair(related):
    worst_unrelated = max(relatedness(a, b) for a, b in UNRELATED)
    assert relatedness(*related) >= worst_unrelated + 0.2


@pytest.mark.parametrize("a, b, feature", [
    ("sofa", "couch", "synonym"), ("elevator", "lift", "synonym"), ("fridge", "refrigerator", "hypernymy"),
    ("bathroom", "toilet", "part_whole"), ("kitchen", "microwave", "gloss_mention"),
    ("trash", "trash can", "compound"), ("doors", "door", "lemma"), ("Water_Fountain", "water fountain", "exact"),
])
def test_each_cue_fires_where_it_should(a, b, feature):
    assert similarity(a, b)[F[feature]] == 1.0
    assert similarity("sofa", "elevator")[F[feature]] == 0.0


def test_similarity_is_symmetric_enough_for_grounding():
    for a, b in RELATED:
        assert abs(relatedness(a, b) - relatedness(b, a)) < 1e-9


def test_unknown_words_fall_back_to_string_cues():
    v = similarity("flurbometer", "flurbometers")
    assert v[F["lemma"]] == 1.0 and v[F["wordnet"]] == 0.0


def test_without_wordnet_only_string_features_remain():
    v = similarity("sofa", "couch", use_wordnet=False)
    assert v[F["wordnet"]] == 0.0 and v[F["synonym"]] == 0.0 and v[F["wup"]] == 0.0
    assert similarity("doors", "door", use_wordnet=False)[F["lemma"]] == 1.0


def test_a_missing_wordnet_warns_loudly_and_does_not_crash(tmp_path, caplog):
    with caplog.at_level(logging.WARNING, logger="language.wordnet_reader"):
        assert wordnet_reader.open_wordnet(tmp_path / "no-wordnet-here") is None
    assert "WordNet unavailable" in caplog.text and "string matching" in caplog.text


@pytest.mark.parametrize("bad", ["", "   ", "!!!", None, 3])
def test_empty_phrases_are_refused(bad):
    with pytest.raises(ValueError):
        similarity(bad, "door")
    with pytest.raises(ValueError):
        similarity("door", bad)


def test_parse_and_similarity_run_on_when_the_process_has_no_wordnet(monkeypatch):
    from language import lemma, spelling
    from language import word_similarity as similarity_mod

    monkeypatch.setattr(similarity_mod, "wordnet", lambda: None)
    monkeypatch.setattr(wordnet_memo, "shared", lambda: None)      # no WordNet, so no memo of it either
    monkeypatch.setattr(lemma, "lexicon", lambda: None)
    monkeypatch.setattr(spelling, "lexicon", lambda: None)
    similarity_mod._features.cache_clear()
    lemma.singular.cache_clear()
    try:
        assert similarity("sofa", "couch")[F["wordnet"]] == 0.0
        assert language.parse("go through the doors")[0].landmark == "door"
    finally:
        similarity_mod._features.cache_clear()
        lemma.singular.cache_clear()


def test_threads_sharing_wordnet_get_the_same_answers_as_one_thread():
    from concurrent.futures import ThreadPoolExecutor

    from language import lemma, word_similarity

    words = ["sofa", "couch", "elevator", "lift", "kitchen", "microwave", "stairs", "doors", "fridge", "cones"]
    pairs = [(a, b) for a in words for b in words]
    serial = [similarity(a, b) for a, b in pairs]
    word_similarity._features.cache_clear()
    lemma.singular.cache_clear()
    with ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(lambda ab: similarity(*ab), pairs))
        parses = list(pool.map(language.parse, ["go past the stairs near the doors"] * 8))
    assert parallel == serial
    assert all(p == parses[0] for p in parses)
