"""User-side wire tools: `langmap say`, `langmap watch`, `langmap status`.

They are ordinary Zenoh peers: `say` is one put on the command key, `watch` one
subscriber on the distribution stream, `status` a liveliness query plus a map query.
"""

from __future__ import annotations

import json
import queue
import sys
import time
import uuid
from collections import defaultdict

import zenoh

from . import keys
from .messages import Command, MapDistribution, Parse
from .schema import WireError
from .session import credentials_from_args, open_session, wait_for_peer


def configure(parser, command: str) -> None:
    if command == "say":
        parser.add_argument("text", help='the direction, e.g. "go to the hydrant behind the cone"')
        parser.add_argument("--id", default=None, help="command id (default: a fresh uuid)")
        parser.add_argument("--wait", type=float, default=5.0,
                            help="seconds to wait for a reader of the command key (default %(default)s)")
    elif command == "watch":
        parser.add_argument("--json", action="store_true", help="print each message's raw JSON")
        parser.add_argument("--count", type=int, default=0, help="exit after N messages (default: run until Ctrl-C)")
        parser.add_argument("--timeout", type=float, default=0.0, help="exit after S seconds without a message (0: never)")
        parser.add_argument("--top", type=int, default=3, help="hypotheses per line (default %(default)s)")
    elif command == "status":
        parser.add_argument("--json", action="store_true", help="print a JSON object instead of a table")
        parser.add_argument("--timeout", type=float, default=2.0, help="seconds to wait for answers")


def run(args) -> int:
    return {"say": say, "watch": watch, "status": status}[args.command](args)


def _session(args):
    return open_session(args.config, args.listen, args.connect, credentials_from_args(args))


def put_when_read(session: zenoh.Session, key: str, payload: str, wait: float) -> bool:
    """Put once a reader of `key` is linked to us; False if none appears within `wait` s.

    Zenoh peers do not forward for each other, so a put made before gossip has linked us to
    the reader (the language peer, say) would be lost.
    """
    publisher = session.declare_publisher(key, encoding=zenoh.Encoding.APPLICATION_JSON)
    try:
        deadline = time.monotonic() + wait
        while not publisher.matching_status.matching:
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.05)
        publisher.put(payload)
        return True
    finally:
        publisher.undeclare()


def say(args) -> int:
    try:
        command = Command.from_dict({"schema": Command.SCHEMA, "text": args.text, "id": args.id or uuid.uuid4().hex[:12]})
    except WireError as exc:
        print(f"langmap say: {exc}", file=sys.stderr)
        return 2
    key = keys.command(args.robot)
    with _session(args) as session:
        if not put_when_read(session, key, command.to_json(), args.wait):
            print(f"langmap say: nobody reads {key} within {args.wait:g} s "
                  f"(is the language peer running? try --connect)", file=sys.stderr)
            return 1
    print(f"sent command {command.id} to {keys.command(args.robot)}: {command.text}")
    return 0


def request_parse(session: zenoh.Session, robot: str, text: str, timeout: float = 10.0) -> Parse:
    """The wire half of `langmap parse --remote`: put a command, await the language peer's parse of it."""
    command = Command.from_dict({"schema": Command.SCHEMA, "text": text, "id": uuid.uuid4().hex[:12]})
    replies: queue.Queue = queue.Queue()
    subscriber = session.declare_subscriber(keys.language_parse(robot), lambda s: replies.put(s.payload.to_bytes()))
    try:
        if not put_when_read(session, keys.command(robot), command.to_json(), timeout):
            raise TimeoutError(f"nobody reads {keys.command(robot)} within {timeout:g} s (is the language peer running?)")
        deadline = time.monotonic() + timeout
        while (left := deadline - time.monotonic()) > 0:
            try:
                parse = Parse.from_json(replies.get(timeout=left))
            except queue.Empty:
                break
            if parse.command_id == command.id:
                return parse
        raise TimeoutError(f"the language peer did not answer on {keys.language_parse(robot)} within {timeout:g} s")
    finally:
        subscriber.undeclare()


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
    inbox: queue.Queue = queue.Queue()
    with _session(args) as session:
        session.declare_subscriber(keys.map_distribution(args.robot),
                                   lambda s: inbox.put(s.payload.to_bytes()))
        # start with the current map, so a quiet mapper still shows where it stands
        if wait_for_peer(session, 2.0):
            for reply in session.get(keys.map_query(args.robot), timeout=2.0):
                if reply.ok:
                    inbox.put(reply.ok.payload.to_bytes())
        seen = 0
        while not args.count or seen < args.count:
            try:
                payload = inbox.get(timeout=args.timeout or None)
            except queue.Empty:
                print(f"langmap watch: no map update for {args.timeout:g} s", file=sys.stderr)
                return 1
            seen += 1
            if args.json:
                print(payload.decode("utf-8", "replace"), flush=True)
                continue
            try:
                print(summary_line(MapDistribution.from_json(payload), args.top), flush=True)
            except WireError as exc:
                print(f"invalid map message: {exc}", flush=True)
    return 0


def status(args) -> int:
    with _session(args) as session:
        wait_for_peer(session, args.timeout)
        alive = sorted(str(r.ok.key_expr).rsplit("/", 1)[-1]
                       for r in session.liveliness().get(keys.alive(args.robot), timeout=args.timeout) if r.ok)
        summary = None
        for reply in session.get(keys.map_query(args.robot) + "?summary", timeout=args.timeout):
            if reply.ok:
                summary = json.loads(reply.ok.payload.to_bytes())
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
