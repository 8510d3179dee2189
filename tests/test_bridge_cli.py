"""The `langmap` console script: help, dispatch, and say/watch across OS processes."""

import queue
import subprocess
import sys
import threading
import time

import pytest

from bridge import cli, keys
from bridge.client import event_text
from bridge.messages import (Answer, Command, ErrorReport, MapDistribution, MapNode, Particle, Question, QuestionOption,
                             RobotEstimate, Status)
from bridge.session import Peer


def langmap(*args, timeout=60):
    return subprocess.run([sys.executable, "-m", "bridge.cli", *args], capture_output=True, text=True, timeout=timeout)


def test_help_lists_every_design_subcommand():
    out = langmap("--help").stdout
    for name in ["mapper", "language", "policy", "robot-sim", "say", "watch", "status", "parse", "follow",
                 "train", "eval", "bench", "worlds", "render", "demo", "oracle"]:
        assert f"    {name}" in out, name


def test_unknown_command_fails_with_usage():
    result = langmap("fly")
    assert result.returncode == 2 and "invalid choice" in result.stderr


def test_bench_without_a_name_lists_the_benchmarks():
    result = langmap("bench")
    assert result.returncode == 2 and "table7.4" in result.stderr


def test_a_command_whose_package_has_not_landed_says_so(monkeypatch, capsys):
    monkeypatch.setitem(cli.SUBCOMMANDS, "demo", ("policy.not_a_module_yet", "test"))
    assert cli.main(["demo"]) == 2
    assert "not implemented yet" in capsys.readouterr().err


def test_say_in_another_process_reaches_a_subscriber(hub, endpoint):
    got = queue.Queue()
    hub.subscribe(keys.command("r7"), lambda k, payload: got.put(payload))
    result = langmap("say", "go to the hydrant behind the cone", "--id", "c42", "--robot", "r7",
                     "--connect", endpoint, "--listen", "tcp/127.0.0.1:0")
    assert result.returncode == 0, result.stderr
    command = Command.from_payload(got.get(timeout=10))
    assert command == Command(text="go to the hydrant behind the cone", id="c42")


def test_say_answer_puts_an_answer_on_the_answer_key(hub, endpoint):
    got = queue.Queue()
    hub.subscribe(keys.answer("r7"), lambda k, payload: got.put(payload))
    result = langmap("say", "the one near the cone", "--answer", "q1", "--robot", "r7",
                     "--connect", endpoint, "--listen", "tcp/127.0.0.1:0")
    assert result.returncode == 0, result.stderr
    assert Answer.from_json(got.get(timeout=10)) == Answer(question_id="q1", text="the one near the cone")
    refused = langmap("say", "the left one", "--answer", "q 1", "--connect", endpoint)
    assert refused.returncode == 2 and "question_id" in refused.stderr


def test_say_without_any_peer_fails_clearly(endpoint):
    result = langmap("say", "go", "--connect", endpoint, "--wait", "0.5")
    assert result.returncode == 1 and "nobody reads langmap/robot0/command" in result.stderr


def test_say_waits_for_a_reader_not_just_any_peer(hub, endpoint):
    hub.subscribe(keys.status(), lambda k, payload: None)  # a peer, but not one that reads commands
    result = langmap("say", "go", "--connect", endpoint, "--listen", "tcp/127.0.0.1:0", "--wait", "1")
    assert result.returncode == 1 and "nobody reads" in result.stderr


def test_say_refuses_an_empty_direction(endpoint):
    result = langmap("say", "   ", "--connect", endpoint)
    assert result.returncode == 2 and "text: must not be empty" in result.stderr


def distribution(seq):
    hydrant = MapNode(id="h0", kind="object", label="hydrant", status="hypothesized", mean=(4.0, 1.0),
                      cov=((0.5, 0.0), (0.0, 0.5)))
    cone = MapNode(id="c0", kind="object", label="cone", status="observed", mean=(3.0, 0.0),
                   cov=((0.1, 0.0), (0.0, 0.1)))
    return MapDistribution(seq=seq, observation_seq=seq, stamp=0.0, ess=1.6, robot=RobotEstimate(x=0, y=0, theta=0),
                           particles=[Particle(weight=0.75, nodes=[hydrant, cone]), Particle(weight=0.25, nodes=[cone])])


def test_watch_in_another_process_prints_one_line_per_update(hub, endpoint):
    watcher = subprocess.Popen([sys.executable, "-m", "bridge.cli", "watch", "--count", "2", "--timeout", "30",
                                "--connect", endpoint, "--listen", "tcp/127.0.0.1:0"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        seq, deadline = 0, time.monotonic() + 30
        while watcher.poll() is None and time.monotonic() < deadline:
            seq += 1
            hub.put(keys.map_distribution(), distribution(seq).to_json())
            time.sleep(0.1)
        out, err = watcher.communicate(timeout=10)
    finally:
        watcher.kill()
    assert watcher.returncode == 0, err
    lines = out.strip().splitlines()
    assert len(lines) == 2
    assert "particles=2" in lines[0] and "ess=1.6" in lines[0]
    assert "hydrant p=0.75 @(4.0,1.0)" in lines[0]


def test_status_lists_live_peers_and_mapper_summary(endpoint):
    with Peer("mapper", listen=[endpoint], connect=[]) as mapper:       # the peer `status` connects to
        mapper.queryable(keys.map_query(), lambda key, params: '{"particles": 50, "ess": 41.2, "seq": 9}')
        result = langmap("status", "--connect", endpoint, "--listen", "tcp/127.0.0.1:0", "--timeout", "3")
    assert result.returncode == 0, result.stderr
    assert "1 peer(s) alive: mapper" in result.stdout
    assert "particles=50" in result.stdout and "ess=41.2" in result.stdout


def test_request_parse_waits_for_the_parse_of_its_own_command(make_peer, endpoint):
    from bridge.client import request_parse
    from bridge.messages import SDC, Annotations, Parse

    language = make_peer("language")

    def answer(key, payload):
        command = Command.from_payload(payload)
        other = Parse(command_id="someone-else", text="x", sdcs=[], annotations=Annotations(command_id="someone-else"))
        mine = Parse(command_id=command.id, text=command.text, sdcs=[SDC(verb="go", relation="to", landmark="hydrant")],
                     annotations=Annotations(command_id=command.id))
        for parse in (other, mine):
            language.put(keys.language_parse(), parse)

    language.subscribe(keys.command(), answer)
    with Peer("parse", listen=["tcp/127.0.0.1:0"], connect=[endpoint], token=False) as client:
        parse = request_parse(client, "go to the hydrant", timeout=10)
    assert parse.text == "go to the hydrant" and parse.sdcs[0].landmark == "hydrant"


def test_watch_events_in_another_process_tells_what_the_robot_does_and_asks(hub, endpoint):
    watcher = subprocess.Popen([sys.executable, "-m", "bridge.cli", "watch", "--events", "--timeout", "30",
                                "--connect", endpoint, "--listen", "tcp/127.0.0.1:0"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    question = Question(command_id="c1", question_id="q1", text="Which hydrant?", options=[
        QuestionOption("on your left", "the hydrant on your left"), QuestionOption("another", "another hydrant")])
    decision = Status("policy", "decision", 0.0, {"command_id": "c1", "kind": "explore", "target": "g3_0",
                                                  "landmark": "hydrant", "sdc": 1, "of": 1})
    lines: list[str] = []
    reader = threading.Thread(target=lambda: lines.extend(iter(watcher.stdout.readline, "")), daemon=True)
    reader.start()
    wanted = ("policy decision: explore to g3_0 (hydrant), clause 1 of 1\n",
              "policy asks q1 (command c1): Which hydrant?\n")
    try:
        deadline = time.monotonic() + 30
        while not all(w in lines for w in wanted) and time.monotonic() < deadline:   # until both are linked
            hub.put(keys.status(), decision.to_json())
            hub.put(keys.question(), question.to_json())
            time.sleep(0.2)
    finally:
        watcher.terminate()
        watcher.wait(timeout=10)
    reader.join(timeout=5)
    assert all(w in lines for w in wanted), lines
    asked = lines.index(wanted[1])
    assert lines[asked + 1:asked + 4] == ["  1. the hydrant on your left\n", "  2. another hydrant\n",
                                          '  answer: langmap say --answer q1 "..."\n']


def test_event_lines_say_what_was_heard_and_how_a_command_ended():
    heard = Status("language", "heard", 0.0, {"kind": "correction", "command_id": "c1", "seq": 1, "control": None,
                                              "reject": {"label": "hydrant", "place": "g5_-4"}, "text": "not that one"})
    assert event_text(heard) == ("language heard: correction to command c1 (seq 1, rejects the hydrant at g5_-4): "
                                 "'not that one'")
    gave_up = Status("policy", "gave_up", 0.0, {"command_id": "c1", "reason": "halted: the user said stop"})
    assert event_text(gave_up) == "policy gave_up: command c1: halted: the user said stop"
    assert event_text(Status("policy", "question", 0.0, {"question_id": "q1"})) is None
    assert event_text(ErrorReport("language", "langmap/robot0/command", "text", "too long", 0.0)) == (
        "error from language on langmap/robot0/command (text): too long")


def test_a_watcher_asks_again_for_the_current_map_until_a_late_mapper_answers(hub, make_peer):
    # the mapper's queryable becomes known only after the watcher has linked, and no update is
    # ever published: only asking again shows the watcher where the mapper stands
    from bridge.client import current_map
    watcher = make_peer("watch")
    mapper = make_peer("mapper")
    inbox: queue.Queue = queue.Queue()
    late = threading.Timer(0.8, lambda: mapper.queryable(keys.map_query("robot0"), lambda key, params: '{"late": 1}'))
    late.start()
    try:
        current_map(watcher, "robot0", inbox, timeout=8.0)
    finally:
        late.join()
    key, payload = inbox.get_nowait()
    assert key == keys.map_query("robot0") and payload == b'{"late": 1}'
