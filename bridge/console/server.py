"""`langmap console`: the operator's live view of the belief in a browser, and a box to send directions.

The console is one peer on the wire (docs/architecture.md, the wire): it reads the map stream
(the compact form, `map/compact`, falling back to `map/distribution` while no compact update has
come), the parse, actions, the policy's questions, status, errors and liveliness tokens, and
writes only `command`, the same put as `langmap say`, and `answer`, as `langmap say --answer`
(with access control on, its user may write nothing else). It serves
its own page, script and style over aiohttp, and pushes to each page over a websocket.

Nothing waits on a slow page: the map stream goes through a slot that keeps only the newest
update, and each page gets the newest frame when it is ready for one, skipping those it had no
time for; the history the slider looks back over is bounded (`--history`).
"""

from __future__ import annotations

import asyncio
import collections
import json
import logging
import queue
import re
import sys
import threading
import time
from pathlib import Path
from typing import Optional

from aiohttp import WSMsgType, web

from .. import keys
from ..messages import MAX_DIRECTION_CHARS, Action, ErrorReport, MapDistribution, Parse, Question, Status
from ..schema import WireError
from ..session import Peer
from .inbound import Flood, Gate, Live, Refused, Reply, Say, Seek
from .view import ConsoleState

log = logging.getLogger(__name__)

STATIC = Path(__file__).resolve().parent / "static"
DEFAULT_BIND = "127.0.0.1:8765"
ALIVE_POLL_S = 1.0
SAY_WAIT_S = 5.0               # how long a direction (an answer) waits for the language (policy) peer to read it
MAX_WS_BYTES = 1 << 20         # aiohttp closes a connection past this; up to it, inbound.py names the fault
PENDING_MESSAGES = 200         # small messages queued per page (a page that lags loses the oldest)
FLOOD_NOTICE_S = 1.0           # at most one "too many frames" notice a second per page


def configure(parser, command: str) -> None:
    parser.add_argument("--bind", default=DEFAULT_BIND, metavar="HOST:PORT",
                        help="address the page is served on (default %(default)s)")
    parser.add_argument("--history", type=int, default=500, metavar="N",
                        help="map updates kept for the slider (default %(default)s)")


def parse_bind(text: str) -> tuple[str, int]:
    """`HOST:PORT` (an IPv6 host in brackets) → (host, port), or ValueError naming the problem."""
    match = re.fullmatch(r"\[?([^\[\]]*?)\]?:(\d{1,5})", text.strip())
    if not match or not match.group(1) or int(match.group(2)) > 65535:
        raise ValueError(f"--bind {text!r}: expected HOST:PORT, e.g. {DEFAULT_BIND}")
    return match.group(1), int(match.group(2))


class _LatestSamples:
    """A subscription inbox that keeps only the newest sample per key: decoding never falls behind."""

    def __init__(self):
        self._items: dict[str, bytes] = {}
        self._cond = threading.Condition()

    def put_nowait(self, item: tuple[str, bytes]) -> None:
        key, payload = item
        with self._cond:
            self._items[key] = payload
            self._cond.notify()

    def take(self, timeout: float) -> dict[str, bytes]:
        with self._cond:
            if not self._items:
                self._cond.wait(timeout)
            items, self._items = self._items, {}
        return items


class _Page:
    """One connected page: the newest frame it has not yet been sent, and small messages in order."""

    def __init__(self, ws: web.WebSocketResponse):
        self.ws = ws
        self.frame: Optional[str] = None
        self.messages: collections.deque[str] = collections.deque(maxlen=PENDING_MESSAGES)
        self.wake = asyncio.Event()
        self.live = True
        self.gate = Gate()
        self.flood_noticed = 0.0

    def send(self, text: str, frame: bool = False) -> None:
        if frame:
            self.frame = text
        else:
            self.messages.append(text)
        self.wake.set()


def _notice(level: str, text: str) -> str:
    return json.dumps({"type": "notice", "level": level, "text": text})


class ConsoleServer:
    """The console on `peer`, serving on `host:port` (0: any free port; `url` says which)."""

    def __init__(self, peer: Peer, host: str = "127.0.0.1", port: int = 8765, history: int = 500):
        if history < 1:
            raise ValueError(f"--history must be at least 1, got {history}")
        self.peer = peer
        self.state = ConsoleState(history)
        self._lock = threading.Lock()          # the state, between the wire's threads and the server's loop
        self._pages: set[_Page] = set()
        self._stop = threading.Event()
        self._latest_frame: Optional[str] = None
        self.loop = asyncio.new_event_loop()
        self._runner: Optional[web.AppRunner] = None
        started = threading.Event()
        failure: list[BaseException] = []
        self._loop_thread = threading.Thread(target=self._serve, args=(host, port, started, failure),
                                             name="console:http", daemon=True)
        self._loop_thread.start()
        started.wait()
        if failure:
            raise failure[0]
        robot = peer.robot
        self._maps = _LatestSamples()
        self._compact_seen = False
        peer.subscribe(keys.map_compact(robot), None, inbox=self._maps)
        peer.subscribe(keys.map_distribution(robot), None, inbox=self._maps)
        self._events: queue.Queue = queue.Queue(maxsize=10_000)
        self._handlers = {keys.language_parse(robot): (Parse, self.state.on_parse),
                          keys.policy_action(robot): (Action, self.state.on_action),
                          keys.status(robot): (Status, self.state.on_status),
                          keys.question(robot): (Question, self.state.on_question),
                          keys.errors(robot): (ErrorReport, self.state.on_error)}
        for key in self._handlers:
            peer.subscribe(key, None, inbox=self._events)
        self._threads = [threading.Thread(target=target, name=name, daemon=True) for target, name in
                         ((self._map_worker, "console:map"), (self._event_worker, "console:events"),
                          (self._alive_worker, "console:alive"))]
        for thread in self._threads:
            thread.start()

    # ---------------------------------------------------------------- the wire side

    def _map_worker(self) -> None:
        self._query_current_map()
        while not self._stop.is_set():
            items = self._maps.take(0.1)
            compact = items.get(keys.map_compact(self.peer.robot))
            if compact is not None:
                self._compact_seen = True
            payload = compact if compact is not None else (
                None if self._compact_seen else items.get(keys.map_distribution(self.peer.robot)))
            if payload is not None:
                self._take_map(payload)

    def _query_current_map(self) -> None:
        """Start from the mapper's current distribution, so a quiet mapper still shows where it stands."""
        if self.peer.wait_for_peer(2.0):
            for reply in self.peer.query(keys.map_query(self.peer.robot) + "?format=compact", timeout=2.0):
                if reply.ok:
                    self._take_map(reply.payload)

    def _take_map(self, payload: bytes) -> None:
        try:
            dist = MapDistribution.from_json(payload)
        except WireError as exc:
            log.warning("console: ignoring an invalid map update: %s", exc)
            return
        with self._lock:
            frame = self.state.on_map(dist)
            text = self._frame_text(frame, live=True)
            self._latest_frame = text
        self._to_pages(text, frame=True)

    def _frame_text(self, frame: dict, live: bool) -> str:
        first, last = self.state.span()
        return json.dumps({**frame, "first": first, "last": last, "live": live})

    def _event_worker(self) -> None:
        while not self._stop.is_set():
            try:
                key, payload = self._events.get(timeout=0.1)
            except queue.Empty:
                continue
            cls, handle = self._handlers[key]
            try:
                message = cls.from_json(payload)
            except WireError as exc:   # the console writes nothing but commands: it tells its pages
                log.warning("console: ignoring an invalid %s message: %s", key, exc)
                continue
            with self._lock:
                out = handle(message)
            for view in out if isinstance(out, list) else [out]:
                self._to_pages(json.dumps(view))

    def _alive_worker(self) -> None:
        while not self._stop.wait(ALIVE_POLL_S):
            alive = self.peer.alive(timeout=0.5)
            with self._lock:
                change = self.state.on_alive(alive)
            if change is not None:
                self._to_pages(json.dumps(change))

    def _to_pages(self, text: str, frame: bool = False) -> None:
        self.loop.call_soon_threadsafe(self._broadcast, text, frame)

    def _broadcast(self, text: str, frame: bool) -> None:
        for page in self._pages:
            if page.live or not frame:
                page.send(text, frame)

    # ---------------------------------------------------------------- the web side

    def _serve(self, host: str, port: int, started: threading.Event, failure: list) -> None:
        asyncio.set_event_loop(self.loop)
        try:
            self.loop.run_until_complete(self._start(host, port))
        except BaseException as exc:   # e.g. the address is in use: the constructor raises it
            failure.append(exc)
            started.set()
            return
        started.set()
        self.loop.run_forever()

    async def _start(self, host: str, port: int) -> None:
        app = web.Application()
        app.router.add_get("/", self._index)
        app.router.add_get("/ws", self._websocket)
        app.router.add_static("/static/", STATIC, show_index=False)
        self._runner = web.AppRunner(app, access_log=None)
        await self._runner.setup()
        await web.TCPSite(self._runner, host, port).start()

    @property
    def url(self) -> str:
        host, port = self._runner.addresses[0][:2]
        return f"http://{'[' + host + ']' if ':' in host else host}:{port}/"

    async def _index(self, request: web.Request) -> web.FileResponse:
        return web.FileResponse(STATIC / "index.html")

    async def _websocket(self, request: web.Request) -> web.WebSocketResponse:
        ws = web.WebSocketResponse(max_msg_size=MAX_WS_BYTES, heartbeat=20.0)
        await ws.prepare(request)
        page = _Page(ws)
        with self._lock:
            page.send(json.dumps({"type": "hello", "robot": self.peer.robot,
                                  "max_direction": MAX_DIRECTION_CHARS}))
            for message in (self.state.parse, self.state.peers(), self.state.error_list(), self.state.asked):
                if message is not None:
                    page.send(json.dumps(message))
            if self._latest_frame is not None:
                page.send(self._latest_frame, frame=True)
        self._pages.add(page)
        sender = asyncio.ensure_future(self._send_to(page))
        try:
            async for msg in ws:
                if msg.type == WSMsgType.TEXT:
                    await self._take_frame(page, msg.data)
                elif msg.type == WSMsgType.BINARY:
                    await self._take_frame(page, None)
                elif msg.type == WSMsgType.ERROR:
                    break
        finally:
            self._pages.discard(page)
            sender.cancel()
        return ws

    async def _send_to(self, page: _Page) -> None:
        try:
            while not page.ws.closed:
                await page.wake.wait()
                page.wake.clear()
                while page.messages:
                    await page.ws.send_str(page.messages.popleft())
                if page.frame is not None:
                    frame, page.frame = page.frame, None
                    await page.ws.send_str(frame)
        except (ConnectionError, RuntimeError):
            pass   # the page went away mid-send

    async def _take_frame(self, page: _Page, text: Optional[str]) -> None:
        """Act on one frame from a page, or tell it why not (changing nothing)."""
        try:
            request = page.gate.admit(text)
        except Flood as exc:
            if time.monotonic() - page.flood_noticed >= FLOOD_NOTICE_S:
                page.flood_noticed = time.monotonic()
                page.send(_notice("error", str(exc)))
            return
        except Refused as exc:
            page.send(_notice("error", str(exc)))
            return
        if isinstance(request, Say):
            page.send(_notice("info", f"sending direction {request.command.id}: {request.command.text}"))
            sent = await self.loop.run_in_executor(None, self.peer.put_when_read, keys.command(self.peer.robot),
                                                   request.command, SAY_WAIT_S)
            page.send(_notice("info", f"sent direction {request.command.id}") if sent else _notice(
                "error", f"nobody reads {keys.command(self.peer.robot)} within {SAY_WAIT_S:g} s "
                         f"(is the language peer running?): the direction was not sent"))
        elif isinstance(request, Reply):
            answer = request.answer
            sent = await self.loop.run_in_executor(None, self.peer.put_when_read, keys.answer(self.peer.robot),
                                                   answer, SAY_WAIT_S)
            page.send(_notice("info", f"sent the answer to {answer.question_id}: {answer.text}") if sent else _notice(
                "error", f"nobody reads {keys.answer(self.peer.robot)} within {SAY_WAIT_S:g} s "
                         f"(is the policy running with --ask?): the answer was not sent"))
        elif isinstance(request, Seek):
            with self._lock:
                frame = self.state.frame(request.index)
                first, last = self.state.span()
                text = None if frame is None else self._frame_text(frame, live=False)
            if text is None:
                held = f"it holds {first}..{last}" if last >= first else "it is empty"
                page.send(_notice("error", f"update {request.index} is not in the history ({held})"))
            else:
                page.live = False
                page.send(text, frame=True)
        elif isinstance(request, Live):
            page.live = True
            if self._latest_frame is not None:
                page.send(self._latest_frame, frame=True)

    # ---------------------------------------------------------------- lifecycle

    def close(self) -> None:
        """Stop the wire's workers and the web server (the Peer is the caller's to close)."""
        if self._stop.is_set():
            return
        self._stop.set()
        for thread in self._threads:
            thread.join(timeout=3)

        async def shutdown():
            for page in list(self._pages):
                await page.ws.close()
            if self._runner is not None:
                await self._runner.cleanup()
        asyncio.run_coroutine_threadsafe(shutdown(), self.loop).result(timeout=10)
        self.loop.call_soon_threadsafe(self.loop.stop)
        self._loop_thread.join(timeout=5)
        self.loop.close()


def serve(peer: Peer, host: str = "127.0.0.1", port: int = 8765, history: int = 500) -> ConsoleServer:
    return ConsoleServer(peer, host, port, history)


def run(args) -> int:
    try:
        host, port = parse_bind(args.bind)
        peer = Peer.from_args("console", args)
    except (OSError, ValueError) as exc:
        print(f"langmap console: {exc}", file=sys.stderr)
        return 2
    with peer:
        try:
            console = serve(peer, host, port, args.history)
        except (OSError, ValueError) as exc:
            print(f"langmap console: cannot serve on {args.bind}: {exc}", file=sys.stderr)
            return 1
        print(f"langmap console: {console.url} (robot {args.robot}); Ctrl-C to stop", flush=True)
        try:
            threading.Event().wait()
        except KeyboardInterrupt:
            pass
        finally:
            console.close()
    return 0
