"""What the console accepts from a browser, checked before anything happens.

A websocket frame is a JSON object: `{"type": "say", "text": ...}` sends a direction (the same
command `langmap say` puts, docs/architecture.md, the wire), `{"type": "answer", "question_id":
..., "text": ...}` answers the policy's question (as `langmap say --answer`), `{"type": "seek", "index": N}` looks
back at frame N of the history, `{"type": "live"}` follows the stream again. Anything else, too
large, or too frequent is refused with a reason the page shows, and changes nothing.
"""

from __future__ import annotations

import json
import time
import uuid
from dataclasses import dataclass
from typing import Optional

from ..messages import Answer, Command
from ..schema import WireError

MAX_FRAME_BYTES = 8192      # a direction is at most 2,000 characters; this leaves room for UTF-8
FRAMES_PER_S = 20.0         # sustained frames a page may send...
FRAME_BURST = 40            # ...with bursts up to this many
SAYS_PER_S = 1.0            # directions: one a second...
SAY_BURST = 3               # ...three at once at most


class Refused(ValueError):
    """A browser frame the console will not act on; the message is what the page shows."""


class Flood(Refused):
    """More frames than a page may send: the page is told at most once a second."""


@dataclass
class Say:
    command: Command


@dataclass
class Reply:
    answer: Answer


@dataclass
class Seek:
    index: int


@dataclass
class Live:
    pass


class TokenBucket:
    """`rate` per second, `burst` at once: `take()` is False when the bucket is empty."""

    def __init__(self, rate: float, burst: int, clock=time.monotonic):
        self.rate, self.burst, self.clock = rate, burst, clock
        self.tokens, self.at = float(burst), clock()

    def take(self) -> bool:
        now = self.clock()
        self.tokens = min(self.burst, self.tokens + (now - self.at) * self.rate)
        self.at = now
        if self.tokens < 1.0:
            return False
        self.tokens -= 1.0
        return True


def parse_frame(text: str) -> Say | Reply | Seek | Live:
    """The request a text frame makes, or `Refused` naming what is wrong with it."""
    size = len(text.encode("utf-8", "replace"))
    if size > MAX_FRAME_BYTES:
        raise Refused(f"frame of {size} bytes refused: at most {MAX_FRAME_BYTES} are accepted")
    try:
        data = json.loads(text)
    except ValueError as exc:
        raise Refused(f"frame refused: not JSON ({exc})") from None
    if not isinstance(data, dict):
        raise Refused("frame refused: must be a JSON object with a 'type'")
    kind = data.get("type")
    if kind == "say":
        raw = data.get("text")
        if not isinstance(raw, str):
            raise Refused("direction refused: 'text' must be a string")
        try:
            command = Command.from_dict({"schema": Command.SCHEMA, "text": raw, "id": uuid.uuid4().hex[:12]})
        except WireError as exc:
            raise Refused(f"direction refused: {exc}") from None
        return Say(command)
    if kind == "answer":
        try:
            answer = Answer.from_dict({"schema": Answer.SCHEMA, "question_id": data.get("question_id"),
                                       "text": data.get("text")})
        except WireError as exc:
            raise Refused(f"answer refused: {exc}") from None
        return Reply(answer)
    if kind == "seek":
        index = data.get("index")
        if type(index) is not int or index < 0:
            raise Refused("seek refused: 'index' must be a non-negative integer")
        return Seek(index)
    if kind == "live":
        return Live()
    raise Refused(f"frame refused: unknown type {kind!r} (say, answer, seek or live)")


class Gate:
    """One connection's limits: frames at all, directions in particular."""

    def __init__(self, clock=time.monotonic):
        self.frames = TokenBucket(FRAMES_PER_S, FRAME_BURST, clock)
        self.says = TokenBucket(SAYS_PER_S, SAY_BURST, clock)

    def admit(self, text: Optional[str]) -> Say | Reply | Seek | Live:
        """The request of one frame (`None`: a binary frame), or `Refused`."""
        if not self.frames.take():
            raise Flood(f"too many frames: at most {FRAMES_PER_S:g} a second; ignored")
        if text is None:
            raise Refused("binary frame refused: the console takes JSON text frames")
        request = parse_frame(text)
        if isinstance(request, (Say, Reply)) and not self.says.take():
            what = "direction" if isinstance(request, Say) else "answer"
            raise Refused(f"{what} refused: at most {SAYS_PER_S:g} a second (burst {SAY_BURST})")
        return request
