"""The language peer over real in-process Zenoh: command in, parse and annotations out."""

import json

import pytest

from bridge import keys
from bridge.messages import Annotations, ErrorReport, Parse, Status
from language.peer import serve
from tests.conftest import wait_until


@pytest.fixture
def wire(make_peer):
    """A serving language peer and a user peer that records parses, annotations and errors."""
    language = make_peer("language")
    service = serve(language)
    user = make_peer("user")
    got = {"parse": [], "annotations": [], "errors": []}
    user.subscribe(keys.language_parse(), lambda k, p: got["parse"].append(Parse.from_json(p)))
    user.subscribe(keys.annotations(), lambda k, p: got["annotations"].append(Annotations.from_json(p)))
    user.subscribe(keys.errors(), lambda k, p: got["errors"].append(ErrorReport.from_json(p)))

    def round_trip():  # routes are declared asynchronously: resend until one round trip completes
        user.put(keys.command(), json.dumps({"text": "turn left", "id": "warm-up"}))
        try:
            return wait_until(lambda: got["parse"], timeout=0.5)
        except AssertionError:
            return False

    wait_until(round_trip, timeout=10)
    wait_until(lambda: got["annotations"])
    for items in got.values():
        items.clear()
    yield user, got
    service.close()


def test_a_json_command_produces_its_parse_and_annotations(wire):
    user, got = wire
    user.put(keys.command(), json.dumps({"text": "go to the hydrant behind the cone", "id": "c42"}))
    wait_until(lambda: got["parse"] and got["annotations"])
    parse, annotations = got["parse"][-1], got["annotations"][-1]
    assert parse.command_id == "c42" and annotations.command_id == "c42"
    assert [(s.verb, s.relation, s.landmark, s.nav_relation, s.nav_landmark) for s in parse.sdcs] == [
        ("go", "to", "hydrant", "behind", "cone")]
    assert [(r.relation, r.figure, r.ground) for r in annotations.relations] == [
        ("behind", "e0", "e1"), ("to", "e0", None)]


def test_plain_text_commands_get_counter_ids_in_order(wire):
    user, got = wire
    user.put(keys.command(), "go to the kitchen down the hallway")
    wait_until(lambda: len(got["parse"]) == 1)
    user.put(keys.command(), "turn right")
    wait_until(lambda: len(got["parse"]) == 2)
    first, second = (p.command_id for p in got["parse"])
    assert first.startswith("cmd-") and second.startswith("cmd-")
    assert int(second.split("-")[1]) == int(first.split("-")[1]) + 1
    assert got["parse"][0].annotations.entities[0].kind == "region"


@pytest.mark.parametrize("payload, reason", [
    (b"", "empty"), (b"   ", "empty"), (b"go to the \xff door", "UTF-8"), (b"x" * 1_000_000, "characters"),
    (b"go to the \x07door", "control character"), (b"blah blah", "no direction recognized"),
    (b'{"text": 3}', "string"),
])
def test_bad_commands_are_reported_and_the_peer_keeps_serving(wire, payload, reason):
    user, got = wire
    user.put(keys.command(), payload)
    wait_until(lambda: got["errors"])
    report = got["errors"][-1]
    assert report.component == "language" and report.key == keys.command() and reason in report.reason
    assert got["parse"] == [] and got["annotations"] == []
    user.put(keys.command(), json.dumps({"text": "go to the door", "id": "after-bad"}))
    wait_until(lambda: got["parse"])
    assert got["parse"][-1].command_id == "after-bad"


def test_a_correction_is_read_against_the_decision_the_policy_says_it_made_not_one_still_on_the_way(wire, make_peer):
    user, got = wire
    policy = make_peer("policy")          # answers the decision query; its status stream is silent
    decision = Status(component="policy", event="decision", stamp=0.0,
                      detail={"command_id": "c7", "sdc": 1, "kind": "explore", "target": "p7", "place": "p3",
                              "landmark": "hydrant"})
    policy.queryable(keys.policy_decision(), lambda key, parameters: decision)
    user.put(keys.command(), json.dumps({"text": "go to the hydrant", "id": "c7"}))
    wait_until(lambda: got["parse"])

    def corrected():
        user.put(keys.command(), "not that one")     # until the queryable's route has reached the language peer
        wait_until(lambda: len(got["parse"]) > 1)
        return got["parse"][-1].annotations.reject.place == "p7"

    wait_until(corrected, timeout=10)
    reject = got["parse"][-1].annotations.reject
    assert got["parse"][-1].kind == "correction" and got["parse"][-1].command_id == "c7"
    assert (reject.label, reject.place) == ("hydrant", "p7")
    assert got["errors"] == []


def test_a_policy_that_restarts_is_sent_the_command_and_what_was_added_to_it_in_order(wire, make_peer):
    user, got = wire
    policy = make_peer("policy")
    decision = Status(component="policy", event="decision", stamp=0.0,
                      detail={"command_id": "c8", "sdc": 1, "kind": "explore", "target": "p2", "place": "p1"})
    policy.queryable(keys.policy_decision(), lambda key, parameters: decision)
    wait_until(lambda: user.query(keys.policy_decision(), timeout=0.5), timeout=10)   # its route is declared
    user.put(keys.command(), json.dumps({"text": "go to the hydrant", "id": "c8"}))
    wait_until(lambda: got["parse"])
    for n, text in enumerate(("it's behind the cone", "go back", "not that one"), start=2):
        user.put(keys.command(), text)
        wait_until(lambda: len(got["parse"]) == n or got["errors"], timeout=10)
        assert not got["errors"], got["errors"]
    assert [(p.kind, p.control) for p in got["parse"]] == [
        ("command", None), ("addition", None), ("correction", "back"), ("correction", None)]
    got["parse"].clear()
    policy.status("ready")                           # a policy (re)started mid-command
    wait_until(lambda: len(got["parse"]) == 3, timeout=10)
    assert [(p.command_id, p.kind, p.annotations.seq) for p in got["parse"]] == [
        ("c8", "command", 0), ("c8", "addition", 1), ("c8", "correction", 3)]    # "go back" was done once
    assert got["errors"] == []
