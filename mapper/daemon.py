"""`langmap mapper`: the Zenoh shell around `Mapper` (the wire contract: docs/contracts.md).

Both inputs (observations, annotations) go into one bounded inbox that the Zenoh callbacks
only append to (mapper/inbox.py); one worker thread takes what is waiting, decodes and checks
it (once: the mapper folds it as admitted), coalescing odometry when input outruns the filter,
and for each input: journals its payload (with `--state-dir`, mapper/persist.py), folds it
under the lock and publishes the distribution. A bad message is reported on `errors` and
changes nothing. The `summary` query answers from the figures of the last fold plus the live
load (queue, lag), without waiting for a fold.
"""

from __future__ import annotations

import json
import logging
import threading
import time
from typing import Optional

from bridge import keys
from bridge.schema import WireError
from bridge.session import HUB_ENDPOINT, Peer, StopSignal

from .checks import admitted
from .config import load_config
from .core import Mapper
from .inbox import Entry, Inbox
from .persist import Persistent

log = logging.getLogger(__name__)


def fingerprint(config: dict, seed: int) -> dict:
    """What the state must have been made with (persistence and load settings may change)."""
    return {"seed": seed, **{k: v for k, v in config.items() if k not in ("persistence", "load")}}


class MapperService:
    """The mapper on one Peer: one inbox and worker for both inputs, the map queryable."""

    def __init__(self, peer: Peer, config=None, seed: int = 0, language_prior: bool = True,
                 state_dir: Optional[str] = None):
        config = load_config(config)
        config["language_prior"] = bool(language_prior)
        self.config, self.peer = config, peer
        persistence, load = config["persistence"], config["load"]
        self.store = (Persistent(state_dir, lambda: Mapper(config, seed), fingerprint(config, seed),
                                 persistence["snapshot_every"], persistence["fsync_every"],
                                 persistence["fsync_interval"]) if state_dir else None)
        self._mapper = None if self.store else Mapper(config, seed)
        self.closed = False
        self.lock = threading.Lock()
        self.started = time.monotonic()
        self.folded = {"observations": 0, "detections": 0, "annotations": 0, "coalesced": 0}
        self.in_flight, self._batch_since = 0, None
        self._overloaded, self._last_load_status = False, 0.0
        self._summary = self.mapper.summary()
        robot = peer.robot
        self.out_key = keys.map_distribution(robot)
        self.compact_key = keys.map_compact(robot)
        self.inbox = Inbox(load["queue_depth"], load["coalesce_backlog"], lambda message: admitted(message, config),
                           config["limits"], config["association"]["gate_chi2"])
        peer.subscribe(keys.observations(robot), None, inbox=self.inbox)
        peer.subscribe(keys.annotations(robot), None, inbox=self.inbox)
        peer.queryable(keys.map_query(robot), self.answer)
        self._stop = threading.Event()
        self._worker = threading.Thread(target=self._work, name="mapper:inputs", daemon=True)
        self._worker.start()
        self._report_recovery()
        peer.status("ready", particles=len(self.mapper.particles), seq=self.mapper.seq)

    @property
    def mapper(self) -> Mapper:
        return self.store.mapper if self.store else self._mapper

    def _report_recovery(self) -> None:
        if self.store is None:
            return
        rec = self.store.recovery
        if rec.cut_bytes:
            self.peer.report_error(str(self.store.journal.path),
                                   WireError("journal", f"{rec.reason}: cut {rec.cut_bytes} bytes, "
                                                        f"kept {rec.records} records"))
        self.peer.status("restored", epoch=self.store.epoch, replayed=self.store.replayed,
                         cut_bytes=rec.cut_bytes, reason=rec.reason)

    # ---------------------------------------------------------------- the worker

    def _work(self) -> None:
        while not self._stop.is_set():
            entries = self.inbox.take(timeout=0.1)
            if not entries:
                if self.store is not None:
                    with self.lock:
                        self.store.sync()
                self._report_load()
                continue
            self.in_flight, self._batch_since = sum(e.observations or 1 for e in entries), self.inbox.taken_since
            for entry in entries:
                self._fold_or_report(entry)
                self.in_flight -= entry.observations or 1
                self._report_load()
            self._batch_since = None

    def _fold_or_report(self, entry: Entry) -> None:
        """Fold; a coalesced entry that fails is folded part by part, so each part is folded or reported."""
        try:
            if entry.error is not None:
                raise entry.error
            self._fold(entry)
        except Exception as exc:  # a bad message must never stop the mapper
            if not entry.parts:
                self.peer.report_error(entry.key, exc, entry.payload)
            for part in entry.parts:
                self._fold_or_report(part)

    def _fold(self, entry: Entry) -> None:
        message = entry.message
        with self.lock:
            if self.closed:
                return
            mapper = self.mapper
            if entry.kind == "observations" and message.seq == mapper.observation_seq:
                return   # the robot republishes its latest observation while idle
            fresh = entry.kind == "annotations" or message.seq > mapper.observation_seq
            if self.store is not None and fresh:
                self.store.fold(entry.kind, entry.record, message)
            else:
                mapper.fold_admitted(message)   # refuses an out-of-order seq, journals nothing
            self.folded[entry.kind] += 1
            self.folded["detections"] += entry.detections
            self.folded["coalesced"] += max(entry.observations - 1, 0)
            self._summary = self.mapper.summary()
            compact = mapper.payload("compact")   # built once per update, as the map query answers it
        self.peer.put(self.compact_key, compact)  # first, unhurried by v1's encoding: the policy reads this one
        with self.lock:                           # this worker is the only one folding: still the same update
            payload = mapper.payload()
        self.peer.put(self.out_key, payload)

    # ---------------------------------------------------------------- health

    def lag(self) -> float:
        """Seconds the oldest input not yet folded has waited."""
        since = self._batch_since
        return max(self.inbox.waited(), 0.0 if since is None or not self.in_flight else time.monotonic() - since)

    def health(self) -> dict:
        """Load and persistence figures for the summary (`langmap status` prints them)."""
        out = {"lag": round(self.lag(), 3), "queue": len(self.inbox) + self.in_flight,
               "received": self.inbox.received, "folded_observations": self.folded["observations"],
               "folded_detections": self.folded["detections"], "folded_annotations": self.folded["annotations"],
               "coalesced": self.folded["coalesced"], "dropped": self.peer.dropped,
               "uptime": round(time.monotonic() - self.started, 1)}
        if self.store is not None:
            rec = self.store.recovery
            out.update(state_dir=str(self.store.dir), snapshot_epoch=self.store.epoch,
                       journal_records=self.store.since_snapshot, replayed=self.store.replayed,
                       journal_cut_bytes=rec.cut_bytes, journal_cut_reason=rec.reason)
        return out

    def _report_load(self) -> None:
        """Say on status when input outruns the filter (rate-limited), and when it has caught up.
        Not once closed: a fold that outlived close's wait must not put on a closing session."""
        if self.closed:
            return
        lag, now = self.lag(), time.monotonic()
        overloaded = lag > self.config["load"]["overloaded_after"]
        if overloaded and now - self._last_load_status >= 1.0 or overloaded != self._overloaded:
            self._last_load_status, self._overloaded = now, overloaded
            self.peer.status("overloaded" if overloaded else "caught_up", lag=round(lag, 3),
                             queue=len(self.inbox) + self.in_flight, coalesced=self.folded["coalesced"])

    def answer(self, key: str, parameters: dict):
        """`langmap/<robot>/map`: the whole distribution (`format=v1`, the default, or `compact`),
        `label=<l>`, or `summary`."""
        unknown = set(parameters) - {"label", "summary", "format"}
        if unknown:
            raise ValueError(f"parameters: unknown {', '.join(sorted(unknown))} "
                             "(use format=v1|compact, label=<label> or summary)")
        if "format" in parameters and len(parameters) > 1:
            raise ValueError("parameters: format applies to the whole distribution, not to label or summary")
        if "summary" in parameters:
            return json.dumps({**self._summary, **self.health()})
        with self.lock:
            if "label" in parameters:
                return json.dumps(self.mapper.label_view(parameters["label"]))
            return self.mapper.payload(parameters.get("format", "v1"))

    def close(self) -> None:
        """Stop folding; with a state dir, write a final snapshot (a restart replays nothing) and
        close the journal. The Peer owns and later undeclares the subscriptions and the token."""
        with self.lock:
            if self.closed:
                return
            self.closed = True
        self._stop.set()
        self._worker.join(timeout=10)
        if self.store is not None:
            with self.lock:
                if self.store.since_snapshot:
                    self.store.snapshot()
                self.store.close()
        self.peer.status("stopped")


def serve(peer: Peer, config=None, seed: int = 0, language_prior: bool = True,
          state_dir: Optional[str] = None) -> MapperService:
    return MapperService(peer, config, seed, language_prior, state_dir)


def configure(parser, command: str) -> None:
    parser.add_argument("--seed", type=int, default=0, help="random seed (default %(default)s)")
    parser.add_argument("--particles", type=int, default=None, help="map particles (default: configs/mapper.yaml)")
    parser.add_argument("--no-language-prior", action="store_true",
                        help="do not hypothesize from language (annotations only set command_id)")
    parser.add_argument("--map-config", default=None, metavar="YAML",
                        help="mapper parameters overriding configs/mapper.yaml")
    parser.add_argument("--state-dir", default=None, metavar="DIR",
                        help="journal and snapshots here, restore from them on start (crash safety)")
    parser.add_argument("--snapshot-every", type=int, default=None, metavar="N",
                        help="journal records between snapshots (default: configs/mapper.yaml)")


def run(args) -> int:
    config = load_config(args.map_config)
    if args.particles is not None:
        config["particles"] = args.particles
    if args.snapshot_every is not None:
        config["persistence"]["snapshot_every"] = args.snapshot_every
    listen = args.listen if args.listen is not None else [HUB_ENDPOINT]
    stop = StopSignal()
    # alive only once it can serve: after the state dir is restored and the queryable is up
    with Peer.from_args("mapper", args, listen=listen, token=False) as peer:
        service = serve(peer, config, args.seed, not args.no_language_prior, args.state_dir)
        peer.announce()
        restored = ""
        if service.store is not None:
            rec = service.store.recovery
            restored = (f"; state {args.state_dir}: seq {service.mapper.seq}, replayed {service.store.replayed} "
                        f"journal records" + (f", cut a bad tail ({rec.reason})" if rec.cut_bytes else ""))
        print(f"mapper: {len(service.mapper.particles)} particles, listening on {', '.join(listen)}; "
              f"stream {service.out_key}{restored}; Ctrl-C to stop", flush=True)
        try:
            stop.wait()
        finally:
            service.close()
    return 0
