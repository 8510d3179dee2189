"""What the console page draws, built from the wire's messages: plain data, no Zenoh, no server.

A map update becomes one frame: the robot with its covariance, its path so far, the place
graph with its frontiers, and the map's nodes merged across particles (thesis Eq. 5.9: a node
object shared by particles is one node of the distribution) with their probability mass, the
summed weight of the particles that hold them, and their 2σ covariance ellipse. A frame is
bounded whatever the distribution's size: at most `MAX_NODES` nodes (the heaviest) and the last
`MAX_TRAIL` points of the path, so the page draws 100 particles × 200 nodes as fast as 10 × 20.
"""

from __future__ import annotations

import math
from collections import deque
from typing import Optional

import numpy as np

from ..messages import Action, ErrorReport, MapDistribution, Parse, Question, Status

MAX_NODES = 400          # nodes per frame, heaviest first
MAX_TRAIL = 2000         # points of the robot's path per frame
TRAIL_STEP_M = 0.05      # a new path point once the robot has moved this far
SIGMAS = 2.0             # covariance ellipses at 2σ
MAX_ERRORS = 20          # error reports the page lists, newest first


def ellipse(cov) -> tuple[float, float, float]:
    """(rx, ry, angle in degrees) of the `SIGMAS` ellipse of a 2×2 covariance."""
    values, vectors = np.linalg.eigh(np.asarray(cov, dtype=float)[:2, :2])
    values = np.clip(values, 0.0, None)
    angle = math.degrees(math.atan2(vectors[1, 1], vectors[0, 1]))
    return SIGMAS * math.sqrt(values[1]), SIGMAS * math.sqrt(values[0]), angle


def _r(value: float) -> float:
    return round(float(value), 3)


def merged_nodes(dist: MapDistribution) -> list[dict]:
    """Each distinct node of the distribution once, with the mass of the particles that hold it,
    heaviest first and at most `MAX_NODES`."""
    mass: dict[int, float] = {}
    nodes: dict[int, object] = {}
    for particle in dist.particles:
        for node in particle.nodes:
            key = id(node)
            nodes[key] = node
            mass[key] = mass.get(key, 0.0) + particle.weight
    ranked = sorted(mass, key=mass.__getitem__, reverse=True)[:MAX_NODES]
    out = []
    for key in ranked:
        node = nodes[key]
        rx, ry, angle = ellipse(node.cov)
        item = {"id": node.id, "kind": node.kind, "label": node.label, "status": node.status,
                "mass": _r(min(mass[key], 1.0)), "x": _r(node.mean[0]), "y": _r(node.mean[1]),
                "rx": _r(rx), "ry": _r(ry), "angle": _r(angle)}
        if node.extent:
            item["extent"] = [[_r(x), _r(y)] for x, y in node.extent]
        out.append(item)
    return out


def places_view(dist: MapDistribution) -> dict:
    return {"visited": dist.places.visited,
            "nodes": [[n.id, _r(n.x), _r(n.y), bool(n.frontier)] for n in dist.places.nodes],
            "edges": [[a, b] for a, b in dist.places.edges]}


def action_view(action: Optional[Action]) -> Optional[dict]:
    if action is None:
        return None
    return {"command_id": action.command_id, "sdc_index": action.sdc_index, "kind": action.kind,
            "target": action.target, "path": list(action.path), "landmark": action.landmark,
            "cost": _r(action.cost)}


def parse_view(parse: Parse) -> dict:
    """The direction as the language peer read it: each SDC as its filled fields."""
    sdcs = []
    for sdc in parse.sdcs:
        fields = {k: v for k, v in vars(sdc).items() if v not in (None, [], {})}
        if sdc.distance is not None:
            fields["distance"] = f"{sdc.distance.value:g} {sdc.distance.unit}"
        if sdc.constraints:
            fields["constraints"] = [" ".join(str(v) for v in (("not" if c.negated else None), c.relation,
                                                               c.landmark, c.side) if v) for c in sdc.constraints]
        sdcs.append(fields)
    return {"type": "parse", "command_id": parse.command_id, "text": parse.text, "sdcs": sdcs,
            "warnings": list(parse.warnings), "said": []}


def question_view(question: Question) -> dict:
    """The policy's open question with its options; closing it sets `outcome` ("no answer" or the option)."""
    return {"type": "question", "command_id": question.command_id, "question_id": question.question_id,
            "text": question.text, "options": [{"label": o.label, "description": o.description}
                                                for o in question.options],
            "open": True, "outcome": None}


def error_view(report: ErrorReport) -> dict:
    return {"component": report.component, "key": report.key, "field": report.field, "reason": report.reason,
            "stamp": report.stamp}


class ConsoleState:
    """What the console knows, updated from the wire one message at a time (one thread).

    Frames (map updates) go into a bounded history the page's slider looks back over; the
    rest (parse, peers, errors) is the latest of each.
    """

    def __init__(self, history: int = 500):
        self.frames: deque[tuple[int, dict]] = deque(maxlen=history)
        self.count = 0
        self.trail: deque[tuple[float, float]] = deque(maxlen=MAX_TRAIL)
        self.action: Optional[Action] = None
        self.parse: Optional[dict] = None
        self.alive: list[str] = []
        self.last_status: dict[str, dict] = {}
        self.errors: deque[dict] = deque(maxlen=MAX_ERRORS)
        self.asked: Optional[dict] = None           # the last question's view, open or closed

    def on_map(self, dist: MapDistribution) -> dict:
        """The frame of a map update, kept in the history."""
        x, y = dist.robot.x, dist.robot.y
        if not self.trail or math.dist(self.trail[-1], (x, y)) >= TRAIL_STEP_M:
            self.trail.append((_r(x), _r(y)))
        rx, ry, angle = ellipse([row[:2] for row in dist.robot.cov[:2]])
        frame = {"type": "frame", "index": self.count, "seq": dist.seq, "observation_seq": dist.observation_seq,
                 "command_id": dist.command_id, "ess": _r(dist.ess), "particles": len(dist.particles),
                 "robot": {"x": _r(x), "y": _r(y), "theta": _r(dist.robot.theta), "rx": _r(rx), "ry": _r(ry),
                           "angle": _r(angle)},
                 "trail": list(self.trail), "places": places_view(dist), "nodes": merged_nodes(dist),
                 "action": action_view(self.action)}
        self.frames.append((self.count, frame))
        self.count += 1
        return frame

    def frame(self, index: int) -> Optional[dict]:
        """A frame of the history by its index; None once it has left the history (or never was)."""
        if not self.frames or not self.frames[0][0] <= index <= self.frames[-1][0]:
            return None
        return self.frames[index - self.frames[0][0]][1]

    def span(self) -> tuple[int, int]:
        """(first, last) index in the history; (0, -1) when empty."""
        return (self.frames[0][0], self.frames[-1][0]) if self.frames else (0, -1)

    def on_action(self, action: Action) -> dict:
        self.action = action
        return {"type": "action", "action": action_view(action)}

    def on_parse(self, parse: Parse) -> dict:
        """A command's parse replaces the direction shown; what is said to it later is listed under it."""
        if parse.kind != "command" and self.parse is not None and self.parse["command_id"] == parse.command_id:
            self.parse = {**self.parse, "said": [*self.parse["said"], {"kind": parse.kind, "text": parse.text}]}
        else:
            self.parse = parse_view(parse)
        return self.parse

    def on_status(self, status: Status) -> list[dict]:
        """The peers message, and the question's when this status closes it."""
        self.last_status[status.component] = {"event": status.event, "stamp": status.stamp}
        asked = self.asked
        closed = asked is not None and asked["open"] and status.component == "policy" and (
            status.event in ("answered", "unanswered", "arrived", "gave_up", "command")) and (
            status.detail.get("question_id") in (None, asked["question_id"]))
        if not closed:
            return [self.peers()]
        outcome = status.detail.get("option") if status.event == "answered" else "no answer"
        self.asked = {**asked, "open": False, "outcome": outcome or "no answer"}
        return [self.peers(), self.asked]

    def on_question(self, question: Question) -> dict:
        self.asked = question_view(question)
        return self.asked

    def on_alive(self, alive: set[str]) -> Optional[dict]:
        """The peers message when the live set changed, else None."""
        alive = sorted(alive)
        if alive == self.alive:
            return None
        self.alive = alive
        return self.peers()

    def peers(self) -> dict:
        return {"type": "peers", "alive": self.alive, "status": self.last_status}

    def on_error(self, report: ErrorReport) -> dict:
        self.errors.appendleft(error_view(report))
        return self.error_list()

    def error_list(self) -> dict:
        return {"type": "errors", "errors": list(self.errors)}
