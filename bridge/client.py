"""User-side wire tools: `langmap say`, `langmap watch`, `langmap status`.

They are plain clients on the wire (tokenless `Peer`s: they never count as a live component of
the robot): `say` is one put on the command key, `watch` one subscriber on the distribution
stream (with `--events`, on status, questions and errors: what the robot does and asks, a line
each), `status` a liveliness query plus a map query.
"""

from __future__ import annotations

import json
import queue
import sys
import time
import uuid
from collections import defaultdict

from . import keys
from .messages import Answer, Command, ErrorReport, MapDistribution, Parse, Question, Status
from .schema import WireError
from .session import Peer

CURRENT_MAP_S = 10.0    # s a new watcher keeps asking the mapper for its current map


def configure(parser, command: str) -> None:
    if command == "say":
        parser.add_argument("text", help='the direction, e.g. "go to the hydrant behind the cone"')
        parser.add_argument("--id", default=None, help="command id (default: a fresh uuid)")
        parser.add_argument("--answer", default=None, metavar="QID",
                            help="send the text as the answer to the policy's question QID (langmap.answer/1 "
                                 "on the answer key) instead of as a direction")
        parser.add_argument("--wait", type=float, default=5.0,
                            help="seconds to wait for a reader of the command key (default %(default)s)")
    elif command == "watch":
        parser.add_argument("--json", action="store_true", help="print each message's raw JSON")
        parser.add_argument("--count", type=int, default=0, help="exit after N messages (default: run until Ctrl-C)")
        parser.add_argument("--timeout", type=float, default=0.0, help="exit after S seconds without a message (0: never)")
        parser.add_argument("--top", type=int, default=3, help="hypotheses per line (default %(default)s)")
        parser.add_argument("--events", action="store_true",
                            help="instead of map updates, a line per status event (decisions, what the language "
                                 "peer heard, arrivals), question (with its options and how to answer) and error")
    elif command == "status":
        parser.add_argument("--json", action="store_true", help="print a JSON object instead of a table")
        parser.add_argument("--timeout", type=float, default=2.0, help="seconds to wait for answers")


def run(args) -> int:
    return {"say": say, "watch": watch, "status": status}[args.command](args)


def _client(args) -> Peer:
    return Peer.from_args(args.command, args, token=False)


def say(args) -> int:
    try:
        if args.answer is not None:
            message = Answer.from_dict({"schema": Answer.SCHEMA, "question_id": args.answer, "text": args.text,
                                        "command_id": args.id})
        else:
            message = Command.from_dict({"schema": Command.SCHEMA, "text": args.text,
                                         "id": args.id or uuid.uuid4().hex[:12]})
    except WireError as exc:
        print(f"langmap say: {exc}", file=sys.stderr)
        return 2
    key, reader = ((keys.answer(args.robot), "policy peer (langmap policy --ask)") if args.answer is not None
                   else (keys.command(args.robot), "language peer"))
    with _client(args) as peer:
        if not peer.put_when_read(key, message, args.wait):
            print(f"langmap say: nobody reads {key} within {args.wait:g} s "
                  f"(is the {reader} running? try --connect)", file=sys.stderr)
            return 1
    if args.answer is not None:
        print(f"sent the answer to question {message.question_id} to {key}: {message.text}")
    else:
        print(f"sent command {message.id} to {key}: {message.text}")
    return 0


def request_parse(peer: Peer, text: str, timeout: float = 10.0) -> Parse:
    """The wire half of `langmap parse --remote`: put a command, await the language peer's parse of it.

    `peer` stays subscribed to the parse stream until it closes: open one for the request.
    """
    command = Command.from_dict({"schema": Command.SCHEMA, "text": text, "id": uuid.uuid4().hex[:12]})
    parses = peer.subscribe(keys.language_parse(peer.robot), None, inbox=queue.Queue())
    if not peer.put_when_read(keys.command(peer.robot), command, timeout):
        raise TimeoutError(f"nobody reads {keys.command(peer.robot)} within {timeout:g} s (is the language peer running?)")
    deadline = time.monotonic() + timeout
    while (left := deadline - time.monotonic()) > 0:
        try:
            _, payload = parses.get(timeout=left)
        except queue.Empty:
            break
        parse = Parse.from_json(payload)
        if parse.command_id == command.id:
            return parse
    raise TimeoutError(f"the language peer did not answer on {keys.language_parse(peer.robot)} within {timeout:g} s")


def most_probable_hypotheses(dist: MapDistribution, top: int = 3) -> list[tuple[str, float, tuple[float, float]]]:
    """Hypothesized labels ranked by the weight of particles that hold them.

    Returns (label, probability that at least one such node exists, weighted mean position).
    """
    mass: dict[str, float] = defaultdict(float)
    where: dict[str, list[float]] = defaultdict(lambda: [0.0, 0.0])
    for particle in dist.particles:
        seen = set()
        for node in particle.nodes:
            if node.status != "hypothesized":
                continue
            if node.label not in seen:
                mass[node.label] += particle.weight
                seen.add(node.label)
            where[node.label][0] += particle.weight * node.mean[0]
            where[node.label][1] += particle.weight * node.mean[1]
    ranked = sorted(mass.items(), key=lambda kv: -kv[1])[:top]
    out = []
    for label, p in ranked:
        total = sum(pt.weight for pt in dist.particles for n in pt.nodes
                    if n.status == "hypothesized" and n.label == label) or 1.0
        out.append((label, p, (where[label][0] / total, where[label][1] / total)))
    return out


def summary_line(dist: MapDistribution, top: int = 3) -> str:
    hyps = most_probable_hypotheses(dist, top)
    text = ", ".join(f"{label} p={p:.2f} @({x:.1f},{y:.1f})" for label, p, (x, y) in hyps) or "none"
    return (f"seq={dist.seq} obs={dist.observation_seq} particles={len(dist.particles)} "
            f"ess={dist.ess:.1f} robot=({dist.robot.x:.2f},{dist.robot.y:.2f},{dist.robot.theta:.2f}) "
            f"hypotheses: {text}")


def watch(args) -> int:
    if args.events:
        return watch_events(args)
    with _client(args) as peer:
        inbox = peer.subscribe(keys.map_distribution(args.robot), None, inbox=queue.Queue())
        current_map(peer, args.robot, inbox, min(args.timeout or CURRENT_MAP_S, CURRENT_MAP_S))
        return _print_lines(inbox, args, "map update",
                            lambda key, payload: summary_line(MapDistribution.from_json(payload), args.top))


def current_map(peer: Peer, robot: str, inbox: queue.Queue, timeout: float) -> None:
    """Start with the current map, so a mapper gone quiet still shows where it stands. A link is
    up before the mapper's queryable is known across it (a query then has no reply at once), so
    it asks again until the mapper answers, an update arrives, or `timeout` s pass."""
    deadline = time.monotonic() + timeout
    if not peer.wait_for_peer(timeout):
        return
    while inbox.empty() and time.monotonic() < deadline:
        replies = [r for r in peer.query(keys.map_query(robot), timeout=max(0.1, deadline - time.monotonic()))
                   if r.ok]
        for reply in replies:
            inbox.put((keys.map_query(robot), reply.payload))
        if replies:
            return
        time.sleep(0.1)


def watch_events(args) -> int:
    decoders = {keys.status(args.robot): Status, keys.question(args.robot): Question,
                keys.errors(args.robot): ErrorReport}
    with _client(args) as peer:
        inbox: queue.Queue = queue.Queue()
        for key in decoders:
            peer.subscribe(key, None, inbox=inbox)
        return _print_lines(inbox, args, "event", lambda key, payload: event_text(decoders[key].from_json(payload)))


def _print_lines(inbox: queue.Queue, args, what: str, line) -> int:
    """Print `line(key, payload)` (the raw JSON with --json) for each message, until --count
    lines (a None line is not printed) or --timeout s without a message (rc 1)."""
    seen = 0
    while not args.count or seen < args.count:
        try:
            key, payload = inbox.get(timeout=args.timeout or None)
        except queue.Empty:
            print(f"langmap watch: no {what} for {args.timeout:g} s", file=sys.stderr)
            return 1
        try:
            text = payload.decode("utf-8", "replace") if args.json else line(key, payload)
        except WireError as exc:
            text = f"invalid message on {key}: {exc}"
        if text is not None:
            seen += 1
            print(text, flush=True)
    return 0


def event_text(message) -> str | None:
    """What a person watching needs of one status, question or error report (None: said elsewhere)."""
    if isinstance(message, Question):
        options = "\n".join(f"  {i}. {o.description}" for i, o in enumerate(message.options, 1))
        return (f"policy asks {message.question_id} (command {message.command_id}): {message.text}\n{options}\n"
                f"  answer: langmap say --answer {message.question_id} \"...\"")
    if isinstance(message, ErrorReport):
        return f"error from {message.component} on {message.key} ({message.field}): {message.reason}"
    d, head = message.detail, f"{message.component} {message.event}"
    if message.event == "question":
        return None                                   # the question itself, with its options, says it
    if message.event == "decision":
        where = f" to {d['target']}" if d.get("target") else ""
        landmark = f" ({d['landmark']})" if d.get("landmark") else ""
        return f"{head}: {d.get('kind')}{where}{landmark}, clause {d.get('sdc')} of {d.get('of')}"
    if message.event == "heard":
        reject = d.get("reject") or {}
        rejects = f", rejects the {reject.get('label')} at {reject.get('place')}" if reject else ""
        control = f", {d['control']}" if d.get("control") else ""
        return f"{head}: {d.get('kind')} to command {d.get('command_id')} (seq {d.get('seq')}{rejects}{control}): {d.get('text')!r}"
    if message.event in ("arrived", "gave_up"):
        reason = f": {d['reason']}" if d.get("reason") else ""
        return f"{head}: command {d.get('command_id')}{reason}"
    shown = ", ".join(f"{k}={v}" for k, v in d.items() if isinstance(v, (str, int, float, bool)) and k != "pose")
    return f"{head}{': ' + shown if shown else ''}"


def live_components(peer: Peer, timeout: float) -> set[str]:
    """Every component alive within `timeout` s. A client linked to the hub first hears only the
    hub's token: peers do not answer for one another, and the links to the others come by gossip
    a moment later. So it keeps asking, for the whole `timeout`, and reports every component that
    answered (well-formed names only: `Peer.alive`)."""
    deadline = time.monotonic() + timeout
    peer.wait_for_peer(timeout)
    seen: set[str] = set()
    while (left := deadline - time.monotonic()) > 0:
        seen |= peer.alive(min(left, 0.5))
        time.sleep(min(0.1, max(deadline - time.monotonic(), 0)))
    return seen


def status(args) -> int:
    with _client(args) as peer:
        alive = sorted(live_components(peer, args.timeout))
        summary = None
        for reply in peer.query(keys.map_query(args.robot) + "?summary", timeout=args.timeout):
            if reply.ok:
                summary = json.loads(reply.payload)
    if args.json:
        print(json.dumps({"robot": args.robot, "alive": alive, "mapper": summary}))
        return 0
    print(f"robot {args.robot}: {len(alive)} peer(s) alive: {', '.join(alive) or 'none'}")
    if summary is None:
        print("mapper: no answer on " + keys.map_query(args.robot))
    else:
        print("mapper: " + " ".join(f"{k}={round(v, 2) if isinstance(v, float) else v}" for k, v in summary.items()
                                    if k != "schema" and not isinstance(v, (list, dict))))
    return 0 if alive else 1
