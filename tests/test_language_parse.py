"""language.parse against hand-annotated gold SDCs (thesis §3.1, §5.1 Table 5.2)."""

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bridge.messages import SDC, Parse
from bridge.schema import WireError
from language import parse, read
from language.gold import GOLD_DIR, load_gold

CORPUS = load_gold(GOLD_DIR / "corpus.yaml")
USER = load_gold(GOLD_DIR / "user.yaml")  # the development set; heldout.yaml is only benchmarked


def test_the_gold_covers_every_corpus_direction():
    import yaml

    corpus = yaml.safe_load(open("/work/shared/corpus/thesis_directions.yaml"))
    texts = [t for group in corpus.values() for t in group]
    assert [g.text for g in CORPUS] == texts
    assert len(texts) == 65


@pytest.mark.parametrize("gold", CORPUS, ids=[f"{g.group}-{i}" for i, g in enumerate(CORPUS)])
def test_corpus_direction_parses_to_its_gold(gold):
    assert gold.view(parse(gold.text)) == gold.view(gold.sdcs)


@pytest.mark.parametrize("gold", USER, ids=[f"{g.group}-{i}" for i, g in enumerate(USER)])
def test_user_phrasing_parses_to_its_gold(gold):
    """Reordered clauses, "until you see", numbers, synonyms, politeness."""
    assert gold.view(parse(gold.text)) == gold.view(gold.sdcs)


def test_navigation_landmark_of_the_issue_example():
    sdcs = parse("go to the door after the water fountain, turn right, go straight to the cabinet")
    assert sdcs == [SDC("go", "to", "door", "after", "water fountain"), SDC("turn right", heading="right"),
                    SDC("go straight", "to", "cabinet")]


def test_relative_clause_words_are_not_part_of_the_landmark():
    assert parse("go to the door that is after the whiteboard") == [SDC("go", "to", "door", "after", "whiteboard")]


def test_table_5_2_kitchen_down_the_hall():
    assert parse("Go past the kitchen that is down the hall and then turn right towards the doors.") == [
        SDC("go", "past", "kitchen", "down", "hall"), SDC("turn right", "towards", "door")]


@pytest.mark.parametrize("text", [
    "please go to the kitchen", "Could you go to the kitchen?", "I want you to go to the kitchen",
    "GO TO THE KITCHEN!!!", "go   to the kitchen , please", "Go to the kitchen, thanks.",
])
def test_politeness_case_and_punctuation_do_not_change_the_parse(text):
    assert parse(text) == [SDC("go", "to", "kitchen")]


@pytest.mark.parametrize("verb, normal", [
    ("walk straight", "go straight"), ("drive", "go"), ("head", "go"), ("go straight", "go straight"),
    ("turn right", "turn right"), ("turn left", "turn left"), ("turn", "turn"), ("turn around", "turn around"),
])
def test_verbs_are_normalized(verb, normal):
    assert parse(f"{verb} towards the sofa")[0].verb == normal


@pytest.mark.parametrize("phrase, relation", [
    ("to", "to"), ("towards", "towards"), ("toward", "towards"), ("past", "past"), ("through", "through"),
    ("down", "down"), ("near", "near"), ("behind", "behind"), ("next to", "next to"),
])
def test_path_relations_are_normalized(phrase, relation):
    assert parse(f"go {phrase} the door") == [SDC("go", relation, "door")]


@pytest.mark.parametrize("phrase, relation", [
    ("near", "near"), ("past", "after"), ("by", "near"), ("behind", "behind"), ("in front of", "in front of"), ("next to", "next to"),
    ("across from", "across from"), ("at the end of", "at the end of"), ("down", "down"),
    ("after", "after"), ("nearest", "nearest"), ("to the left of", "left of"), ("right of", "right of"),
])
def test_navigation_relations_are_normalized_multiword_terms(phrase, relation):
    assert parse(f"go to the box {phrase} the door") == [SDC("go", "to", "box", relation, "door")]


def test_a_path_relation_after_a_landmark_starts_a_new_clause():
    assert parse("walk down the corridor to the kitchen") == [SDC("go", "down", "corridor"), SDC("go", "to", "kitchen")]


def test_unknown_words_still_make_a_landmark():
    assert parse("go to the flurbometer near the zorp") == [SDC("go", "to", "flurbometer", "near", "zorp")]


def test_separators_split_clauses():
    expected = [SDC("turn left", heading="left"), SDC("go", "to", "sofa")]
    for sep in (", ", " and ", " then ", " and then ", "; ", ". "):
        assert parse(f"turn left{sep}go to the sofa") == expected, sep


def test_plural_landmarks_are_lemmatized():
    assert [s.landmark for s in parse("go past the stairs, go to the couches, go through the doors")] == [
        "stair", "couch", "door"]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.text(max_size=300))
def test_any_text_is_parsed_or_refused_with_a_wire_error(text):
    try:
        parse_ = read(text, "fuzz")
    except WireError as exc:
        assert exc.field == "text" and exc.reason
        return
    assert Parse.from_json(parse_.to_json()) == parse_
    assert parse_.sdcs or parse_.warnings


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sampled_from(["go", "to", "the", "door", "near", "turn", "left", ",", "and", "that", "is",
                                 "past", "kitchen", "at", "twice", "two", "until", "you", "see", "please"]),
                max_size=25))
def test_direction_like_word_salad_never_breaks_the_parser(words):
    text = " ".join(words)
    if text.strip():
        for sdc in read(text, "fuzz").sdcs:
            assert sdc.verb is not None
            assert (sdc.relation is None) == (sdc.landmark is None)
            assert (sdc.nav_relation is None) == (sdc.nav_landmark is None)
