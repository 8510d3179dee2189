"""The console in a real browser: headless Chromium (Debian's `chromium`) driven over its DevTools
protocol opens the page, a direction is typed into its text box, and the DOM and screenshots show
the robot marker move and hypotheses appear. The screenshots are kept under
$LANGMAP_TEST_ARTIFACTS (default: the test's tmp dir)."""

import asyncio
import base64
import contextlib
import io
import itertools
import json
import math
import os
import queue
import shutil
import subprocess
import time
from pathlib import Path

import aiohttp
import numpy as np
import pytest
from PIL import Image

from bridge import keys
from bridge.console import server as console_server
from bridge.messages import Question, Status
from bridge.session import free_tcp_endpoint
from bridge.sim.answering import Oracle
from bridge.sim.worlds import hydrant_cone
from policy.runs.follow import local_peers, wait_alive
from policy.runs.record import SUCCESS_RADIUS_M

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="no Chromium here (Debian package `chromium`; "
                                                          "`make setup` installs it where apt-get and root are available)")
ROBOT_RGB = (0xD6, 0x28, 0x28)   # --robot in console.css
TEXT = "go to the hydrant behind the cone"


class DevTools:
    """A minimal Chrome DevTools Protocol client over aiohttp's websocket."""

    def __init__(self, ws):
        self.ws, self.ids = ws, itertools.count(1)

    async def call(self, method, **params):
        call_id = next(self.ids)
        await self.ws.send_json({"id": call_id, "method": method, "params": params})
        while True:
            message = json.loads((await self.ws.receive(timeout=30)).data)
            if message.get("id") == call_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message["result"]

    async def evaluate(self, expression):
        result = await self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        return result["result"].get("value")

    async def screenshot(self, path):
        data = base64.b64decode((await self.call("Page.captureScreenshot", format="png"))["data"])
        Path(path).write_bytes(data)
        return np.asarray(Image.open(io.BytesIO(data)).convert("RGB")).astype(int)

    async def wait_for(self, expression, timeout=60.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            value = await self.evaluate(expression)
            if value:
                return value
            await asyncio.sleep(0.2)
        raise AssertionError(f"page never satisfied {expression!r} within {timeout} s")


def robot_pixels(image, tolerance=40):
    """(count, centroid row/col) of the robot marker's pixels."""
    return _count(np.abs(image - np.array(ROBOT_RGB)).sum(axis=2) <= tolerance)


def hypothesis_pixels(image):
    """How many pixels are the hypotheses' purple, whatever their opacity over white."""
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    return _count((b - g > 40) & (r - g > 20))[0]


def _count(mask):
    rows, cols = np.nonzero(mask)
    return len(rows), (rows.mean(), cols.mean()) if len(rows) else None


@pytest.fixture
def chromium(tmp_path):
    port = int(free_tcp_endpoint().rsplit(":", 1)[1])
    process = subprocess.Popen([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                                "--no-first-run", "--disable-background-networking", "--disable-component-update",
                                "--disable-sync", f"--user-data-dir={tmp_path / 'profile'}", "--window-size=1280,800",
                                f"--remote-debugging-port={port}", "--remote-debugging-address=127.0.0.1",
                                "about:blank"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    yield port
    process.terminate()
    try:
        process.wait(timeout=10)
    except subprocess.TimeoutExpired:
        process.kill()


async def open_page(session, port, url):
    deadline = time.monotonic() + 30
    while True:
        try:
            async with session.get(f"http://127.0.0.1:{port}/json/list") as response:
                targets = [t for t in await response.json() if t.get("type") == "page"]
            if targets:
                break
        except OSError:
            pass
        if time.monotonic() > deadline:
            raise AssertionError("Chromium's DevTools endpoint never came up")
        await asyncio.sleep(0.2)
    ws = await session.ws_connect(targets[0]["webSocketDebuggerUrl"], max_msg_size=0)
    tools = DevTools(ws)
    await tools.call("Page.enable")
    await tools.call("Page.navigate", url=url)
    return tools


@contextlib.contextmanager
def console_for(world, seed: int, ask: bool = False, observers=()):
    """The four peers on a private hub, a console on its own peer, and a peer for each observer."""
    with local_peers(world, seed=seed, ask=ask, observers=("console", *observers)) as (endpoint, sim, peer, *others):
        wait_alive(peer, timeout=20)
        console = console_server.serve(peer, "127.0.0.1", 0)
        try:
            yield sim, console, others
        finally:
            console.close()


def test_a_direction_typed_into_the_page_moves_the_robot_and_shows_hypotheses(chromium, tmp_path):
    artifacts = Path(os.environ.get("LANGMAP_TEST_ARTIFACTS", tmp_path))
    artifacts.mkdir(parents=True, exist_ok=True)
    world = hydrant_cone.generate("1H2C", seed=3, sensor_range=3.0, relation="behind")
    with console_for(world, seed=0) as (sim, console, _):
        async def drive():
            async with aiohttp.ClientSession() as session:
                page = await open_page(session, chromium, console.url)
                await page.wait_for("Number(document.body.dataset.frames || 0) > 0")
                await page.wait_for("document.getElementById('peers').textContent.includes('mapper')")
                start = json.loads(await page.evaluate("JSON.stringify(document.getElementById('robot').dataset)"))
                hyps_before = await page.evaluate("document.querySelectorAll('.node.hypothesized').length")
                before = await page.screenshot(artifacts / "console-before.png")
                await page.evaluate("document.getElementById('direction').focus()")
                await page.call("Input.insertText", text=TEXT)
                await page.call("Input.dispatchKeyEvent", type="keyDown", key="Enter", code="Enter",
                                windowsVirtualKeyCode=13, text="\r")
                await page.call("Input.dispatchKeyEvent", type="keyUp", key="Enter", code="Enter",
                                windowsVirtualKeyCode=13)
                await page.wait_for("document.getElementById('notices').textContent.includes('sent direction')")
                moved = ("(() => { const d = document.getElementById('robot').dataset;"
                         f" return Math.hypot(d.x - {start['x']}, d.y - {start['y']}) > 0.5; }})()")
                await page.wait_for(moved, timeout=90)
                await page.wait_for("document.querySelectorAll('.node.hypothesized').length > 0")
                await page.wait_for("document.querySelector('#parse .sdc.current') !== null")
                await asyncio.sleep(0.5)
                after = await page.screenshot(artifacts / "console.png")
                hyps_after = await page.evaluate("document.querySelectorAll('.node.hypothesized').length")
                parse_text = await page.evaluate("document.getElementById('parse').textContent")
                box = json.loads(await page.evaluate(
                    "JSON.stringify(document.getElementById('map').getBoundingClientRect())"))
                return start, hyps_before, hyps_after, parse_text, before, after, box

        start, hyps_before, hyps_after, parse_text, before, after, box = asyncio.run(drive())
    assert hyps_before == 0 and hyps_after > 0
    rows, cols = slice(int(box["top"]), int(box["bottom"])), slice(int(box["left"]), int(box["right"]))
    before, after = before[rows, cols], after[rows, cols]     # the map alone, not the legend
    assert TEXT in parse_text and "hydrant" in parse_text
    robot_before, robot_after = robot_pixels(before), robot_pixels(after)
    assert robot_before[0] > 20 and robot_after[0] > 20, "the robot marker is not on the screenshots"
    assert np.hypot(*np.subtract(robot_before[1], robot_after[1])) > 3, "the robot marker did not move on screen"
    assert hypothesis_pixels(before) == 0 < hypothesis_pixels(after), "no hypothesis drawn"


def test_the_robots_question_is_answered_with_a_click_and_the_robot_goes_to_the_hydrant_chosen(chromium, tmp_path):
    world = hydrant_cone.generate("2H1C", seed=3, sensor_range=3.0)   # two hydrants: "go to the hydrant" asks
    oracle = Oracle(world)
    with console_for(world, seed=3, ask=True, observers=("user",)) as (sim, console, (user,)):
        events: queue.Queue = queue.Queue()
        user.subscribe(keys.status(), lambda k, p: events.put(Status.from_json(p)))
        user.subscribe(keys.question(), lambda k, p: events.put(Question.from_json(p)))

        async def drive():
            async with aiohttp.ClientSession() as session:
                page = await open_page(session, chromium, console.url)
                await page.wait_for("document.getElementById('peers').textContent.includes('policy')")
                await page.evaluate("document.getElementById('direction').value = 'go to the hydrant'")
                await page.evaluate("document.getElementById('send').click()")
                await page.wait_for("document.querySelectorAll('#question.open button.option').length >= 2",
                                    timeout=90)
                asked = next(e for e in iter(lambda: events.get(timeout=60), None) if isinstance(e, Question))
                choice = oracle(asked)
                await page.evaluate(f"[...document.querySelectorAll('#question button.option')]"
                                    f".find((b) => b.textContent === {json.dumps(choice)}).click()")
                await page.wait_for("document.querySelector('#question.closed .outcome') !== null")
                outcome = await page.evaluate("document.querySelector('#question .outcome').textContent")
                return asked, choice, outcome

        asked, choice, outcome = asyncio.run(drive())
        end = next(e for e in iter(lambda: events.get(timeout=120), None)
                   if isinstance(e, Status) and e.component == "policy" and e.event in ("arrived", "gave_up"))
    picked = next(o for o in asked.options if o.description == choice)
    assert outcome == f"answered: {picked.label}"
    x, y, _ = sim.robot.pose
    assert end.event == "arrived" and math.dist((x, y), (world.goal.x, world.goal.y)) <= SUCCESS_RADIUS_M
