"""Utterances that add to the running command, over real in-process Zenoh: the four peers on a
private hub and a user who watches the robot and talks to it (thesis §9.3)."""

import math
import queue
import time

import pytest

from bridge import keys
from bridge.messages import Action, Command, ErrorReport, Parse, Status
from bridge.session import Peer
from bridge.sim import detector
from bridge.sim.config import load_config as sim_config
from bridge.sim.corrections import correction, heading_for
from bridge.sim.worlds import hydrant_cone
from policy.runs.follow import COMPONENTS, local_peers, wait_alive, wait_for_reader
from policy.runs.record import SUCCESS_RADIUS_M

TEXT = "go to the hydrant"
WRONG_FIRST = 3     # a 2H1C world whose robot first heads for the wrong hydrant (policy/experiments/corrections.py)


class User:
    """A user peer: sends utterances on the command key and keeps every status, error and parse."""

    def __init__(self, peer: Peer):
        self.peer, self.events = peer, queue.Queue()
        self.status: list[Status] = []
        self.errors: list[ErrorReport] = []
        self.parses: list[Parse] = []
        peer.subscribe(keys.status(peer.robot), lambda k, p: self.events.put(Status.from_json(p)))
        peer.subscribe(keys.errors(peer.robot), lambda k, p: self.events.put(ErrorReport.from_json(p)))
        peer.subscribe(keys.language_parse(peer.robot), lambda k, p: self.events.put(Parse.from_json(p)))
        wait_alive(peer, COMPONENTS, 20.0)
        wait_for_reader(peer, keys.command(peer.robot), 20.0)

    def say(self, text: str, command_id=None) -> None:
        self.peer.put(keys.command(self.peer.robot), Command(text=text, id=command_id))

    def next(self, timeout: float = 60.0):
        """The next event, kept in its list."""
        event = self.events.get(timeout=timeout)
        {Status: self.status, ErrorReport: self.errors, Parse: self.parses}[type(event)].append(event)
        return event

    def until(self, predicate, timeout: float = 60.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            event = self.next(max(0.01, deadline - time.monotonic()))
            if predicate(event):
                return event
        raise AssertionError("timed out")


def ended(event, command_id) -> bool:
    return (isinstance(event, Status) and event.component == "policy" and event.event in ("arrived", "gave_up")
            and event.detail.get("command_id") == command_id)


def decision_action(status: Status) -> Action:
    d = status.detail
    return Action(command_id=d["command_id"], sdc_index=d["sdc"] - 1, kind=d["kind"], target=d["target"])


@pytest.fixture
def wrong_first_world():
    world = hydrant_cone.generate("2H1C", seed=WRONG_FIRST, sensor_range=3.0)
    config = {"detector": detector.characterization(world, sim_config())}
    with local_peers(world, seed=WRONG_FIRST, max_steps=40, mapper_config=config) as (endpoint, sim):
        with Peer("user", connect=[endpoint]) as peer:
            yield world, sim, User(peer)


def test_not_that_one_mid_run_changes_course_and_the_robot_still_arrives(wrong_first_world):
    world, sim, user = wrong_first_world
    user.say(TEXT, "c1")
    corrected, wrong, after = None, None, []
    while True:
        event = user.next()
        if ended(event, "c1") and (corrected is None or after or event.event == "gave_up"):
            break                                   # (one it arrived in before hearing the correction reopens)
        if not (isinstance(event, Status) and event.component == "policy" and event.event == "decision"):
            continue
        action = decision_action(event)
        if corrected is None:
            said = correction(world, action, event.detail["place"])
            if said is not None:
                corrected, wrong = said, heading_for(world, action, event.detail["place"])
                user.say(said)
        elif event.detail["annotation_seq"] >= 1:             # decided on the belief the correction changed
            after.append(heading_for(world, action, event.detail["place"]))
    assert corrected == "not that one", "the robot never headed for the wrong hydrant in this world"
    assert event.event == "arrived", event.detail
    heard = [s for s in user.status if s.event == "heard" and s.detail["kind"] == "correction"]
    assert len(heard) == 1 and heard[0].detail["command_id"] == "c1" and heard[0].detail["seq"] == 1
    assert heard[0].detail["reject"]["label"] == "hydrant"
    decisions = [(s.detail["kind"], s.detail["target"], s.detail["place"], s.detail["annotation_seq"])
                 for s in user.status if s.event == "decision"]
    assert after and wrong not in after, (heard[0].detail, decisions)     # it changed course ...
    goal = world.goal
    x, y, _ = sim.robot.pose
    assert math.hypot(x - goal.x, y - goal.y) <= SUCCESS_RADIUS_M    # ... and arrived at the goal
    assert [p.kind for p in user.parses if p.command_id == "c1"] == ["command", "correction"]
    assert user.errors == []


def test_stop_halts_the_robot_at_once(wrong_first_world):
    world, sim, user = wrong_first_world
    user.say(TEXT, "c2")
    user.until(lambda e: isinstance(e, Status) and e.event == "decision")
    user.say("stop")
    user.until(lambda e: isinstance(e, Status) and e.event == "heard" and e.detail["control"] == "stop")
    end = next((s for s in user.status if ended(s, "c2")), None) or user.until(lambda e: ended(e, "c2"))
    assert end.event == "gave_up" and "stop" in end.detail["reason"]
    stopped = next((s for s in user.status if s.event == "stopped"), None) or \
        user.until(lambda e: isinstance(e, Status) and e.event == "stopped")
    assert stopped.detail["command_id"] == "c2"
    user.say("not that one")                  # a halted command is not reopened: refused by the language
    report = user.until(lambda e: isinstance(e, ErrorReport))   # peer, or by the policy if it heard first
    assert (report.component, report.field) in (("language", "text"), ("policy", "command_id")), report
    assert "none is running" in report.reason or "the running command is None" in report.reason


def test_an_utterance_with_no_running_command_or_to_another_is_refused_and_changes_nothing(wrong_first_world):
    world, sim, user = wrong_first_world
    user.say("it's behind the cone")
    report = user.until(lambda e: isinstance(e, ErrorReport) and e.component == "language")
    assert report.component == "language" and report.field == "text" and "none is running" in report.reason
    user.say(TEXT, "c3-first")
    user.say(TEXT, "c3")                                          # replaces the first
    user.until(lambda e: isinstance(e, Status) and e.event == "decision" and e.detail["command_id"] == "c3")
    user.say("not that one", "c3-first")
    report = user.until(lambda e: isinstance(e, ErrorReport) and e.component == "language")
    assert report.field == "id" and "'c3-first' is not running" in report.reason
    assert [p.command_id for p in user.parses] == ["c3-first", "c3"]
    user.say("stop", "a-fresh-id")                                # as `langmap say` sends: to the running one
    heard = user.until(lambda e: isinstance(e, Status) and e.event == "heard" and e.detail["kind"] == "correction")
    assert heard.detail["command_id"] == "c3"


def test_not_that_one_just_after_arriving_reopens_the_command_it_arrived_in(wrong_first_world):
    world, sim, user = wrong_first_world
    user.say(TEXT, "c4")
    arrived = user.until(lambda e: ended(e, "c4"), timeout=120.0)
    assert arrived.event == "arrived", arrived.detail
    stopped_at = [s.detail["place"] for s in user.status if s.event == "decision"][-1]
    user.say("not that one")
    resumed = user.until(lambda e: isinstance(e, Status) and e.event == "resumed")
    assert resumed.detail["command_id"] == "c4" and resumed.detail["seq"] == 1
    assert resumed.detail["sdc"] == resumed.detail["of"]                # at the clause it arrived in
    decided = user.until(lambda e: isinstance(e, Status) and e.event == "decision")
    assert decided.detail["command_id"] == "c4" and decided.detail["annotation_seq"] == 1
    assert not (decided.detail["kind"] == "stop" and decided.detail["place"] == stopped_at), decided.detail
    user.until(lambda e: ended(e, "c4"), timeout=120.0)
    assert [p.kind for p in user.parses if p.command_id == "c4"] == ["command", "correction"]
    assert user.errors == []
