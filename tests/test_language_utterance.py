"""Utterances said while a command runs: a new command, an addition or a correction (thesis §9.3)."""

import itertools

import pytest

import language
from bridge.messages import Annotations, Parse, Reject
from bridge.schema import WireError
from language.gold import GOLD_DIR, UTTERANCES, load_gold, load_utterances
from language.utterance import Running, classify, read_utterance

RUNNING, GOLD = load_utterances()


def running(**changes) -> Running:
    base = dict(parse=language.read(RUNNING["command"], "c1"), seq=0, sdc_index=0,
                landmark=RUNNING["landmark"], place=RUNNING["place"])
    return Running(**{**base, **changes})


@pytest.mark.parametrize("gold", GOLD, ids=[g.text for g in GOLD])
def test_each_gold_utterance_reads_as_annotated(gold):
    assert classify(gold.text, running=True).kind == gold.kind
    if gold.kind == "command":
        with pytest.raises(WireError, match="new command"):
            read_utterance(gold.text, running())
        return
    parse = Parse.from_json(read_utterance(gold.text, running(seq=2)).to_json())   # what receivers check
    assert (parse.kind, parse.command_id, parse.annotations.command_id, parse.annotations.seq) == \
        (gold.kind, "c1", "c1", 3)
    assert parse.control == gold.control
    reject = parse.annotations.reject
    assert (reject.label if reject else None) == gold.reject
    if reject:
        assert reject.place == RUNNING["place"]
    labels = {e.ref: e.label for e in parse.annotations.entities}
    said = {(r.relation, labels[r.figure], labels[r.ground]) for r in parse.annotations.relations if r.ground}
    assert said == set(gold.relations)


def test_every_gold_direction_is_a_command_when_nothing_runs():
    files = [f for f in sorted(GOLD_DIR.glob("*.yaml")) if f.name != UTTERANCES]
    directions = list(itertools.chain.from_iterable(load_gold(f) for f in files))
    assert len(directions) > 300
    assert [d.text for d in directions if classify(d.text, running=False).kind != "command"] == []


def test_a_description_adds_only_while_a_command_runs():
    text = "the bathroom is on your left"
    assert classify(text, running=False).kind == "command"
    assert classify(text, running=True).kind == "addition"


def test_an_utterance_that_refers_to_nothing_is_refused_naming_the_text():
    turn = Running(language.read("turn left", "c2"))
    with pytest.raises(WireError, match="pronoun") as pronoun:
        read_utterance("it's behind the cone", turn)
    with pytest.raises(WireError, match="not going for a landmark") as one:
        read_utterance("not that one", turn)
    with pytest.raises(WireError, match="not headed anywhere") as nowhere:
        read_utterance("the other hydrant", running(place=None))
    assert {pronoun.value.field, one.value.field, nowhere.value.field} == {"text"}


@pytest.mark.parametrize("change, field", [
    ({"kind": "chat"}, "kind"),
    ({"control": "dance"}, "control"),
    ({"control": "stop"}, "control"),                                   # a command does not stop
    ({"annotations": {"command_id": "c1", "seq": 1}}, "annotations.seq"),  # a command's seq is 0
    ({"annotations": {"command_id": "other"}}, "annotations.command_id"),
])
def test_a_parse_with_a_bad_kind_or_seq_is_refused_naming_the_field(change, field):
    data = language.read("go to the hydrant", "c1").to_dict()
    with pytest.raises(WireError) as err:
        Parse.from_dict({**data, **change})
    assert err.value.field == field


@pytest.mark.parametrize("change, field", [
    ({"seq": -1}, "seq"), ({"seq": 10 ** 6}, "seq"), ({"seq": "1"}, "seq"), ({"seq": 1.5}, "seq"),
    ({"reject": {"label": "hydrant", "place": "p1"}}, "reject"),          # only a later utterance rejects
    ({"seq": 1, "reject": {"label": "hydrant!", "place": "p1"}}, "reject.label"),
])
def test_annotations_with_a_malformed_seq_or_reject_are_refused_naming_the_field(change, field):
    with pytest.raises(WireError) as err:
        Annotations.from_dict({"schema": Annotations.SCHEMA, "command_id": "c1", **change})
    assert err.value.field == field


def test_an_addition_round_trips_with_its_kind_seq_and_reject():
    parse = read_utterance("the other hydrant", running(seq=4))
    again = Parse.from_json(parse.to_json())
    assert again == parse and again.annotations.reject == Reject("hydrant", RUNNING["place"])
    assert again.annotations.seq == 5 and again.kind == "correction"
