"""The language peer (thesis Fig. 5.3, the NLU module) on the wire: the package's only Zenoh shell.

Each command put on `langmap/<robot>/command` (plain text or JSON `{"text", "id"}`) is
read into a `Parse`, published on `language/parse`, and its annotations on `annotations`,
both under the command's id (a counter id when the user gave none). A command that cannot
be read is reported on `errors` (Peer.subscribe reports what a handler raises) and the
peer keeps serving. The last command it read stays open until the policy reports it `arrived` or
`gave_up`; a policy that (re)starts meanwhile, saying `ready`, is sent its parse again, so a
policy killed mid-command picks the command up where the robot stands (docs/reliability.md).
"""

from __future__ import annotations

import itertools
import sys
import threading
from typing import Optional

from bridge import keys
from bridge.messages import Command, Parse, Status
from bridge.schema import WireError
from bridge.session import Peer, StopSignal

from .reading import read
from .lexicon import lexicon

COMPONENT = "language"
ENDED = ("arrived", "gave_up")     # the policy's events that close a command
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
        self.open: Optional[Parse] = None    # the last command read, until the policy ends it
        peer.subscribe(keys.command(peer.robot), self.handle)
        peer.subscribe(keys.status(peer.robot), self.on_status)

    def handle(self, key: str, payload: bytes) -> None:
        if self._closed.is_set():
            return
        command = decode_command(payload)
        command_id = command.id if command.id is not None else f"cmd-{next(self._ids)}"
        parse = read(command.text, command_id)
        if not parse.sdcs:
            raise WireError("text", "; ".join(parse.warnings))
        Parse.from_json(parse.to_json())   # what every receiver will check: refused here, named, if it fails
        self.open = parse
        self.peer.put(keys.language_parse(self.peer.robot), parse)
        self.peer.put(keys.annotations(self.peer.robot), parse.annotations)
        self.peer.status("parsed", command_id=command_id, sdcs=len(parse.sdcs),
                         entities=len(parse.annotations.entities), warnings=parse.warnings)

    def on_status(self, key: str, payload: bytes) -> None:
        """Close the open command when the policy ends it; send it again to a policy that starts."""
        status = Status.from_json(payload)
        parse = self.open
        if self._closed.is_set() or status.component != "policy" or parse is None:
            return
        if status.event in ENDED and status.detail.get("command_id") == parse.command_id:
            self.open = None
        elif status.event == "ready":
            self.peer.put_when_read(keys.language_parse(self.peer.robot), parse, RESEND_WAIT_S)
            self.peer.status("resent", command_id=parse.command_id)

    def close(self) -> None:
        self._closed.set()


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
