"""`langmap follow`: follow one direction with every part a Zenoh peer (thesis §7.3).

By default the mapper, language, policy and simulated robot run in this process, each its
own `Peer` on a private loopback hub, speaking exactly the wire they speak as separate
daemons (docs/contracts.md, the follow loop). With `--connect` it attaches to running
daemons instead, starts nothing, sends the command and follows the status stream.
The follower itself only watches: parse, actions, distributions and status; with `--ask` it
also answers the policy's questions, from this terminal or (`--oracle`) from the world's truth.
"""

from __future__ import annotations

import contextlib
import json
import logging
import math
import queue
import sys
import time
import uuid
from concurrent.futures import ThreadPoolExecutor
from typing import Callable, Optional, Sequence

from bridge import keys
from bridge.messages import Action, Answer, Command, MapDistribution, Parse, Question, Status
from bridge.recording import recording_of_run
from bridge.schema import WireError
from bridge.session import Peer, free_tcp_endpoint
from bridge.sim import detector
from bridge.sim import peer as sim_peer
from bridge.sim.answering import Oracle
from bridge.sim.config import load_config as sim_config
from bridge.sim.world import load_world
from language import peer as language_peer
from mapper import daemon as mapper_daemon

from .. import peer as policy_peer
from ..settings import settings
from .record import Run, Step, outcome, score_against
from .story import summary, tell

log = logging.getLogger(__name__)

# the peers a follow needs, named as their liveliness tokens (keys.alive)
COMPONENTS = ("mapper", "language", "policy", "robot-sim")
PEERS_NOT_ROBOT = ("mapper", "language", "policy")  # a robot bridge may have any other name
STOP_ACK_S = 2.0  # how long to wait after the verdict for the robot's last reports

Answerer = Callable[[Question], Optional[str]]   # a question → the answer's text, or None for no answer


def default_max_steps() -> int:
    """The same bound the policy peer and `run_episode` apply (configs/policy.yaml)."""

    return int(settings("episode")["max_steps"])


class FollowError(RuntimeError):
    """The run could not start or be followed (a peer missing, no map stream, ...)."""


def configure(parser, command: str) -> None:
    parser.add_argument("text", help='the direction, e.g. "go to the hydrant behind the cone"')
    parser.add_argument("--world", help="world file (YAML); required unless --connect attaches to a running robot")
    add_run_arguments(parser)
    parser.add_argument("--story", action="store_true", help="also print the story of the run, step by step")
    parser.add_argument("--render", metavar="PNG", help="draw the run: path by SDC and the map distribution at chosen steps")
    parser.add_argument("--record", metavar="MCAP", help="record the robot's whole wire during the run (as `langmap record`)")
    detector.add_arguments(parser)   # the simulated camera's faults; the mapper expects them


def add_run_arguments(parser) -> None:
    """Flags `follow` and `demo` share."""
    parser.add_argument("--json", action="store_true", help="print the outcome as one JSON object")
    parser.add_argument("--known-map", action="store_true", help="baseline: the simulator reveals the whole world at the start")
    parser.add_argument("--no-language-prior", action="store_true",
                        help="baseline: the mapper ignores the direction's annotations")
    parser.add_argument("--max-steps", type=int, default=None,
                        help="safety bound on decisions (default: episode.max_steps of configs/policy.yaml)")
    parser.add_argument("--timeout", type=float, default=300.0, help="seconds before giving up (default %(default)s)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the mapper, policy and simulator noise")
    parser.add_argument("--model", default=None, help="policy model file (default: the packaged model)")
    parser.add_argument("--ask", action="store_true",
                        help="the policy asks when the words do not decide what a clause's landmark is; "
                             "answer on this terminal (an option's number or your words; empty: no answer). "
                             "With --connect the running policy must have been started with --ask")
    parser.add_argument("--oracle", action="store_true",
                        help="with --ask and --world: the world's goal answers the questions (langmap oracle)")


# ---------------------------------------------------------------- the peers in one process

def open_peers(stack: contextlib.ExitStack, components: Sequence[str], robot: str, config, endpoint: str) -> list[Peer]:
    """Peers of `components` connected to `endpoint`, opened at once and closed at once when
    `stack` closes: each open waits about a quarter of a second on its links, most of it idle."""
    with ThreadPoolExecutor(max(1, len(components))) as pool:
        futures = [pool.submit(Peer, c, robot, config=config, connect=[endpoint]) for c in components]
    opened = [f.result() for f in futures if f.exception() is None]
    stack.callback(close_all, opened)
    failed = next((f.exception() for f in futures if f.exception() is not None), None)
    if failed is not None:
        raise failed
    return opened


def close_all(closables: Sequence) -> None:
    with ThreadPoolExecutor(max(1, len(closables))) as pool:
        list(pool.map(lambda c: c.close(), closables))


@contextlib.contextmanager
def local_peers(world, robot: str = keys.DEFAULT_ROBOT, *, seed: int = 0, model=None, known_map: bool = False,
                language_prior: bool = True, max_steps: Optional[int] = None, config=None, mapper_config=None,
                ask: bool = False, observers: Sequence[str] = ()):
    """Open the four peers on a private hub and `serve` each (the policy asking with `ask`);
    yields (endpoint, simulator, *a peer for each name in `observers`).

    The mapper listens on the hub (as `langmap mapper` does); the others connect to it.
    Everything opened is closed on exit: what serves first, then the peers.
    """

    endpoint = free_tcp_endpoint()
    with contextlib.ExitStack() as stack:
        mapper = stack.enter_context(Peer("mapper", robot, config=config, listen=[endpoint], connect=[]))
        language, policy, robot_peer, *watching = open_peers(
            stack, ("language", "policy", "robot-sim", *observers), robot, config, endpoint)
        served = [mapper_daemon.serve(mapper, mapper_config, seed=seed, language_prior=language_prior),
                  language_peer.serve(language),
                  policy_peer.serve(policy, model=model, seed=seed, max_steps=max_steps, ask=ask)]
        sim = sim_peer.serve(robot_peer, world, seed=seed, known_map=known_map)
        stack.callback(close_all, [*served, sim])      # each waits out its worker's poll: all at once
        yield (endpoint, sim, *watching)


# ---------------------------------------------------------------- following on the wire

def wait_alive(peer: Peer, components=COMPONENTS, timeout: float = 10.0) -> None:
    """Block until every component's liveliness token is visible, or name the missing ones."""
    missing = peer.wait_alive(components, timeout)
    if missing:
        raise FollowError(f"no {', '.join(sorted(missing))} peer alive on robot {peer.robot!r} within {timeout:g} s")


def wait_for_reader(peer: Peer, key: str, timeout: float) -> None:
    """Block until a subscriber of `key` is reachable (Peer.wait_for_reader says why it must be)."""
    if not peer.wait_for_reader(key, timeout):
        raise FollowError(f"nothing reads {key} within {timeout:g} s: is the language peer running?")


def follow(peer: Peer, text: str, *, command_id: Optional[str] = None, max_steps: Optional[int] = None,
           timeout: float = 300.0, ready_timeout: float = 20.0,
           components=COMPONENTS, robot_pose: Optional[Callable[[], tuple]] = None,
           answerer: Optional[Answerer] = None) -> Run:
    """Send `text` on the command key and record the run until it ends (contracts.md, follow loop).

    `robot_pose` (the simulator's ground truth, when in this process) gives the pose after
    each move; otherwise the robot's status, then the mapper's estimate, stand in for it.
    `answerer` answers the policy's questions about this command (a policy asking: `--ask`).
    """
    max_steps = max_steps or default_max_steps()
    command = Command(text=text, id=command_id or uuid.uuid4().hex[:12])
    command.validate()
    events: queue.Queue = queue.Queue()
    for key in (keys.status(peer.robot), keys.policy_action(peer.robot),
                keys.map_distribution(peer.robot), keys.language_parse(peer.robot)) + \
            ((keys.question(peer.robot),) if answerer is not None else ()):
        peer.subscribe(key, lambda k, payload: events.put((k, payload)))
    wait_alive(peer, components, ready_timeout)
    watcher = _Watcher(peer.robot, command.id, robot_pose)
    watcher.wait_for_map(peer, ready_timeout)
    run = Run(text=command.text, command_id=command.id, start_pose=watcher.pose())
    wait_for_reader(peer, keys.command(peer.robot), ready_timeout)
    started = time.monotonic()
    peer.put(keys.command(peer.robot), command)
    deadline = started + timeout
    while run.end_event == "timeout" and time.monotonic() < deadline:
        try:
            key, payload = events.get(timeout=min(1.0, max(0.0, deadline - time.monotonic())))
        except queue.Empty:
            continue
        if key == keys.question(peer.robot):
            _answer(peer, run, Question.from_json(payload), answerer)
            continue
        watcher.handle(run, key, payload)
        if (run.decisions >= max_steps and run.end_event == "timeout" and watcher.last_done(run)
                and run.steps[-1].action.kind != "stop"):
            run.end_event = "max_steps"
    run.wall_time = time.monotonic() - started
    _settle(watcher, run, events, STOP_ACK_S)
    run.final_distribution = watcher.latest
    run.end_pose, run.pose_source = watcher.pose(), watcher.pose_source()
    if run.steps and run.steps[-1].pose is None:
        run.steps[-1].pose = run.end_pose  # the final stop, before the robot's acknowledgement came
    return run


def _answer(peer: Peer, run: Run, question: Question, answerer: Answerer) -> None:
    """Put what `answerer` says to a question of this run on the answer key (nothing for None)."""
    if question.command_id != run.command_id:
        return
    run.questions.append(question)
    text = answerer(question)
    if text:
        peer.put(keys.answer(peer.robot), Answer(question_id=question.question_id, text=text,
                                                 command_id=question.command_id))


def ask_the_terminal(question: Question, stdin=None, out=None) -> Optional[str]:
    """The person at this terminal answers: a line of text, or an option's number; an empty
    line or the end of input is no answer (the policy carries on with its best guess)."""
    stdin, out = stdin or sys.stdin, out or sys.stderr      # the streams of the moment, not of the import
    print(f"the robot asks: {question.text}", file=out)
    for i, option in enumerate(question.options, 1):
        print(f"  {i}. {option.description}", file=out)
    print("your answer (its number or your words; empty: none): ", end="", file=out, flush=True)
    line = stdin.readline().strip()
    if line.isdigit() and 1 <= int(line) <= len(question.options):
        return question.options[int(line) - 1].description
    return line or None


def _settle(watcher: "_Watcher", run: Run, events: queue.Queue, grace: float) -> None:
    """Take in what is still on its way when the verdict comes, for at most `grace` s.

    Each key has its own worker thread and the peers their own links, so the policy's
    "arrived" can overtake its final stop action and the robot's last reports.
    """
    deadline = time.monotonic() + grace
    while not watcher.settled(run) and time.monotonic() < deadline:
        try:
            watcher.handle(run, *events.get(timeout=max(0.0, deadline - time.monotonic())))
        except queue.Empty:
            return


class _Watcher:
    """Decodes the streams of one command into its `Run` (single-threaded: the follow loop)."""

    def __init__(self, robot: str, command_id: str, robot_pose):
        self.distribution_key = keys.map_distribution(robot)
        self.keys = {keys.status(robot): self._status, keys.policy_action(robot): self._action,
                     self.distribution_key: self._distribution, keys.language_parse(robot): self._parse}
        self.command_id = command_id
        self.robot_pose = robot_pose
        self._latest: Optional[MapDistribution] = None
        self._undecoded: Optional[tuple] = None   # (run, payload) of the newest distribution, until read
        self.reported_pose: Optional[tuple] = None
        self.early: list[tuple[Optional[str], tuple]] = []  # robot reports that overtook their action

    @staticmethod
    def last_done(run: Run) -> bool:
        """The robot has reported the last action done (or acknowledged the stop)."""
        return bool(run.steps) and run.steps[-1].pose is not None

    def settled(self, run: Run) -> bool:
        stop_seen = run.end_event != "arrived" or (run.steps and run.steps[-1].action.kind == "stop")
        return bool(stop_seen) and self.last_done(run)

    def wait_for_map(self, peer: Peer, timeout: float) -> None:
        """Ready when the mapper answers a map query with a distribution that folded an observation.

        (The stream alone cannot say so: the mapper publishes only on change, and may have
        published its first distribution before this follower subscribed.)
        """
        deadline = time.monotonic() + timeout
        while self.latest is None and time.monotonic() < deadline:
            for reply in peer.query(keys.map_query(peer.robot), timeout=1.0):
                if reply.ok:
                    self._decode(self._distribution, None, reply.payload)
            if self.latest is not None and self.latest.observation_seq < 0:
                self.latest = None
            if self.latest is None:
                time.sleep(0.2)
        if self.latest is None:
            raise FollowError(f"no map from the mapper within {timeout:g} s: is the mapper running, and the robot "
                              f"publishing observations?")

    def handle(self, run: Run, key: str, payload: bytes) -> None:
        handler = self.keys.get(key)
        if handler is not None:
            self._decode(handler, run, payload)

    def _decode(self, handler, run, payload) -> None:
        try:
            handler(run, payload)
        except WireError as exc:
            log.warning("follow: ignoring an invalid message: %s", exc)
            if run is not None:
                run.rejected.append(str(exc))

    def _distribution(self, run, payload) -> None:
        """Kept as it came, decoded when read: most are superseded before an action needs one,
        and decoding every one would take the CPU from the peers in this process."""
        self._undecoded = (run, payload)

    @property
    def latest(self) -> Optional[MapDistribution]:
        if self._undecoded is not None:
            run, payload = self._undecoded
            self._undecoded = None
            self._decode(self._decoded, run, payload)
        return self._latest

    @latest.setter
    def latest(self, distribution: Optional[MapDistribution]) -> None:
        self._latest, self._undecoded = distribution, None

    def _decoded(self, run, payload) -> None:
        self._latest = MapDistribution.from_json(payload)

    def _parse(self, run, payload) -> None:
        parse = Parse.from_json(payload)
        if parse.command_id == self.command_id:
            run.parse = parse

    def _action(self, run, payload) -> None:
        action = Action.from_json(payload)
        if action.command_id == self.command_id:
            run.steps.append(Step(action=action, distribution=self.latest))
            for i, (target, pose) in enumerate(self.early):
                if target == action.target:
                    run.steps[-1].pose = pose
                    del self.early[i]
                    break

    def _status(self, run, payload) -> None:
        status = Status.from_json(payload)
        detail = status.detail or {}
        if detail.get("command_id") not in (None, self.command_id):
            return
        pose = _pose_in(detail)
        if pose is not None:
            self.reported_pose = pose
        if status.event in ("action_done", "stopped") and status.component not in PEERS_NOT_ROBOT:
            # the robot's own report is of that moment; the simulator may have moved on since
            self._done(run, detail.get("target"), pose or self.pose())
            if "distance" in detail:
                run.distance, run.distance_source = float(detail["distance"]), "robot odometer"
        elif status.event in ("arrived", "gave_up") and status.component == "policy":
            run.end_event = status.event
        elif status.event in ("answered", "unanswered") and status.component == "policy":
            run.answers.append(detail.get("option"))     # the option the answer picked; None unanswered

    def _done(self, run: Run, target: Optional[str], pose) -> None:
        """Give the robot's report to the pending action it is about, or keep it for that action."""
        for step in reversed(run.steps):
            if step.pose is None and step.action.target == target:
                step.pose = pose
                return
        self.early.append((target, pose))

    def pose(self) -> Optional[tuple]:
        """The best pose at hand: the simulator's truth, the robot's own report, the mapper's estimate."""
        if self.robot_pose is not None:
            return tuple(float(v) for v in self.robot_pose())
        if self.reported_pose is not None:
            return self.reported_pose
        if self.latest is not None:
            r = self.latest.robot
            return (r.x, r.y, r.theta)
        return None

    def pose_source(self) -> str:
        if self.robot_pose is not None:
            return "simulator"
        return "robot status" if self.reported_pose is not None else "mapper estimate"


def _pose_in(detail: dict) -> Optional[tuple]:
    """A robot pose a status carries, as `pose: [x, y, theta]` or `{x, y, theta}`."""
    pose = detail.get("pose")
    try:
        if isinstance(pose, dict):
            values = (pose["x"], pose["y"], pose.get("theta", 0.0))
        elif isinstance(pose, (list, tuple)) and len(pose) in (2, 3):
            values = tuple(pose) + (0.0,) * (3 - len(pose))
        else:
            return None
        values = tuple(float(v) for v in values)
    except (KeyError, TypeError, ValueError):
        return None
    return values if all(math.isfinite(v) for v in values) else None


# ---------------------------------------------------------------- the command

def follow_world(world, text: str, *, robot: str = keys.DEFAULT_ROBOT, seed: int = 0, model=None,
                 known_map: bool = False, language_prior: bool = True, max_steps: Optional[int] = None,
                 timeout: float = 300.0, config=None, record: Optional[str] = None,
                 mapper_config=None, answerer: Optional[Answerer] = None) -> tuple[Run, object]:
    """Run the four peers here, follow `text` through `world`; returns the run and the simulator.
    With an `answerer` the policy asks, and it answers."""
    with local_peers(world, robot, seed=seed, model=model, known_map=known_map, language_prior=language_prior,
                     max_steps=max_steps, config=config, mapper_config=mapper_config,
                     ask=answerer is not None, observers=("follow",)) as (endpoint, sim, observer):
        with recording_of_run(observer, record):
            run = follow(observer, text, max_steps=max_steps, timeout=timeout,
                         robot_pose=lambda: sim.robot.pose, answerer=answerer)
        run.distance, run.distance_source = float(sim.robot.distance), "simulator"
        return score_against(run, world), sim


def run(args) -> int:
    if (args.max_steps is not None and args.max_steps < 1) or args.timeout <= 0:
        print("langmap follow: --max-steps must be at least 1 and --timeout positive", file=sys.stderr)
        return 2
    if args.oracle and not (args.ask and args.world):
        print("langmap follow: --oracle answers the policy's questions from the world: it needs --ask and --world",
              file=sys.stderr)
        return 2
    try:
        if args.connect:
            result = _attach(args)
        elif not args.world:
            print("langmap follow: --world FILE is required (or --connect to attach to a running robot)", file=sys.stderr)
            return 2
        else:
            result = _in_process(args)
    except (FollowError, WireError, ValueError, OSError) as exc:
        print(f"langmap follow: {exc}", file=sys.stderr)
        return 1
    report(result, args)
    return 0


def _in_process(args) -> Run:
    world = detector.with_faults(load_world(args.world), detector.faults_from_args(args))
    result, sim = follow_world(world, args.text, robot=args.robot, seed=args.seed, model=args.model,
                               known_map=args.known_map, language_prior=not args.no_language_prior,
                               max_steps=args.max_steps, timeout=args.timeout, config=args.config,
                               record=args.record,
                               mapper_config={"detector": detector.characterization(world, sim_config())},
                               answerer=answerer_of(args, world))
    if args.render:
        from .picture import draw_run    # matplotlib: half a second, only for a picture

        draw_run(world, result, args.render)
    return result


def answerer_of(args, world) -> Optional[Answerer]:
    """Who answers the policy's questions: nobody without --ask, else the world (--oracle) or this terminal."""
    if not args.ask:
        return None
    return Oracle(world) if args.oracle else ask_the_terminal


def _attach(args) -> Run:
    if args.known_map or args.no_language_prior or args.model or detector.faults_from_args(args):
        raise FollowError("--known-map, --no-language-prior, --model and the detector's faults configure "
                          "the peers this process starts; with --connect, pass them to the running daemons instead")
    if args.render and not args.world:
        raise FollowError("--render with --connect needs --world FILE to draw the run on")
    world = load_world(args.world) if args.world else None
    with Peer.from_args("follow", args) as observer, \
            recording_of_run(observer, args.record):
        # a real robot's bridge may go by any name: its observations reaching the mapper show it is there
        result = follow(observer, args.text, max_steps=args.max_steps, timeout=args.timeout,
                        components=PEERS_NOT_ROBOT, answerer=answerer_of(args, world))
    if world is not None:
        from .picture import draw_run, path_by_sdc, path_length

        score_against(result, world)
        # the robot's odometer counts since it started; the places this command's actions
        # went through measure this run alone
        result.distance, result.distance_source = path_length(path_by_sdc(result, world)[0]), "place path"
        if args.render:
            draw_run(world, result, args.render)
    return result


def report(result: Run, args) -> None:
    if args.json:
        print(json.dumps(outcome(result)))
        return
    if getattr(args, "story", False):
        print("\n".join(tell(result)))
    print(summary(result))
