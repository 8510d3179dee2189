"""The console's core and server without a browser: frames built from the wire, bad input from a
page refused with a reason and no put, a big fast map stream that a slow page still keeps up with."""

import asyncio
import json
import queue

import aiohttp
import pytest

from bridge import keys
from bridge.access import load_writers
from bridge.console import server as console_server
from bridge.console.inbound import FRAME_BURST, Flood, Gate, Refused, Reply, Say, Seek, parse_frame
from bridge.console.view import MAX_NODES, ConsoleState, ellipse, merged_nodes
from bridge.messages import MapDistribution, MapNode, Particle, Question, QuestionOption, RobotEstimate, Status



def distribution(seq, particles=2, nodes=2, shared=True, x=0.0):
    """`particles` particles of `nodes` hypothesized nodes each; shared: the same node objects in all."""
    def node(p, i):
        return MapNode(f"h{i}" if shared else f"h{p}-{i}", "object", "hydrant", "hypothesized",
                       (float(i), float(p)), ((0.25, 0.0), (0.0, 0.04)))
    common = [node(0, i) for i in range(nodes)]
    return MapDistribution(seq=seq, observation_seq=seq, stamp=0.0, ess=float(particles),
                           robot=RobotEstimate(x, 0.0, 0.0),
                           particles=[Particle(1.0 / particles, common if shared else [node(p, i) for i in range(nodes)])
                                      for p in range(particles)])


def test_ellipse_is_two_sigma_along_the_covariance_axes():
    rx, ry, angle = ellipse([[0.25, 0.0], [0.0, 0.04]])
    assert (rx, ry) == pytest.approx((1.0, 0.4)) and angle % 180 == pytest.approx(0.0)
    rx, ry, angle = ellipse([[0.04, 0.0], [0.0, 0.25]])
    assert (rx, ry) == pytest.approx((1.0, 0.4)) and angle % 180 == pytest.approx(90.0)


def test_nodes_are_merged_by_mass_and_bounded():
    shared = merged_nodes(distribution(0, particles=4, nodes=3))
    assert len(shared) == 3 and all(n["mass"] == pytest.approx(1.0) for n in shared)
    own = merged_nodes(distribution(0, particles=4, nodes=3, shared=False))
    assert len(own) == 12 and all(n["mass"] == pytest.approx(0.25) for n in own)
    assert len(merged_nodes(distribution(0, particles=100, nodes=200, shared=False))) == MAX_NODES


def test_history_is_bounded_and_seeks_only_what_it_holds():
    state = ConsoleState(history=3)
    for seq in range(5):
        state.on_map(distribution(seq, x=float(seq)))
    assert state.span() == (2, 4)
    assert state.frame(3)["seq"] == 3 and state.frame(1) is None and state.frame(9) is None
    assert [p[0] for p in state.frame(4)["trail"]] == [0.0, 1.0, 2.0, 3.0, 4.0]   # the path so far


def test_bad_frames_are_refused_with_their_reason():
    for text, reason in [("{", "not JSON"), ("[1]", "JSON object"), ('{"type": "dance"}', "unknown type"),
                         ('{"type": "say", "text": 3}', "must be a string"),
                         ('{"type": "say", "text": "   "}', "must not be empty"),
                         (json.dumps({"type": "say", "text": "go " * 700}), "more than the 2000 allowed"),
                         ('{"type": "seek", "index": -1}', "non-negative"), ("x" * 9000, "at most 8192"),
                         ('{"type": "answer", "question_id": "q1"}', "answer refused"),
                         ('{"type": "answer", "question_id": "q 1", "text": "the left one"}', "answer refused"),
                         ('{"type": "answer", "question_id": "q1", "text": "  "}', "must not be empty")]:
        with pytest.raises(Refused, match=reason):
            parse_frame(text)
    assert isinstance(parse_frame('{"type": "say", "text": "go to the door"}'), Say)
    assert parse_frame('{"type": "seek", "index": 4}') == Seek(4)
    reply = parse_frame('{"type": "answer", "question_id": "q1", "text": "the one on your left"}')
    assert isinstance(reply, Reply) and (reply.answer.question_id, reply.answer.text) == ("q1", "the one on your left")


def test_a_flood_of_frames_is_cut_off_and_directions_are_rate_limited():
    now = [0.0]
    gate = Gate(clock=lambda: now[0])
    seek = '{"type": "seek", "index": 0}'
    admitted = 0
    for _ in range(200):
        try:
            gate.admit(seek)
            admitted += 1
        except Flood as exc:
            assert "too many frames" in str(exc)
    assert admitted == FRAME_BURST
    now[0] += 10.0
    say = '{"type": "say", "text": "go to the door"}'
    assert [isinstance(gate.admit(say), Say) for _ in range(3)] == [True] * 3
    with pytest.raises(Refused, match="at most 1 a second"):
        gate.admit(say)


def test_the_console_user_may_write_only_commands_and_answers():
    writers = load_writers()
    assert [key for key, users in writers.items() if "console" in users] == ["command", "answer"]


def test_bind_addresses_are_checked():
    assert console_server.parse_bind("127.0.0.1:8765") == ("127.0.0.1", 8765)
    assert console_server.parse_bind("[::1]:80") == ("::1", 80)
    for bad in ("8765", "host:", "host:99999", ":80"):
        with pytest.raises(ValueError, match="HOST:PORT"):
            console_server.parse_bind(bad)


@pytest.fixture
def console(make_peer):
    peer = make_peer("console")
    served = console_server.serve(peer, "127.0.0.1", 0, history=50)
    yield served
    served.close()


async def messages_until(ws, predicate, timeout=20.0):
    """Every message up to and including the first that satisfies `predicate`."""
    seen = []
    while True:
        message = json.loads((await ws.receive(timeout=timeout)).data)
        seen.append(message)
        if predicate(message):
            return seen


def test_bad_input_from_a_page_is_answered_in_the_page_and_puts_nothing(console, make_peer):
    language = make_peer("language")
    commands = language.subscribe(keys.command(), None, inbox=queue.Queue())

    async def talk():
        async with aiohttp.ClientSession() as session, session.ws_connect(console.url + "ws") as ws:
            await messages_until(ws, lambda m: m["type"] == "hello")
            errors = []
            for frame in ["not json", json.dumps({"type": "say", "text": "x" * 2001}), '{"type": "jump"}']:
                await ws.send_str(frame)
                errors.append((await messages_until(ws, lambda m: m["type"] == "notice"))[-1])
            await ws.send_bytes(b"\x00\x01")
            errors.append((await messages_until(ws, lambda m: m["type"] == "notice"))[-1])
            for _ in range(300):     # a flood: answered with a notice a second, not 260
                await ws.send_str('{"type": "live"}')
            await ws.send_str('{"type": "say", "text": "go to the door"}')   # still over the limit
            await asyncio.sleep(1.0)
            flood = []
            while True:
                try:
                    flood.append(json.loads((await ws.receive(timeout=1.0)).data))
                except asyncio.TimeoutError:
                    break
            return errors, [m for m in flood if m["type"] == "notice"]

    errors, flood = asyncio.run(talk())
    assert [e["level"] for e in errors] == ["error"] * 4
    assert "not JSON" in errors[0]["text"] and "2001 characters, more than the 2000" in errors[1]["text"]
    assert "unknown type 'jump'" in errors[2]["text"] and "binary frame refused" in errors[3]["text"]
    assert 1 <= len(flood) <= 3 and all("too many frames" in n["text"] for n in flood)
    assert commands.empty(), "a refused frame was put on the command key"


def test_a_direction_from_the_page_is_the_same_put_as_say(console, make_peer):
    language = make_peer("language")
    commands = language.subscribe(keys.command(), None, inbox=queue.Queue())

    async def talk():
        async with aiohttp.ClientSession() as session, session.ws_connect(console.url + "ws") as ws:
            await ws.send_str(json.dumps({"type": "say", "text": "go to the hydrant behind the cone"}))
            return await messages_until(ws, lambda m: m["type"] == "notice" and "sent direction" in m["text"])

    asyncio.run(talk())
    _, payload = commands.get(timeout=10)
    sent = json.loads(payload)
    assert sent["schema"] == "langmap.command/1" and sent["text"] == "go to the hydrant behind the cone"


def test_a_slow_page_keeps_up_with_a_fast_stream_of_100_particles_by_200_nodes(console, make_peer):
    mapper = make_peer("mapper")
    updates = 40
    payloads = [distribution(seq, particles=100, nodes=200, shared=False, x=seq * 0.1).to_compact_json()
                for seq in range(updates)]

    async def talk():
        async with aiohttp.ClientSession() as session, \
                session.ws_connect(console.url + "ws", max_msg_size=0) as ws:
            await messages_until(ws, lambda m: m["type"] == "hello")
            assert mapper.wait_for_reader(keys.map_compact(), 10)
            for payload in payloads:
                mapper.put(keys.map_compact(), payload, block=True)
            await asyncio.sleep(2.0)            # a page busy elsewhere: it reads nothing meanwhile
            frames = [m for m in await messages_until(ws, lambda m: m.get("seq") == updates - 1, timeout=60)
                      if m["type"] == "frame"]
            await ws.send_str(json.dumps({"type": "seek", "index": frames[-1]["first"]}))
            back = (await messages_until(ws, lambda m: m["type"] == "frame" and not m["live"]))[-1]
            return frames, back

    frames, back = asyncio.run(talk())
    assert len(frames) < updates, "every update was sent: the slow page was not allowed to skip"
    assert frames[-1]["seq"] == updates - 1 and frames[-1]["particles"] == 100
    assert len(frames[-1]["nodes"]) == MAX_NODES
    assert back["index"] == frames[-1]["first"] and back["last"] - back["first"] < 50


def question(qid="q1"):
    return Question(command_id="c1", question_id=qid, text="Which hydrant: the hydrant on your left or another?",
                    options=[QuestionOption("on your left", "the hydrant on your left", ["n1"], (1.0, 2.0)),
                             QuestionOption("another one", "another hydrant, a different one not seen yet")])


def test_a_question_is_shown_open_until_the_policy_says_it_was_answered_or_not():
    state = ConsoleState()
    shown = state.on_question(question())
    assert shown["open"] and [o["description"] for o in shown["options"]] == [
        "the hydrant on your left", "another hydrant, a different one not seen yet"]
    assert state.on_status(Status("policy", "decision", 0.0, {"command_id": "c1"})) == [state.peers()]
    assert state.on_status(Status("policy", "answered", 0.0, {"question_id": "q9", "option": "x"})) == [state.peers()]
    peers, closed = state.on_status(Status("policy", "answered", 0.0, {"question_id": "q1", "option": "on your left"}))
    assert not closed["open"] and closed["outcome"] == "on your left" and state.asked == closed
    state.on_question(question("q2"))
    assert state.on_status(Status("policy", "gave_up", 0.0, {"command_id": "c1"}))[1]["outcome"] == "no answer"


def test_an_answer_from_the_page_is_the_same_put_as_say_answer(console, make_peer):
    policy = make_peer("policy")
    answers = policy.subscribe(keys.answer(), None, inbox=queue.Queue())

    async def talk():
        async with aiohttp.ClientSession() as session, session.ws_connect(console.url + "ws") as ws:
            await ws.send_str(json.dumps({"type": "answer", "question_id": "q1", "text": "the hydrant on your left"}))
            return await messages_until(ws, lambda m: m["type"] == "notice" and "sent the answer" in m["text"])

    asyncio.run(talk())
    _, payload = answers.get(timeout=10)
    sent = json.loads(payload)
    assert (sent["schema"], sent["question_id"], sent["text"]) == ("langmap.answer/1", "q1", "the hydrant on your left")


def test_what_is_said_to_a_running_command_is_listed_under_its_direction():
    from language.reading import read
    from language.utterance import Running, read_utterance

    state = ConsoleState()
    command = read("go to the hydrant", "c1")
    state.on_parse(command)
    shown = state.on_parse(read_utterance("it's behind the cone", Running(command)))
    assert shown["text"] == "go to the hydrant" and [s["landmark"] for s in shown["sdcs"]] == ["hydrant"]
    assert shown["said"] == [{"kind": "addition", "text": "it's behind the cone"}]
    assert state.on_parse(read("go to the cone", "c2"))["said"] == []
