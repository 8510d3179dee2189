"""The mapper's bounded input queue: under load it coalesces odometry, it never drops input.

Zenoh callbacks only append raw samples (bridge.session.Peer.subscribe with `inbox=`); the
daemon's single worker takes everything waiting at once, decodes and checks it (the input's one
validation: the mapper folds what passed without checking it again), and, when that is a
backlog, folds runs of consecutive observations as one (mapper/coalesce.py). So when input outruns the
filter, the backlog becomes fewer, larger updates instead of a growing lag. If the queue
still fills (the worker stalled, e.g. on a snapshot), the callback compacts it the same way;
only a queue full of what cannot be merged (annotations, bad payloads) refuses a sample,
which the Peer counts and the mapper's summary reports as `dropped`.
"""

from __future__ import annotations

import collections
import queue
import threading
import time
from dataclasses import dataclass
from typing import Callable, Optional

from bridge.schema import WireError

from . import coalesce
from .checks import KINDS


@dataclass
class Entry:
    """One input as the worker will fold it: decoded, or the error that rejected it."""

    key: str
    payload: bytes                      # the (first) raw payload, for error reports
    message: Optional[object] = None    # Observation | Annotations once decoded and checked
    error: Optional[Exception] = None
    observations: int = 0               # raw observations in it (more than 1 when coalesced)
    detections: int = 0                 # raw detections in it
    parts: tuple = ()                   # coalesced: the entries it merges (folded one by one if it fails)

    @property
    def kind(self) -> str:
        return self.key.rsplit("/", 1)[-1]

    @property
    def record(self) -> bytes:
        """What the journal keeps of it: the payload as received. A coalesced entry has no payload
        of its own; it keeps the merged observation, encoded, because that is what is folded
        (replaying its parts one by one would fold different observations, giving another state)."""
        return self.message.to_json().encode("utf-8") if self.parts else self.payload


def decoded(key: str, payload, check: Callable) -> Entry:
    """A raw sample as an Entry; a decode or check failure is kept (reported by the worker)."""
    if isinstance(payload, Entry):
        return payload
    entry = Entry(key, payload)
    try:
        entry.message = check(KINDS[entry.kind].from_json(payload))
    except Exception as exc:
        entry.error = exc
        return entry
    if entry.kind == "observations":
        entry.observations, entry.detections = 1, len(entry.message.detections)
    return entry


def coalesced(entries: list[Entry], check: Callable, limits: dict, gate: float) -> list[Entry]:
    """Runs of consecutive valid observations merged while `_merged` allows."""
    out: list[Entry] = []
    for entry in entries:
        last = out[-1] if out else None
        merged = None if last is None else _merged(last, entry, check, limits, gate)
        if merged is None:
            out.append(entry)
        else:
            out[-1] = Entry(entry.key, last.payload, merged, None, last.observations + entry.observations,
                            last.detections + entry.detections, (last.parts or (last,)) + (entry,))
    return out


def _merged(last: Entry, entry: Entry, check: Callable, limits: dict, gate: float):
    """Two valid observations as one, if `coalesce.mergeable` allows; else None. The merge is an
    input of its own and passes `check` like a decoded one (a carried detection may come closer
    than the mapper's minimum range), or the two stay apart."""
    if not (last.error is None and entry.error is None and last.kind == entry.kind == "observations"
            and coalesce.mergeable(last.message, entry.message, limits)):
        return None
    try:
        return check(coalesce.merge(last.message, entry.message, gate))
    except WireError:
        return None


class Inbox:
    """Raw samples (key, payload) in arrival order, at most `depth` of them, with load figures."""

    def __init__(self, depth: int, backlog: int, check: Callable, limits: dict, gate: float):
        self.depth, self.backlog = depth, backlog   # coalesce when `backlog` samples wait at once
        self.check, self.limits, self.gate = check, limits, gate
        self._items: collections.deque = collections.deque()
        self._cond = threading.Condition()
        self.received = 0                   # samples accepted into the queue
        self.oldest: Optional[float] = None  # monotonic arrival time of the oldest waiting sample
        self.taken_since: Optional[float] = None  # ... and of the oldest in the last batch taken

    def put_nowait(self, item) -> None:
        """The Zenoh callback's only work: append; compact only when full (queue.Full if nothing merges)."""
        with self._cond:
            if len(self._items) >= self.depth:
                self._items = collections.deque((e.key, e) for e in self.process(list(self._items)))
                if len(self._items) >= self.depth:
                    raise queue.Full
            self._items.append(item)
            self.received += 1
            if self.oldest is None:
                self.oldest = time.monotonic()
            self._cond.notify()

    def take(self, timeout: float) -> list[Entry]:
        """Everything waiting, decoded, coalesced if it is a backlog; [] after `timeout` s of silence."""
        with self._cond:
            if not self._items:
                self._cond.wait(timeout)
            items, self._items = list(self._items), collections.deque()
            self.taken_since, self.oldest = self.oldest, None
        return self.process(items) if len(items) >= self.backlog else [decoded(k, p, self.check) for k, p in items]

    def process(self, items: list) -> list[Entry]:
        return coalesced([decoded(k, p, self.check) for k, p in items], self.check, self.limits, self.gate)

    def __len__(self) -> int:
        return len(self._items)

    def waited(self) -> float:
        """Seconds the oldest waiting sample has been queued (0 when empty)."""
        oldest = self.oldest
        return 0.0 if oldest is None else time.monotonic() - oldest
