"""An append-only journal of accepted wire messages, for crash-safe daemons.

A daemon journals every input it accepted before acting on it; on restart it replays
the journal through its deterministic core and arrives at the state it last published.
Records are framed as `length (4 B) | crc32 (4 B) | body`, body = `kind NUL payload`, so a
torn or corrupted tail is detected and cut at the last valid record: nothing before it is lost.

Durability: every record is written to the OS at once (a `kill -9` loses nothing), and
fsync'd in batches: a power cut loses at most `fsync_every` records or `fsync_interval`
seconds of input, whichever comes first.
"""

from __future__ import annotations

import os
import struct
import threading
import time
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

HEADER = struct.Struct("<II")
MAX_RECORD = 64 * 1024 * 1024


@dataclass
class Recovery:
    """What reading a journal found: how many records were valid and what was cut."""

    records: int
    valid_bytes: int
    cut_bytes: int = 0
    reason: str = ""

    @property
    def clean(self) -> bool:
        return self.cut_bytes == 0


def _frame(kind: str, payload: bytes) -> bytes:
    if "\0" in kind:
        raise ValueError("journal record kind may not contain NUL")
    body = kind.encode("utf-8") + b"\0" + payload
    return HEADER.pack(len(body), zlib.crc32(body)) + body


def scan(path: str | Path) -> tuple[list[tuple[str, bytes]], Recovery]:
    """Read every valid record; stop at the first torn or corrupt one and say why."""
    data = Path(path).read_bytes() if Path(path).exists() else b""
    records, offset = [], 0
    reason = ""
    while offset < len(data):
        if len(data) - offset < HEADER.size:
            reason = f"torn record header at byte {offset}"
            break
        length, crc = HEADER.unpack_from(data, offset)
        body = data[offset + HEADER.size: offset + HEADER.size + length]
        if length > MAX_RECORD or len(body) < length:
            reason = f"torn record at byte {offset} (needs {length} bytes, {len(body)} present)"
            break
        if zlib.crc32(body) != crc:
            reason = f"corrupt record at byte {offset} (checksum mismatch)"
            break
        kind, sep, payload = body.partition(b"\0")
        if not sep:
            reason = f"corrupt record at byte {offset} (no kind)"
            break
        records.append((kind.decode("utf-8", "replace"), payload))
        offset += HEADER.size + length
    return records, Recovery(records=len(records), valid_bytes=offset, cut_bytes=len(data) - offset, reason=reason)


class Journal:
    """Append-only record log. Open it, `recover()` once, then `append()` as inputs arrive."""

    def __init__(self, path: str | Path, fsync_every: int = 64, fsync_interval: float = 0.2):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.fsync_every = fsync_every
        self.fsync_interval = fsync_interval
        self._lock = threading.Lock()
        self._file = None
        self._unsynced = 0
        self._last_sync = time.monotonic()

    def recover(self) -> tuple[list[tuple[str, bytes]], Recovery]:
        """Valid records so far; a bad tail is cut off the file so appends continue cleanly."""
        records, report = scan(self.path)
        if report.cut_bytes:
            with open(self.path, "r+b") as f:
                f.truncate(report.valid_bytes)
                os.fsync(f.fileno())
        return records, report

    def append(self, kind: str, payload: bytes) -> None:
        frame = _frame(kind, payload)
        with self._lock:
            if self._file is None:
                self._file = open(self.path, "ab", buffering=0)
            self._file.write(frame)
            self._unsynced += 1
            now = time.monotonic()
            if self._unsynced >= self.fsync_every or now - self._last_sync >= self.fsync_interval:
                os.fsync(self._file.fileno())
                self._unsynced, self._last_sync = 0, now

    def sync(self) -> None:
        """Force what was appended to disk now (a daemon calls this when its input pauses)."""
        with self._lock:
            if self._file is not None and self._unsynced:
                os.fsync(self._file.fileno())
                self._unsynced, self._last_sync = 0, time.monotonic()

    def reset(self) -> None:
        """Empty the journal (after a snapshot has captured everything in it)."""
        with self._lock:
            if self._file is not None:
                self._file.close()
                self._file = None
            with open(self.path, "wb") as f:
                os.fsync(f.fileno())

    def close(self) -> None:
        with self._lock:
            if self._file is not None:
                os.fsync(self._file.fileno())
                self._file.close()
                self._file = None

    def __iter__(self) -> Iterator[tuple[str, bytes]]:
        return iter(scan(self.path)[0])


def write_atomically(path: str | Path, data: bytes) -> None:
    """Replace `path` with `data` so that a crash leaves either the old or the new file."""
    path = Path(path)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    dir_fd = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(dir_fd)
    finally:
        os.close(dir_fd)
