"""The language peer (thesis Fig. 5.3, the NLU module) on the wire: the package's only Zenoh shell.

Each command put on `langmap/<robot>/command` (plain text or JSON `{"text", "id"}`) is
read into a `Parse`, published on `language/parse`, and its annotations on `annotations`,
both under the command's id (a counter id when the user gave none). A command that cannot
be read is reported on `errors` (Peer.subscribe reports what a handler raises) and the
peer keeps serving. The last command it read stays open until the policy reports it `arrived` or
`gave_up`; a policy that (re)starts meanwhile, saying `ready`, is sent its parse again, and the
additions and corrections said since, so a policy killed mid-command picks the command up where
the robot stands (docs/reliability.md).

While a command is open, an utterance may add to it instead (language/utterance.py): it is
read against what the policy last said it was doing (its `decision` status, asked of its
`policy/decision` queryable when the utterance comes, the status stream otherwise) and
published under the open command's id with the next annotations `seq`. A correction said just
after the robot arrived ("not that one" at the wrong hydrant) reopens the command it arrived
in. Its own `id`, if any, is taken as the utterance's (`langmap say` gives every put a fresh
one), unless it names another command this peer has read: that one is not running, and the
utterance is refused. Every utterance is acknowledged with a `heard` status naming its kind.
"""

from __future__ import annotations

import dataclasses
import itertools
import queue
import sys
import threading
from typing import Optional

from bridge import keys
from bridge.messages import Command, Parse, Status
from bridge.schema import WireError
from bridge.session import QUEUE_DEPTH, Peer, StopSignal

from .lexicon import lexicon
from .reading import read
from .utterance import Running, classify, read_utterance

COMPONENT = "language"
ENDED = ("arrived", "gave_up")     # the policy's events that close a command
REMEMBERED = 1024                  # command ids kept, to refuse an utterance to one that is over
DECISION_QUERY_S = 1.0             # for the policy to say what it is doing when an utterance comes
RESEND_WAIT_S = 5.0                # for the restarted policy's parse subscription to reach us


def decode_command(payload: bytes | str) -> Command:
    """A command from a wire payload; WireError naming the problem otherwise."""
    if isinstance(payload, (bytes, bytearray)):
        try:
            payload = bytes(payload).decode("utf-8")
        except UnicodeDecodeError as exc:
            raise WireError("text", f"command is not UTF-8 ({exc.reason} at byte {exc.start})") from None
    return Command.from_payload(payload)


class LanguageService:
    """Subscribed to the command key of `peer`'s robot; `close()` stops answering."""

    def __init__(self, peer: Peer):
        self.peer = peer
        self._ids = itertools.count(1)
        self._closed = threading.Event()
        self.running: Optional[Running] = None   # the open command, its utterances and the policy's last decision
        self.arrived: Optional[Running] = None   # the last command the policy said it arrived in: a correction reopens it
        self.said: list[Parse] = []              # the last command's additions and corrections, for a policy that restarts
        self._read: dict[str, None] = {}         # the ids of the last REMEMBERED commands read, oldest first
        self._lock = threading.Lock()
        # one inbox, one worker: an utterance is read against the decisions that arrived before it
        self._inbox: queue.Queue = queue.Queue(maxsize=QUEUE_DEPTH)
        self._handlers = {keys.command(peer.robot): self.handle, keys.status(peer.robot): self.on_status}
        for key in self._handlers:
            peer.subscribe(key, None, inbox=self._inbox)
        self._worker = threading.Thread(target=self._serve, name="language", daemon=True)
        self._worker.start()

    def _serve(self) -> None:
        while not self._closed.is_set():
            try:
                key, payload = self._inbox.get(timeout=0.1)
            except queue.Empty:
                continue
            try:
                self._handlers[key](key, payload)
            except Exception as exc:  # a bad message must never stop the peer
                self.peer.report_error(key, exc, payload)

    def handle(self, key: str, payload: bytes) -> None:
        if self._closed.is_set():
            return
        command = decode_command(payload)
        with self._lock:
            running = self.running
        utterance = classify(command.text, running is not None)
        if utterance.kind != "command" and running is not None:
            running = self._catch_up(running)
        if utterance.kind == "command":
            parse = self._command(command)
        elif running is None and self.arrived is not None and utterance.kind == "correction" \
                and utterance.control != "stop":
            parse = self._addition(command, self.arrived)
            with self._lock:           # "not that one" said at the wrong one: its command goes on
                self.running, self.arrived = self.arrived, None
        else:
            parse = self._addition(command, running)
        reject = parse.annotations.reject
        self.peer.status("heard", kind=parse.kind, command_id=parse.command_id, seq=parse.annotations.seq,
                         control=parse.control, text=command.text[:200],
                         reject=None if reject is None else {"label": reject.label, "place": reject.place})
        self._publish(parse)
        if parse.control is None and parse.kind != "command":
            self.said.append(parse)
        if parse.kind == "command":
            self.peer.status("parsed", command_id=parse.command_id, sdcs=len(parse.sdcs),
                             entities=len(parse.annotations.entities), warnings=parse.warnings)

    def _command(self, command: Command) -> Parse:
        """The parse of a new command, which is now the open one."""
        command_id = command.id if command.id is not None else f"cmd-{next(self._ids)}"
        parse = read(command.text, command_id)
        if not parse.sdcs:
            raise WireError("text", "; ".join(parse.warnings))
        Parse.from_json(parse.to_json())   # what every receiver will check: refused here, named, if it fails
        with self._lock:
            self.running, self.arrived, self.said = Running(parse), None, []
            self._read[command_id] = None
            while len(self._read) > REMEMBERED:
                del self._read[next(iter(self._read))]
        return parse

    def _addition(self, command: Command, running: Optional[Running]) -> Parse:
        """The parse of an utterance that adds to the open command; refused, naming the field, when
        none is open or `id` names another command."""
        if command.id is not None and command.id in self._read and (
                running is None or command.id != running.parse.command_id):
            raise WireError("id", f"command {command.id!r} is not running (the running one is "
                                  f"{running.parse.command_id if running else None!r})")
        if running is None:
            raise WireError("text", f"{command.text[:60]!r} adds to a running command, and none is running: "
                                    "say where to go first (e.g. 'go to the hydrant')")
        parse = read_utterance(command.text, running)
        Parse.from_json(parse.to_json())
        with self._lock:
            if self.running is not None and self.running.parse.command_id == parse.command_id:
                self.running = dataclasses.replace(self.running, seq=parse.annotations.seq)
            elif self.arrived is not None and self.arrived.parse.command_id == parse.command_id:
                self.arrived = dataclasses.replace(self.arrived, seq=parse.annotations.seq)
        return parse

    def _publish(self, parse: Parse) -> None:
        self.peer.put(keys.language_parse(self.peer.robot), parse)
        self.peer.put(keys.annotations(self.peer.robot), parse.annotations)

    def on_status(self, key: str, payload: bytes) -> None:
        """Close the open command when the policy ends it; send it again to a policy that starts."""
        status = Status.from_json(payload)
        running = self.running
        parse = running.parse if running is not None else None
        if self._closed.is_set() or status.component != "policy" or parse is None:
            return
        ours = status.detail.get("command_id") == parse.command_id
        if status.event in ENDED and ours:
            with self._lock:
                self.arrived = self.running if status.event == "arrived" else None
                self.running = None
        elif status.event == "decision" and ours:
            self._heading(status.detail)
        elif status.event == "ready":
            key = keys.language_parse(self.peer.robot)
            if self.peer.put_when_read(key, parse, RESEND_WAIT_S):
                for utterance in self.said:       # "stop" ended the command; "go back" was done once
                    self.peer.put(key, utterance)
            self.peer.status("resent", command_id=parse.command_id, utterances=len(self.said))

    def _catch_up(self, running: Running) -> Running:
        """`running` with the policy's latest decision, asked of the policy: the user said this
        utterance on seeing a decision whose status may not have reached this peer yet (Zenoh
        orders messages per publisher, not across them)."""
        for reply in self.peer.query(keys.policy_decision(self.peer.robot), timeout=DECISION_QUERY_S):
            try:
                status = Status.from_json(reply.payload) if reply.ok else None
            except WireError:
                continue
            if status is not None and status.event == "decision" \
                    and status.detail.get("command_id") == running.parse.command_id:
                self._heading(status.detail)
        with self._lock:
            return self.running or running

    def _heading(self, detail: dict) -> None:
        """What the policy's decision says the robot does now: the clause (1-based `sdc`), its
        landmark, the place the move targets or, for a stop, where the robot is."""
        sdc, landmark = detail.get("sdc"), detail.get("landmark")
        place = detail.get("target") or detail.get("place")
        with self._lock:
            if self.running is None:
                return
            self.running = dataclasses.replace(
                self.running, sdc_index=sdc - 1 if type(sdc) is int and sdc >= 1 else self.running.sdc_index,
                landmark=landmark if isinstance(landmark, str) else None,
                place=place if isinstance(place, str) else self.running.place)

    def close(self) -> None:
        self._closed.set()
        self._worker.join(timeout=2)


def serve(peer: Peer) -> LanguageService:
    """Declare the language peer's subscription on an open Peer (docs/contracts.md).

    Subscribes first, then loads WordNet (seconds): a command that arrives meanwhile waits
    in the queue instead of being missed.
    """
    service = LanguageService(peer)
    lexicon()
    return service


def configure(parser, command: str) -> None:
    parser.epilog = ("Reads commands on langmap/<robot>/command; publishes langmap/<robot>/language/parse "
                     "and langmap/<robot>/annotations.")


def run(args) -> int:
    stop = StopSignal()
    lexicon()
    # alive only once subscribed: a command put by anyone who sees "language" alive is read
    with Peer.from_args(COMPONENT, args, token=False) as peer:
        service = serve(peer)
        peer.announce()
        peer.status("ready")
        print(f"language: reading commands on {keys.command(args.robot)}; parses on "
              f"{keys.language_parse(args.robot)}, annotations on {keys.annotations(args.robot)}"
              + ("" if lexicon() else " (no WordNet: string matching only)"), file=sys.stderr, flush=True)
        try:
            stop.wait()
        finally:
            service.close()
    return 0
