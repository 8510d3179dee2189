"""The one module of langmap that imports zenoh: every component reaches the wire through `Peer`.

A `Peer` is one langmap component on the wire: it owns a session opened from
`configs/zenoh.json5`, a liveliness token at `langmap/<robot>/alive/<component>` (none for a
plain client such as `langmap say`), puts, queries, and subscriptions whose callbacks only
enqueue for a worker thread to handle (blocking or calling Zenoh inside a callback can
deadlock). Callers get payload bytes, never Zenoh objects.
"""

from __future__ import annotations

import json
import logging
import queue
import signal
import socket
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, NamedTuple, Optional

import zenoh

from . import keys
from .access import ACCESS_OFF, DEFAULT_ACCESS, acl_section, credential_users, load_writers, read_password
from .config import config_path
from .messages import ErrorReport, Status
from .schema import MAX_PAYLOAD_BYTES, Message, WireError

log = logging.getLogger(__name__)

DEFAULT_ZENOH_CONFIG = config_path("zenoh.json5")
HUB_ENDPOINT = "tcp/127.0.0.1:7447"
QUEUE_DEPTH = 10_000
POLL_S = 0.02       # how often the wait_* loops look again
REPORT_CHARS = 1000  # of a field name or reason in an error report (well inside the schema's string limit)


class StopSignal:
    """What ends a peer's daemon: SIGTERM (handled from the moment this is made, before the peer
    opens) or Ctrl-C. The shell waits on it, then closes its service, so both stop cleanly, rc 0."""

    def __init__(self):
        self._stop = threading.Event()
        signal.signal(signal.SIGTERM, lambda *_: self._stop.set())

    def wait(self) -> None:
        try:
            self._stop.wait()
        except KeyboardInterrupt:
            pass


def free_tcp_endpoint(host: str = "127.0.0.1") -> str:
    """A loopback endpoint on a port that was free a moment ago (zenoh cannot report port 0's)."""
    with socket.socket() as s:
        s.bind((host, 0))
        return f"tcp/{host}:{s.getsockname()[1]}"


@dataclass
class Credentials:
    """Who this peer is, and whom it lets write what (bridge.access)."""

    user: str
    password: str
    credentials_file: str  # `user:password` lines of every peer allowed to connect
    access_file: str = str(DEFAULT_ACCESS)


@dataclass
class Tls:
    """This peer's certificate and key, and the CA every other peer's certificate must chain to.

    Mutual TLS (zenoh's `transport/link/tls`, 1.x key names): a peer presents `cert` both when it
    listens and when it connects, and accepts only peers whose certificate `ca` signed; only
    `tls/` links are opened, so a peer without a valid certificate never connects. It sits under
    user/password and the ACL, which still apply (docs/reliability.md, "TLS").
    """

    cert: str
    key: str
    ca: str

    def section(self) -> dict:
        for name in ("cert", "key", "ca"):
            if not Path(getattr(self, name)).is_file():
                raise FileNotFoundError(f"--tls-{name} {getattr(self, name)} is not a file")
        cert, key, ca = (str(Path(p).resolve()) for p in (self.cert, self.key, self.ca))
        return {"root_ca_certificate": ca, "listen_certificate": cert, "listen_private_key": key,
                "connect_certificate": cert, "connect_private_key": key, "enable_mtls": True}


def make_config(path: Optional[str | Path] = None, listen: Optional[Iterable[str]] = None,
                connect: Optional[Iterable[str]] = None, credentials: Optional[Credentials] = None,
                access: Optional[dict] = None, tls: Optional[Tls] = None) -> zenoh.Config:
    """Config from the json5 file, with endpoints, access control and TLS overridden when given
    (`access`: an `access_control` section instead of the one of `credentials.access_file`)."""
    path = Path(path) if path else DEFAULT_ZENOH_CONFIG
    if not path.exists():
        raise FileNotFoundError(f"zenoh config {path} does not exist")
    conf = zenoh.Config.from_file(str(path))
    if listen is not None:
        conf.insert_json5("listen/endpoints", json.dumps(list(listen)))
    if connect is not None:
        conf.insert_json5("connect/endpoints", json.dumps(list(connect)))
    if credentials is not None:
        users = credential_users(credentials.credentials_file)
        conf.insert_json5("transport/auth/usrpwd", json.dumps({
            "user": credentials.user, "password": credentials.password,
            "dictionary_file": str(Path(credentials.credentials_file).resolve())}))
        if access is None:    # behind a router that confines each robot (bridge/router.py), "off" here
            access = ({"enabled": False} if credentials.access_file == ACCESS_OFF
                      else acl_section(load_writers(credentials.access_file), users))
    if access is not None:
        conf.insert_json5("access_control", json.dumps(access))
    if tls is not None:
        conf.insert_json5("transport/link/tls", json.dumps(tls.section()))
        conf.insert_json5("transport/link/protocols", json.dumps(["tls"]))
    return conf


def credentials_from_args(args) -> Optional[Credentials]:
    """The --user/--password-file/--credentials/--access flags, or None when access control is off."""
    if not getattr(args, "user", None):
        return None
    if not args.password_file or not args.credentials:
        raise ValueError("--user needs --password-file and --credentials")
    return Credentials(args.user, read_password(args.password_file), args.credentials, args.access)


def tls_from_args(args) -> Optional[Tls]:
    """The --tls-cert/--tls-key/--tls-ca flags (all three or none), or None when TLS is off."""
    given = [getattr(args, f"tls_{n}", None) for n in ("cert", "key", "ca")]
    if not any(given):
        return None
    if not all(given):
        raise ValueError("--tls-cert, --tls-key and --tls-ca go together")
    return Tls(*given)


def _open_session(config_path=None, listen=None, connect=None, credentials=None, access=None,
                  tls=None) -> zenoh.Session:
    return zenoh.open(make_config(config_path, listen, connect, credentials, access, tls))


def _payload(message: Message | str | bytes) -> str | bytes:
    return message.to_json() if isinstance(message, Message) else message


def _refusal(sample, key: Optional[str]) -> tuple[str, Optional[WireError]]:
    """A sample's key, and the WireError refusing it unread when its key is not exactly `key`
    (None: any key matching the subscription) or its payload is over the limit (else None)."""
    got, size = str(sample.key_expr), len(sample.payload)
    if key is not None and got != key:
        return got, WireError("key", f"a put on {got!r} is not this peer's {key!r}: ignored")
    if size > MAX_PAYLOAD_BYTES:
        return got, WireError("", f"payload of {size} bytes exceeds the {MAX_PAYLOAD_BYTES}-byte limit")
    return got, None


def _clipped(text: str, limit: int = REPORT_CHARS) -> str:
    return text if len(text) <= limit else text[:limit - 1] + "\u2026"


class Reply(NamedTuple):
    """One answer to a query: the replier's payload, or (ok False) its error report."""

    ok: bool
    payload: bytes


class Peer:
    """One component on the wire. Use as a context manager so the session always closes.

    `token=False` opens without a liveliness token: a plain client (`langmap say`, `watch`,
    `status`) never counts as a live component of the robot, and a component that must first
    restore or subscribe calls `announce()` once it can serve (a peer seen alive is one that
    reads: docs/reliability.md).
    """

    def __init__(self, component: str, robot: str = keys.DEFAULT_ROBOT, *, config=None,
                 listen=None, connect=None, credentials: Optional[Credentials] = None, token: bool = True,
                 access: Optional[dict] = None, tls: Optional[Tls] = None):
        self.component = keys.check_robot(component)
        self.robot = keys.check_robot(robot)
        self._session = _open_session(config, listen, connect, credentials, access, tls)
        self._token = None
        self._subscribers = []
        self._queryables = []
        self._threads: list[threading.Thread] = []
        self._stop = threading.Event()
        self.dropped = 0
        self._refusals: queue.Queue = queue.Queue(maxsize=1024)   # (key, WireError) of samples refused unread
        self._spawn(self._report_refusals, f"{self.component}:refusals")
        if token:
            self.announce()

    def announce(self) -> None:
        """Declare this component's liveliness token (once): from now on it counts as alive."""
        if self._token is None:
            self._token = self._session.liveliness().declare_token(keys.alive(self.robot, self.component))

    # -- output
    def put(self, key: str, message: Message | str | bytes, *, block: bool = False) -> None:
        """Put once; `block=True` waits out congestion instead of dropping (for floods)."""
        congestion = {"congestion_control": zenoh.CongestionControl.BLOCK} if block else {}
        self._session.put(key, _payload(message), encoding=zenoh.Encoding.APPLICATION_JSON, **congestion)

    def wait_for_reader(self, key: str, timeout: float) -> bool:
        """True once a subscriber of `key` is linked to this session; False after `timeout` s.

        Zenoh peers do not forward for one another: a put made before this session has its own
        link to the reader (gossip makes it shortly after connecting) is lost.
        """
        publisher = self._session.declare_publisher(key)
        try:
            return self._matched(publisher, timeout)
        finally:
            publisher.undeclare()

    def put_when_read(self, key: str, message: Message | str | bytes, timeout: float) -> bool:
        """Put once a reader of `key` is linked to us (see `wait_for_reader`); False if none
        appears within `timeout` s, and then nothing is put."""
        publisher = self._session.declare_publisher(key, encoding=zenoh.Encoding.APPLICATION_JSON)
        try:
            if not self._matched(publisher, timeout):
                return False
            publisher.put(_payload(message))
            return True
        finally:
            publisher.undeclare()

    @staticmethod
    def _matched(publisher, timeout: float) -> bool:
        deadline = time.monotonic() + timeout
        while not publisher.matching_status.matching:
            if time.monotonic() >= deadline:
                return False
            time.sleep(POLL_S)
        return True

    def status(self, event: str, **detail) -> None:
        self.put(keys.status(self.robot),
                 Status(component=self.component, event=event, stamp=time.time(), detail=detail))

    def report_error(self, key: str, error: Exception, payload: bytes | str = b"") -> ErrorReport:
        """Publish a rejected input on `errors`: which message, which field, why."""
        excerpt = payload[:200].decode("utf-8", "replace") if isinstance(payload, bytes) else str(payload)[:200]
        field = error.field if isinstance(error, WireError) else ""
        reason = error.reason if isinstance(error, WireError) else str(error)
        # a reason quoting a huge value must not make the report itself one every reader refuses
        field, reason = _clipped(field), _clipped(reason)
        report = ErrorReport(component=self.component, key=key, field=field, reason=reason,
                             stamp=time.time(), excerpt=excerpt)
        log.warning("rejected %s: %s%s", key, f"{field}: " if field else "", reason)
        self.put(keys.errors(self.robot), report)
        return report

    # -- input
    def subscribe(self, key: str, handle: Optional[Callable[[str, bytes], None]], depth: int = QUEUE_DEPTH,
                  inbox=None):
        """Run `handle(key, payload)` on a worker thread for each sample on `key`.

        The Zenoh callback only enqueues. A handler that raises has its error reported
        on `errors` and the worker keeps serving. Two kinds of sample never reach `handle` or
        the inbox; the Peer reports them on `errors` itself: one whose key is not exactly `key`
        (a put on a wildcard such as `langmap/*/observations` matches every robot's subscriber;
        only the robot's own key is its input), and one larger than the payload limit, refused
        by its size before it is copied out of Zenoh. `inbox` replaces the bounded queue with the
        caller's own (anything with `put_nowait((key, payload))` raising queue.Full); with
        `handle=None` no worker starts and the caller serves the inbox, which several
        subscriptions may share so one worker sees their samples in arrival order.
        """
        if handle is None and inbox is None:
            raise ValueError("subscribe needs a handle or an inbox the caller serves")
        inbox = queue.Queue(maxsize=depth) if inbox is None else inbox
        exact = "*" not in key

        def on_sample(sample):
            got, refusal = _refusal(sample, key if exact else None)
            try:
                if refusal is None:
                    inbox.put_nowait((got, sample.payload.to_bytes()))
                else:
                    self._refusals.put_nowait((got, refusal))
            except queue.Full:
                self.dropped += 1

        def work():
            while not self._stop.is_set():
                try:
                    k, payload = inbox.get(timeout=0.1)
                except queue.Empty:
                    continue
                try:
                    handle(k, payload)
                except Exception as exc:  # a bad message must never stop the peer
                    self.report_error(k, exc, payload)

        self._subscribers.append(self._session.declare_subscriber(key, on_sample))
        if handle is not None:
            self._spawn(work, f"{self.component}:{key}")
        return inbox

    def _report_refusals(self) -> None:
        while not self._stop.is_set():
            try:
                key, error = self._refusals.get(timeout=0.1)
            except queue.Empty:
                continue
            self.report_error(key, error)

    def queryable(self, key: str, answer: Callable[[str, dict], Message | str]) -> None:
        """Answer queries on `key` with `answer(selector_key, parameters)` on a worker thread."""
        inbox: queue.Queue = queue.Queue(maxsize=256)

        def on_query(query):
            try:
                inbox.put_nowait(query)
            except queue.Full:
                query.reply_err("langmap: query queue full, retry")

        def work():
            while not self._stop.is_set():
                try:
                    query = inbox.get(timeout=0.1)
                except queue.Empty:
                    continue
                params = {k: v for k, v in dict(query.parameters).items()}
                try:
                    reply = answer(str(query.key_expr), params)
                    query.reply(query.key_expr, _payload(reply), encoding=zenoh.Encoding.APPLICATION_JSON)
                except Exception as exc:
                    report = self.report_error(str(query.selector), exc)
                    query.reply_err(report.to_json())
                finally:
                    query.drop()

        self._queryables.append(self._session.declare_queryable(key, on_query))
        self._spawn(work, f"{self.component}:query:{key}")

    def query(self, selector: str, timeout: float = 2.0) -> list[Reply]:
        """Every reply to `selector` (a key, then `?parameters`) within `timeout` s; none if nobody answers."""
        replies = []
        for reply in self._session.get(selector, timeout=timeout):
            if reply.ok is not None:
                replies.append(Reply(True, reply.ok.payload.to_bytes()))
            else:
                replies.append(Reply(False, reply.err.payload.to_bytes()))
        return replies

    # -- who is there
    def alive(self, timeout: float = 1.0) -> set[str]:
        """The components of this robot whose liveliness tokens answer within `timeout` s."""
        replies = self._session.liveliness().get(keys.alive(self.robot), timeout=timeout)
        names = (keys.component_of(str(r.ok.key_expr), self.robot) for r in replies if r.ok is not None)
        return {name for name in names if name is not None}

    def wait_alive(self, components: Iterable[str], timeout: float) -> set[str]:
        """Wait until every one of `components` is alive; the ones still missing after `timeout`
        s (empty when all came up)."""
        wanted = set(components)
        deadline = time.monotonic() + timeout
        while (missing := wanted - self.alive()) and time.monotonic() < deadline:
            time.sleep(0.1)
        return missing

    def wait_for_peer(self, timeout: float = 5.0) -> bool:
        """True once this session has linked to at least one peer or router; False after `timeout` s."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            info = self._session.info
            if list(info.peers_zid()) or list(info.routers_zid()):
                return True
            time.sleep(POLL_S)
        return False

    def _spawn(self, target, name):
        t = threading.Thread(target=target, name=name, daemon=True)
        t.start()
        self._threads.append(t)

    # -- lifecycle
    @classmethod
    def from_args(cls, component: str, args, **overrides) -> "Peer":
        """A Peer configured by the shared CLI wire flags (bridge.cli.add_wire_arguments)."""
        options = dict(config=args.config, listen=args.listen, connect=args.connect,
                       credentials=credentials_from_args(args), tls=tls_from_args(args))
        options.update(overrides)
        return cls(component, args.robot, **options)

    def close(self) -> None:
        """Undeclare everything and close the session; closing twice is harmless."""
        if self._stop.is_set():
            return
        self._stop.set()
        for t in self._threads:
            t.join(timeout=2)
        for entity in self._subscribers + self._queryables:
            entity.undeclare()
        if self._token is not None:
            self._token.undeclare()
        self._session.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def open_hub(endpoint: str) -> Peer:
    """A tokenless peer that only listens on `endpoint`: what a private group of peers connects to."""
    return Peer("hub", listen=[endpoint], connect=[], token=False)
