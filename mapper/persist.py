"""Crash safety for the mapper: journal every accepted input, snapshot, restore + replay.

The core is deterministic per seed (one seeded generator, no clock, inputs folded in order),
so the state is a function of the inputs: a snapshot of the Mapper plus the journal of inputs
folded since reproduces the state exactly. An ISAM2 does not pickle, so a snapshot holds each
Track's factors and estimate and restoring rebuilds the solvers (mapper/particles.py). A
rebuilt solver agrees with the original only to round-off, so after writing a snapshot the
live mapper continues from its own restored copy: the live run and any later restart then
fold the same inputs into the same state, bit for bit.

A journal record is the accepted input's payload as received (a coalesced observation, which
has no payload of its own, is journaled as the merge that was folded: mapper/inbox.py
`Entry.record`). The edge admitted it under the same limits (they are in the fingerprint),
so replay decodes it and folds it without checking it again.

Files in the state directory: `snapshot.pickle` (written atomically; it is trusted state,
keep the directory private to the mapper's user) and `journal.log`, whose first record names
the snapshot epoch it continues. The journal is written to the OS at once (`kill -9` loses
nothing) and fsync'd in batches (mapper/journal.py); `sync()` also fsyncs when input pauses.
"""

from __future__ import annotations

import json
import logging
import pickle
from pathlib import Path
from typing import Callable, Optional

from bridge.messages import MapDistribution

from .checks import KINDS
from .core import Mapper
from .journal import Journal, Recovery, write_atomically

log = logging.getLogger(__name__)

SNAPSHOT, JOURNAL = "snapshot.pickle", "journal.log"
EPOCH = "epoch"


class Persistent:
    """A Mapper whose inputs are journaled before they are folded, restored from `state_dir` on start."""

    def __init__(self, state_dir: str | Path, make_mapper: Callable[[], Mapper], fingerprint: dict,
                 snapshot_every: int, fsync_every: int, fsync_interval: float):
        self.dir = Path(state_dir)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.fingerprint = json.loads(json.dumps(fingerprint, sort_keys=True))
        self.snapshot_every = snapshot_every
        self.journal = Journal(self.dir / JOURNAL, fsync_every, fsync_interval)
        self.since_snapshot = 0
        self._dirty = False
        self.mapper, self.epoch = self._load(make_mapper)
        self.recovery, self.replayed = self._replay()

    def _load(self, make_mapper) -> tuple[Mapper, Optional[int]]:
        path = self.dir / SNAPSHOT
        if not path.exists():
            return make_mapper(), None
        state = pickle.loads(path.read_bytes())
        if state["fingerprint"] != self.fingerprint:
            differ = sorted(k for k in set(state["fingerprint"]) | set(self.fingerprint)
                            if state["fingerprint"].get(k) != self.fingerprint.get(k))
            raise ValueError(f"state dir {self.dir}: written by a mapper with other {', '.join(differ)}; "
                             f"start with the same parameters or another --state-dir")
        return state["mapper"], state["epoch"]

    def _replay(self) -> tuple[Recovery, int]:
        """Fold the journal's records after the snapshot; a bad tail was cut by `recover`."""
        records, recovery = self.journal.recover()
        if recovery.cut_bytes:
            log.error("journal %s: %s; cut %d bytes, kept %d records", self.journal.path, recovery.reason,
                      recovery.cut_bytes, recovery.records)
        head = records[0] if records else None
        if head is not None and head[0] != EPOCH:
            raise ValueError(f"journal {self.journal.path}: the first record is {head[0]!r}, not the epoch")
        continues = head is not None and self.epoch is not None and int(head[1]) == self.epoch
        if head is not None and self.epoch is None:
            raise ValueError(f"journal {self.journal.path} continues snapshot {int(head[1])}, "
                             f"but {self.dir / SNAPSHOT} is missing")
        if head is not None and int(head[1]) > self.epoch:
            raise ValueError(f"journal {self.journal.path} continues snapshot {int(head[1])}, newer than "
                             f"{self.dir / SNAPSHOT} ({self.epoch})")
        replayed = 0
        for kind, payload in (records[1:] if continues else []):
            try:
                self.mapper.fold_admitted(KINDS[kind].from_json(payload))
            except Exception as exc:  # it failed the same way when it was live, and changed nothing
                log.debug("journal record %d (%s) refused again: %s", replayed + 1, kind, exc)
            replayed += 1
        self.since_snapshot = replayed
        if not continues:   # a fresh directory, or a journal the snapshot already covers
            self.snapshot()
        return recovery, replayed

    def fold(self, kind: str, record: bytes, message) -> MapDistribution:
        """Journal an admitted input's `record` (the bytes `message` was decoded from), then fold
        `message`; every `snapshot_every` records, snapshot."""
        self.journal.append(kind, record)
        self._dirty = True
        dist = self.mapper.fold_admitted(message)
        self.since_snapshot += 1
        if self.since_snapshot >= self.snapshot_every:
            self.snapshot()
        return dist

    def snapshot(self) -> None:
        """Write the state, start the next journal epoch, and continue from the restored copy."""
        epoch = 0 if self.epoch is None else self.epoch + 1
        blob = pickle.dumps({"epoch": epoch, "fingerprint": self.fingerprint, "mapper": self.mapper},
                            protocol=pickle.HIGHEST_PROTOCOL)
        write_atomically(self.dir / SNAPSHOT, blob)
        self.journal.reset()
        self.journal.append(EPOCH, str(epoch).encode())
        self.mapper, self.epoch, self.since_snapshot = pickle.loads(blob)["mapper"], epoch, 0

    def sync(self) -> None:
        """Input paused: fsync what the journal holds."""
        if self._dirty:
            self.journal.sync()
            self._dirty = False

    def close(self) -> None:
        self.journal.close()
