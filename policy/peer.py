"""`langmap policy`: the belief-space policy as a Zenoh peer (docs/contracts.md, "The follow loop").

The only policy module that touches the wire. Subscriptions decode and enqueue; one worker
thread runs the loop: on a parse, wait for a distribution carrying its command id, decide,
put the action; after a move wait for the robot's `action_done` and a distribution that
has folded that observation; a stop advances the SDC, a stop on the last one is "arrived".
A new command preempts the current one; an addition or a correction to it keeps its history
(policy/utterances.py). A later clause that cannot be grounded from the earlier stop may send the
loop back to the earlier clause (policy/across.py, a `reopened` status). A silent mapper is asked through its queryable; if that fails too, a "waiting" status, not a crash.
A command never hangs silently (docs/reliability.md): it ends `gave_up`, saying why, when the robot
starts again mid-command (its observations restart at seq 0) or when a peer stays silent for
`give_up_after` seconds.
"""

from __future__ import annotations

import dataclasses
import logging
import queue
import threading
import time
from typing import Optional

from bridge import keys
from bridge.messages import Answer, MapDistribution, Parse, Question, Status
from bridge.schema import MAX_INT, WireError
from bridge.session import Peer, StopSignal

from . import utterances
from .across import Across
from .costmaps.clauses import ConstrainedClauses
from .decision import Policy
from .questions import Dialogue
from .settings import settings

log = logging.getLogger(__name__)


class PolicyPeer:
    """The follow loop's policy side, running on its own thread until `close()`."""

    def __init__(self, peer: Peer, policy: Policy, max_steps: Optional[int] = None, config: Optional[dict] = None,
                 dialogue: Optional[Dialogue] = None):
        self.peer = peer
        self.policy = policy
        self.config = config or settings("peer")
        self.max_steps = int(max_steps or settings("episode")["max_steps"])
        self.clauses = ConstrainedClauses()        # clauses with a mode or path constraints (thesis Ch. 8)
        self.dialogue = dialogue                   # None: the policy never asks (policy/questions.py)
        self.across = Across()                     # an earlier clause reopened when a later one cannot be grounded
        self.events: queue.Queue = queue.Queue()
        self.parse: Optional[Parse] = None
        self.arrived: Optional[tuple[Parse, int]] = None   # the command last arrived in, and its SDC
        self.decision: Optional[Status] = None                # the latest decision status
        self.latest: Optional[MapDistribution] = None
        self.sdc = 0
        self.decisions = 0
        self.waiting_for: Optional[str] = None     # "map" | "action_done" | "observation" | "answer"
        self.need_seq = -1
        self.moving_for: Optional[str] = None      # a replaced command whose action the robot still runs
        self.need_annotation = 0                   # the utterance the next decision's map must have folded
        self.going_back = False                    # "go back" said: backtrack before the next decision
        self.since = time.monotonic()          # of the last wait or "waiting" status
        self.stalled_since = self.since        # of the current wait
        self._stop = threading.Event()
        robot = peer.robot
        peer.subscribe(keys.language_parse(robot), lambda k, p: self.events.put(("parse", Parse.from_json(p))))
        self._compact_seen = False
        peer.subscribe(keys.map_compact(robot), self._on_compact)
        peer.subscribe(keys.map_distribution(robot), self._on_v1)
        peer.subscribe(keys.status(robot), lambda k, p: self.events.put(("status", Status.from_json(p))))
        peer.subscribe(keys.answer(robot), lambda k, p: self.events.put(("answer", Answer.from_json(p))))
        peer.queryable(keys.policy_decision(robot), self._answer_decision)
        self._thread = threading.Thread(target=self._loop, name="policy-loop", daemon=True)
        self._thread.start()

    def _on_compact(self, key, payload) -> None:
        message = MapDistribution.from_json(payload)   # only a map that decodes retires the v1 stream
        self._compact_seen = True
        self.events.put(("map", message))

    def _on_v1(self, key, payload) -> None:
        """The v1 stream only until the mapper's compact stream shows up (a mapper that publishes
        only v1 still drives the policy); then decoding it would only repeat the compact one."""
        if not self._compact_seen:
            self.events.put(("map", MapDistribution.from_json(payload)))

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2)

    # ------------------------------------------------------------------ loop
    def _loop(self) -> None:
        while not self._stop.is_set():
            timeout = float(self.config["map_timeout"])
            try:
                kind, message = ("unanswered", None) if self._answer_overdue() else self.events.get(timeout=0.1)
            except queue.Empty:
                if self.waiting_for not in (None, "answer") and time.monotonic() - self.since > timeout:
                    self._report_waiting(timeout)
                continue
            try:
                self._handle(kind, message)
            except WireError as exc:  # an input the wire schema let through but the policy cannot use
                self.peer.report_error(self._key_of(kind), exc)
                continue
            try:
                self._advance()
            except Exception as exc:  # a bad decision must not stop the peer
                log.exception("policy decision")
                self.peer.report_error(keys.policy_decision(self.peer.robot), WireError(
                    "decision", f"command {self.parse.command_id if self.parse else None}, SDC {self.sdc}: "
                                f"{type(exc).__name__}: {exc}"))

    def _key_of(self, kind: str) -> str:
        robot = self.peer.robot
        return {"parse": keys.language_parse(robot), "map": keys.map_compact(robot), "status": keys.status(robot),
                "answer": keys.answer(robot)}[kind]

    def _handle(self, kind: str, message) -> None:
        if kind == "parse" and message.kind != "command":
            self._utterance(message)
        elif kind == "parse":
            if self.parse is not None and message.command_id == self.parse.command_id:
                return                                  # the same command again: keep following it
            # the robot still runs the replaced command's action: the first decision of this one
            # waits for it to end and be observed, or it would start from where the robot was
            self.moving_for = self.parse.command_id if self.parse and self.waiting_for == "action_done" else None
            self.parse, self.sdc, self.decisions, self.need_annotation = message, 0, 0, 0
            self.arrived = None
            self.going_back = False
            self.policy.reset()
            self.clauses.reset()
            if self.dialogue is not None:
                self.dialogue.reset(message.command_id)
            self.across.reset(message.command_id)
            try:
                self.policy.prepare(message, self.latest)
            except ValueError as exc:
                self.parse = None
                raise WireError("sdcs", f"the policy cannot read this parse: {exc}") from None
            self._wait("action_done" if self.moving_for else "map")
            self.peer.status("command", command_id=message.command_id, sdcs=len(message.sdcs))
            if not message.sdcs:
                self._finish("gave_up", reason="the direction has no SDC to follow")
        elif kind == "map":
            self.latest = message
        elif kind in ("answer", "unanswered"):
            self._settle(message)
        elif kind == "status" and self.parse is not None and self.decisions and restarted_robot(message):
            self._finish("gave_up", reason=f"the robot ({message.component}) started again mid-command, "
                                           "its observations from seq 0: send the direction again")
        elif kind == "status" and self.waiting_for == "action_done" and message.event == "action_done":
            cid = message.detail.get("command_id")
            if cid is None or self.parse is None or cid in (self.parse.command_id, self.moving_for):
                self.need_seq = observation_seq(message.detail)
                self.moving_for = None
                self._wait("observation")

    def _utterance(self, parse: Parse) -> None:
        """An addition or correction to the running command: the same command goes on. A
        correction to the command the robot has just arrived in reopens it at its last clause."""
        if self.parse is None and self.arrived is not None and parse.command_id == self.arrived[0].command_id \
                and parse.kind == "correction" and parse.control != "stop":
            (self.parse, self.sdc), self.arrived = self.arrived, None
            self._wait("map")
            self.peer.status("resumed", command_id=parse.command_id, sdc=self.sdc + 1, of=len(self.parse.sdcs),
                             seq=parse.annotations.seq)
        if self.parse is None or parse.command_id != self.parse.command_id:
            raise WireError("command_id", f"{parse.kind} to command {parse.command_id!r}, but the running command "
                                          f"is {self.parse.command_id if self.parse else None!r}")
        if parse.control == "stop":
            self.peer.put(keys.policy_action(self.peer.robot), utterances.halt(parse.command_id, self.sdc))
            self._finish("gave_up", reason="halted: the user said stop")
            return
        self.parse = dataclasses.replace(self.parse, sdcs=utterances.amended(self.parse.sdcs, self.sdc, parse))
        self.need_annotation = parse.annotations.seq
        self.going_back = parse.control == "back"
        self.policy.prepare(parse, self.latest)

    def _ready(self) -> bool:
        d = self.latest
        if self.parse is None or d is None or d.command_id != self.parse.command_id:
            return False
        if d.annotation_seq < self.need_annotation:
            return False
        return self.waiting_for == "map" or (self.waiting_for == "observation" and d.observation_seq >= self.need_seq)

    def _advance(self) -> None:
        while self._ready():
            if self.decisions >= self.max_steps:
                self._finish("gave_up", reason=f"no arrival within {self.max_steps} decisions")
                return
            self._decide()

    def _decide(self) -> None:
        parse, d = self.parse, self.latest
        if self.going_back:
            self.going_back = False
            action = utterances.back(parse.command_id, self.sdc, d, self.policy.history.places)
            if action is not None:
                self.decisions += 1
                self.peer.put(keys.policy_action(self.peer.robot), action)
                self._decided(command_id=parse.command_id, sdc=self.sdc + 1, of=len(parse.sdcs),
                              kind=action.kind, target=action.target, place=d.places.visited, landmark=None,
                              decisions=self.decisions, observation_seq=d.observation_seq,
                              annotation_seq=d.annotation_seq, said="back")
                self._wait("action_done")
                return
        reopened = self.across.consider(parse, self.sdc, d)
        if reopened is not None:
            self.peer.status("reopened", command_id=parse.command_id, sdc=reopened.sdc_index + 1, of=len(parse.sdcs),
                             left=list(reopened.left), to=list(reopened.to), reach=reopened.reach,
                             share=reopened.share)
            self.policy.reopen(parse.command_id, reopened.sdc_index)
            self.sdc = reopened.sdc_index
        d = self.across.view(d, self.sdc)
        sdc = parse.sdcs[self.sdc]
        if self.dialogue is not None:
            question = self.dialogue.consider(parse, self.sdc, d)
            if question is not None:
                self._ask(question)
                return
            d = self.dialogue.view(d, self.sdc)
        if self.clauses.handles(sdc):
            action, costmap = self.clauses.decide(parse.command_id, self.sdc, sdc, d)
            self.peer.put(keys.policy_costmap(self.peer.robot), costmap)
            alternatives = []
        else:
            decision = self.policy.evaluate(parse.sdcs, self.sdc, d)
            action = decision.action(parse.command_id, self.sdc)
            alternatives = [{"kind": c.kind, "target": c.target, "landmark": c.landmark, "cost": round(cost, 4)}
                            for c, cost in decision.ranked(int(self.config["top_alternatives"]) + 1)[1:]]
        self.decisions += 1
        self.peer.put(keys.policy_action(self.peer.robot), action)
        self._decided(command_id=parse.command_id, sdc=self.sdc + 1, of=len(parse.sdcs),
                      kind=action.kind, target=action.target, place=d.places.visited, landmark=action.landmark,
                      cost=round(action.cost, 4), final_heading=action.final_heading,
                      alternatives=alternatives, decisions=self.decisions,
                      observation_seq=d.observation_seq, annotation_seq=d.annotation_seq)
        if action.kind != "stop":
            self._wait("action_done")
        elif self.sdc + 1 < len(parse.sdcs):
            self.across.stopped(self.sdc, d)
            self.sdc += 1                               # contracts.md step 4: on to the next SDC at once
        else:
            self._finish("arrived")

    def _decided(self, **detail) -> None:
        self.decision = Status(component=self.peer.component, event="decision", stamp=time.time(), detail=detail)
        self.peer.put(keys.status(self.peer.robot), self.decision)

    def _answer_decision(self, key: str, parameters: dict) -> Status:
        """The latest `decision` status, for the language peer to read an utterance against: on
        the status stream it may come after the utterance a user said on seeing it."""
        return self.decision or Status(component=self.peer.component, event="none", stamp=time.time())

    def _ask(self, question: Question) -> None:
        self.peer.put(keys.question(self.peer.robot), question)
        self.peer.status("question", command_id=question.command_id, question_id=question.question_id,
                         sdc=question.sdc_index + 1, text=question.text, options=[o.label for o in question.options])
        self._wait("answer")

    def _answer_overdue(self) -> bool:
        return self.waiting_for == "answer" and time.monotonic() - self.since > float(self.dialogue.config["wait_s"])

    def _settle(self, answer: Optional[Answer]) -> None:
        """An answer to the open question (WireError, nothing changed, when it is not one), or
        none in time: either way the policy decides again, on what the answer left."""
        if answer is None:
            question = self.dialogue.expire()
            self.peer.status("unanswered", command_id=question.command_id, question_id=question.question_id,
                             reason=f"no answer within {float(self.dialogue.config['wait_s']):g} s: "
                                    "carrying on with the best guess")
        else:
            if self.dialogue is None:
                raise WireError("question_id", "this policy asks no questions (langmap policy --ask)")
            question = self.dialogue.open
            option = self.dialogue.answer(answer)
            self.peer.status("answered", command_id=question.command_id, question_id=question.question_id,
                             option=option.label, node_ids=option.node_ids)
        self._wait("map")

    def _finish(self, event: str, **detail) -> None:
        self.peer.status(event, command_id=self.parse.command_id,
                         sdcs_completed=self.sdc + (event == "arrived"), decisions=self.decisions, **detail)
        self.arrived = (self.parse, self.sdc) if event == "arrived" else None
        self.parse, self.waiting_for = None, None
        if self.dialogue is not None:
            self.dialogue.expire()

    def _wait(self, what: str) -> None:
        self.waiting_for, self.since = what, time.monotonic()
        self.stalled_since = self.since

    def _ask_mapper(self) -> bool:
        """Retry a silent stream with the mapper's queryable, in the compact encoding (each shared
        node once, decoded to an equal distribution); True when it answered."""
        answered = False
        for reply in self.peer.query(f"{keys.map_query(self.peer.robot)}?format=compact", timeout=1.0):
            if reply.ok:
                try:
                    self.events.put(("map", MapDistribution.from_json(reply.payload)))
                    answered = True
                except WireError as exc:
                    self.peer.report_error(keys.map_query(self.peer.robot), exc, reply.payload)
        return answered

    def _report_waiting(self, timeout: float) -> None:
        if self.waiting_for in ("map", "observation") and self._ask_mapper():
            self.since = time.monotonic()
            return
        cid = self.parse.command_id if self.parse else None
        reason = {"map": f"no map distribution for command {cid} after {timeout:g} s: is the mapper running?",
                  "action_done": f"the robot has not reported action_done after {timeout:g} s: is it running?",
                  "observation": f"no distribution with observation_seq >= {self.need_seq} after {timeout:g} s: "
                                 "is the mapper running?"}[self.waiting_for]
        give_up = float(self.config["give_up_after"])
        if time.monotonic() - self.stalled_since > give_up:
            self._finish("gave_up", reason=f"{reason} Gave up after {give_up:g} s.")
            return
        self.peer.status("waiting", command_id=cid, reason=reason)
        self.since = time.monotonic()


def restarted_robot(status: Status) -> bool:
    """A robot's `started` status (contracts.md, the follow loop step 1): its observations begin at 0.

    It ends a command only once the policy has acted in it (a seq to wait for, a pose it moved
    from): it comes on another link than the parse, so under load it can follow a parse it
    preceded, and before the first action a start breaks nothing."""
    return status.event == "started" and status.detail.get("observation_seq") == 0


def observation_seq(detail: dict) -> int:
    """The seq an `action_done` status says the robot's move ended with (docs/contracts.md, the
    follow loop step 5); WireError naming `detail.observation_seq` for anything but a seq."""
    seq = detail.get("observation_seq")
    if type(seq) is not int or not 0 <= seq <= MAX_INT:
        raise WireError("detail.observation_seq", f"must be an observation seq (an integer 0 to 2^53 - 1), "
                                                  f"got {repr(seq)[:40]}")
    return seq


def serve(peer: Peer, model=None, seed: int = 0, *, policy: Optional[Policy] = None,
          max_steps: Optional[int] = None, ask: Optional[bool] = None) -> PolicyPeer:
    """Declare the policy's subscriptions on an open peer; `.close()` the result to stop. With
    `ask` (default: `questions.ask` of configs/policy.yaml) it asks when the words do not decide.

    The policy is deterministic (argmin), so `seed` only names the run in its status.
    """
    config = settings("questions")
    ask = bool(config["ask"]) if ask is None else ask
    served = PolicyPeer(peer, policy or Policy(model), max_steps, dialogue=Dialogue(config) if ask else None)
    peer.status("ready", model=str(model) if model else "default", seed=seed, asks=ask)
    return served


def configure(parser, command: str) -> None:
    parser.add_argument("--model", default=None, help="policy model file (default: the shipped policy/models/default.json)")
    parser.add_argument("--seed", type=int, default=0, help="run seed (default %(default)s)")
    parser.add_argument("--max-steps", type=int, default=None, help="decisions per command before giving up")
    parser.add_argument("--ask", action="store_true", default=None,
                        help="ask a question on the question key when the words do not decide what a clause's "
                             "landmark is; answers on the answer key (langmap say --answer QID TEXT)")


def run(args) -> int:
    """Serve until Ctrl-C or SIGTERM; both end cleanly (token withdrawn, session closed, rc 0)."""
    stop = StopSignal()
    with Peer.from_args("policy", args) as peer:
        served = serve(peer, args.model, args.seed, max_steps=args.max_steps, ask=args.ask)
        print(f"policy peer for {args.robot} ready (Ctrl-C to stop)", flush=True)
        try:
            stop.wait()
        finally:
            served.close()
            peer.status("stopped")
    return 0
