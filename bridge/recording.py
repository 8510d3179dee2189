"""`langmap record` and `langmap replay`: a robot's whole wire in an MCAP file, and back onto the wire.

A recording is what a debugging session or a regression test needs from a run: every sample
under `langmap/<robot>/**` (docs/architecture.md, the wire), each on its key's MCAP channel,
log time = the moment the recorder received it. A JSON payload with a `schema` tag is written
with JSON message encoding under an MCAP schema of that name, so Foxglove and the `mcap` tools
read it as is; anything else (a bare-text command, a payload a peer would reject) is kept
byte for byte on a schemaless channel, so a replay sends exactly what was heard.

Chunks are closed and flushed at least every `FLUSH_S` seconds: a recorder killed outright
leaves a file that reads up to its last chunk; one stopped by Ctrl-C writes the summary and
footer and leaves a complete file.
"""

from __future__ import annotations

import contextlib
import json
import logging
import math
import queue
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Iterator, Optional

from mcap.exceptions import McapError
from mcap.records import Channel, Message, Schema
from mcap.stream_reader import StreamReader
from mcap.well_known import MessageEncoding, SchemaEncoding
from mcap.writer import Writer

from . import keys
from .session import Peer

log = logging.getLogger(__name__)

FLUSH_S = 1.0                 # longest a received sample waits before it is on disk
CHUNK_BYTES = 256 * 1024      # a chunk also closes when this full
PROGRESS_S = 1.0
RAW_ENCODING = "application/octet-stream"   # payloads that are not a JSON object: kept as received
QUEUE_DEPTH = 100_000


def configure(parser, command: str) -> None:
    if command == "record":
        parser.add_argument("-o", "--output", required=True, metavar="MCAP", help="file to write, e.g. run.mcap")
        parser.add_argument("--duration", type=float, default=0.0,
                            help="stop after S seconds (default: record until Ctrl-C)")
    else:
        parser.add_argument("input", metavar="MCAP", help="a file written by `langmap record`")
        parser.add_argument("--rate", type=float, default=1.0,
                            help="speed against the recorded timing: 2 twice as fast, 0 as fast as possible "
                                 "(each key keeps its order; across keys Zenoh may reorder samples put "
                                 "back to back, so use a rate when their interleaving matters) (default %(default)s)")
        parser.add_argument("--keys", action="append", default=None, metavar="PATTERN",
                            help="replay only keys matching this key expression, relative to langmap/<robot>/ "
                                 "('observations', 'map/**'); repeatable (default: every key)")
        parser.add_argument("--wait", type=float, default=5.0,
                            help="seconds to wait for readers of the replayed keys (default %(default)s)")


def run(args) -> int:
    return record(args) if args.command == "record" else replay(args)


# ---------------------------------------------------------------- writing

def robot_keys(robot: str) -> str:
    """Every key of one robot's wire."""
    return f"{keys.PREFIX}/{keys.check_robot(robot)}/**"


def mcap_schema(tag: str) -> bytes:
    """The JSON Schema of a channel: an object named by its langmap schema tag (JSON is self-describing)."""
    return json.dumps({"title": tag, "type": "object"}).encode()


def schema_tag(payload: bytes) -> Optional[str]:
    """The `schema` tag of a JSON-object payload; "" for a JSON object without one; None when not a JSON object."""
    try:
        data = json.loads(payload)
    except (UnicodeDecodeError, ValueError):
        return None
    if not isinstance(data, dict):
        return None
    tag = data.get("schema")
    return tag if isinstance(tag, str) and tag else ""


class McapRecorder:
    """Writes received samples to an MCAP file: one channel per (key, schema tag), chunks flushed
    every `FLUSH_S` s. Not thread-safe: one thread writes (`Recording` is that thread)."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._file = open(self.path, "wb")
        self._writer = Writer(self._file, chunk_size=CHUNK_BYTES)
        self._writer.start(profile="", library="langmap")
        self._file.flush()    # a file that exists is an MCAP file from the start
        self._schemas: dict[str, int] = {}
        self._channels: dict[tuple[str, Optional[str]], int] = {}
        self._last_flush = time.monotonic()
        self.messages = 0
        self.closed = False

    def _channel(self, key: str, tag: Optional[str]) -> int:
        channel = self._channels.get((key, tag))
        if channel is None:
            if tag is None:
                schema, encoding = 0, RAW_ENCODING
            elif not tag:
                schema, encoding = 0, MessageEncoding.JSON
            else:
                if tag not in self._schemas:
                    self._schemas[tag] = self._writer.register_schema(tag, SchemaEncoding.JSONSchema, mcap_schema(tag))
                schema, encoding = self._schemas[tag], MessageEncoding.JSON
            channel = self._channels[(key, tag)] = self._writer.register_channel(key, encoding, schema)
        return channel

    def write(self, key: str, payload: bytes, received_ns: int) -> None:
        channel = self._channel(key, schema_tag(payload))
        self._writer.add_message(channel, log_time=received_ns, data=payload, publish_time=received_ns,
                                 sequence=self.messages)
        self.messages += 1
        self.flush_if_due()

    def flush_if_due(self) -> None:
        """Close the chunk in progress once it is `FLUSH_S` old, so a kill loses at most that much."""
        if time.monotonic() - self._last_flush >= FLUSH_S:
            self._writer.flush()
            self._last_flush = time.monotonic()

    @property
    def topics(self) -> int:
        return len({key for key, _ in self._channels})

    def close(self) -> None:
        """Write the summary and footer: the file is complete."""
        if self.closed:
            return
        self.closed = True
        self._writer.finish()
        self._file.close()


class _StampedInbox:
    """The subscription's queue, stamping each sample with the time its callback received it."""

    def __init__(self, depth: int = QUEUE_DEPTH):
        self.queue: queue.Queue = queue.Queue(maxsize=depth)

    def put_nowait(self, item: tuple[str, bytes]) -> None:
        self.queue.put_nowait((time.time_ns(), *item))


class Recording:
    """Everything under `langmap/<robot>/**` that `peer` hears, written to `path` by one thread
    until `close()`. The peer must stay open until then."""

    def __init__(self, peer: Peer, path: str | Path, progress=None):
        self.recorder = McapRecorder(path)
        self._inbox = _StampedInbox()
        self._progress = progress
        self._peer = peer
        self._stop = threading.Event()
        self._heard: set[str] = set()
        self._heard_changed = threading.Condition()
        self.started = time.monotonic()
        peer.subscribe(robot_keys(peer.robot), None, inbox=self._inbox)
        self._thread = threading.Thread(target=self._work, name=f"record:{path}", daemon=True)
        self._thread.start()

    def _work(self) -> None:
        shown = 0.0
        while True:
            try:
                received_ns, key, payload = self._inbox.queue.get(timeout=0.1)
                self.recorder.write(key, payload, received_ns)
                if key not in self._heard:
                    with self._heard_changed:
                        self._heard.add(key)
                        self._heard_changed.notify_all()
            except queue.Empty:
                if self._stop.is_set():
                    break
                self.recorder.flush_if_due()
            if self._progress is not None and time.monotonic() - shown >= PROGRESS_S:
                shown = time.monotonic()
                self._progress(self.line())
        self.recorder.close()

    def wait_for(self, key: str, timeout: float) -> bool:
        """True once a sample on `key` is recorded; False after `timeout` s."""
        with self._heard_changed:
            return self._heard_changed.wait_for(lambda: key in self._heard, timeout)

    def line(self) -> str:
        size = self.recorder.path.stat().st_size if self.recorder.path.exists() else 0
        dropped = f", {self._peer.dropped} lost to a full queue" if self._peer.dropped else ""
        return (f"recorded {self.recorder.messages} messages on {self.recorder.topics} keys, "
                f"{size / 1024:.0f} KiB, {time.monotonic() - self.started:.0f} s{dropped}")

    def close(self) -> None:
        """Write what is queued, then the summary and footer."""
        self._stop.set()
        self._thread.join()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


@contextlib.contextmanager
def recording_of_run(peer: Peer, path: Optional[str], timeout: float = 5.0):
    """Record a run that is about to start (`langmap follow --record`; nothing when `path` is None).

    Waits for the robot's observation first: the robot republishes its latest while idle
    (docs/contracts.md, the follow loop), so the recording holds what a replay into a fresh
    mapper needs, from before the first command.
    """
    if path is None:
        yield None
        return
    with Recording(peer, path) as recording:
        if not recording.wait_for(keys.observations(peer.robot), timeout):
            log.warning("recording %s: no observation within %g s; a replay will miss the robot's start",
                        path, timeout)
        yield recording


def progress_printer(stream=sys.stderr):
    """Rewrite one line on a terminal; elsewhere, print a line every 10 updates."""
    count = [0]

    def show(text: str) -> None:
        if stream.isatty():
            print("\r" + text, end="", file=stream, flush=True)
        elif count[0] % 10 == 0:
            print(text, file=stream, flush=True)
        count[0] += 1
    return show


def record(args) -> int:
    if args.duration < 0 or not math.isfinite(args.duration):
        print("langmap record: --duration must be a non-negative number of seconds", file=sys.stderr)
        return 2
    try:
        peer = Peer.from_args("record", args, token=False)
    except (OSError, ValueError) as exc:
        print(f"langmap record: {exc}", file=sys.stderr)
        return 1
    with peer:
        try:
            recording = Recording(peer, args.output, progress_printer())
        except OSError as exc:
            print(f"langmap record: cannot write {args.output}: {exc}", file=sys.stderr)
            return 1
        print(f"recording {robot_keys(args.robot)} to {args.output} (Ctrl-C to stop)", file=sys.stderr, flush=True)
        try:
            deadline = time.monotonic() + args.duration if args.duration else math.inf
            while time.monotonic() < deadline:
                time.sleep(min(0.2, max(deadline - time.monotonic(), 0.0)))
        except KeyboardInterrupt:
            pass
        finally:
            recording.close()
        print(f"\n{recording.line()}: {args.output} closed", file=sys.stderr)
    return 0


# ---------------------------------------------------------------- reading

@dataclass
class Recorded:
    """One recorded sample: its key, when it was received (ns since the epoch), its payload as received."""

    key: str
    log_time: int
    payload: bytes
    schema: str    # the MCAP schema name: the langmap schema tag, "" for none


@dataclass
class RecordedFile:
    messages: list[Recorded]
    complete: bool      # False: the recorder was killed; what was read ends at its last whole chunk


def read_recording(path: str | Path) -> RecordedFile:
    """Every message of an MCAP file in log-time order, also from a file whose writer died
    (no summary or footer; a torn last chunk is left out)."""
    schemas: dict[int, str] = {}
    channels: dict[int, Channel] = {}
    messages: list[Recorded] = []
    complete = started = False
    with open(path, "rb") as stream:
        try:
            for record in StreamReader(stream).records:
                started = True
                if isinstance(record, Schema):
                    schemas[record.id] = record.name
                elif isinstance(record, Channel):
                    channels[record.id] = record
                elif isinstance(record, Message):
                    channel = channels.get(record.channel_id)
                    if channel is None:
                        raise McapError(f"message on channel {record.channel_id}, which no record declares")
                    messages.append(Recorded(channel.topic, record.log_time, record.data,
                                             schemas.get(channel.schema_id, "")))
            complete = True
        except Exception as exc:   # the end of a killed recording: EndOfFile, or a torn chunk's zstd error
            if not started:
                raise ValueError(f"{path}: not a readable MCAP file ({exc})") from exc
    messages.sort(key=lambda m: m.log_time)
    return RecordedFile(messages, complete)


def key_matches(pattern: str, key: str) -> bool:
    """Zenoh key-expression matching of chunks: `*` is one chunk, `**` any number (also none)."""
    def match(p: list[str], k: list[str]) -> bool:
        if not p:
            return not k
        if p[0] == "**":
            return any(match(p[1:], k[i:]) for i in range(len(k) + 1))
        return bool(k) and (p[0] == "*" or p[0] == k[0]) and match(p[1:], k[1:])
    return match(pattern.strip("/").split("/"), key.split("/"))


def relative_key(key: str) -> Optional[str]:
    """`langmap/<robot>/<rest>` → `<rest>`; None for a key outside the langmap space."""
    parts = key.split("/", 2)
    return parts[2] if len(parts) == 3 and parts[0] == keys.PREFIX else None


def select(messages: Iterable[Recorded], patterns: Optional[list[str]]) -> Iterator[tuple[str, Recorded]]:
    """(key relative to the robot, message) for each message whose key matches one of `patterns`
    (all, when none are given)."""
    for message in messages:
        rest = relative_key(message.key)
        if rest is not None and (not patterns or any(key_matches(p, rest) for p in patterns)):
            yield rest, message


def publish(peer: Peer, selected: list[tuple[str, Recorded]], rate: float, progress=None) -> int:
    """Put each message under `peer`'s robot at its recorded offset divided by `rate` (0: at once,
    waiting out congestion instead of dropping); returns how many were put."""
    prefix = f"{keys.PREFIX}/{peer.robot}/"
    start, first = time.monotonic(), (selected[0][1].log_time if selected else 0)
    for count, (rest, message) in enumerate(selected, 1):
        if rate > 0:
            delay = start + (message.log_time - first) / 1e9 / rate - time.monotonic()
            if delay > 0:
                time.sleep(delay)
        peer.put(prefix + rest, message.payload, block=True)
        if progress is not None and count % 100 == 0:
            progress(f"replayed {count}/{len(selected)} messages, {time.monotonic() - start:.0f} s")
    return len(selected)


def replay(args) -> int:
    if not (args.rate >= 0 and math.isfinite(args.rate)):
        print("langmap replay: --rate must be 0 (as fast as possible) or a positive speed", file=sys.stderr)
        return 2
    try:
        recorded = read_recording(args.input)
    except (OSError, ValueError) as exc:
        print(f"langmap replay: {exc}", file=sys.stderr)
        return 1
    if not recorded.complete:
        print(f"langmap replay: {args.input} ends without its summary (the recorder was killed); "
              f"replaying the {len(recorded.messages)} messages of its whole chunks", file=sys.stderr)
    selected = list(select(recorded.messages, args.keys))
    if not selected:
        print(f"langmap replay: no message of {args.input} matches {', '.join(args.keys or ['**'])}", file=sys.stderr)
        return 1
    with Peer.from_args("replay", args, token=False) as peer:
        unread = _wait_for_readers(peer, sorted({rest for rest, _ in selected}), args.wait)
        if unread:
            print(f"langmap replay: nobody reads {', '.join(unread)} (its messages go to no one)", file=sys.stderr)
        count = publish(peer, selected, args.rate, progress_printer())
    print(f"\nreplayed {count} messages from {args.input}", file=sys.stderr)
    return 0


def _wait_for_readers(peer: Peer, rests: list[str], timeout: float) -> list[str]:
    """The keys (relative) with no reader linked to `peer` within `timeout` s in all."""
    deadline = time.monotonic() + timeout
    return [rest for rest in rests
            if not peer.wait_for_reader(f"{keys.PREFIX}/{peer.robot}/{rest}", max(deadline - time.monotonic(), 0.2))]
