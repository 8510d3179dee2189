"""Training on corpora: SDC tasks, canonical verb paths, and DAgger rollouts in belief space.

Each SDC of each training direction is a task solved from its own start pose (facing where
the previous clause ended, turns in place included) with a fresh mapper that has folded the direction's annotations (§4.5.1: SDCs are solved independently
so later ones get data too; §6.2: in belief space). The expert is the demonstration
segment (`expert.Expert`). Canonical verb paths for the stop features are the mean path
features of the demonstrated segments per verb (§3.4, "Features of the stop action").
"""

from __future__ import annotations

import copy
import dataclasses
import math
import sys
from dataclasses import dataclass
from typing import Iterator, Optional, Sequence

import numpy as np

import language
from bridge.messages import SDC, PlaceNode, Places, Parse

from ..actions import PlaceGraph
from ..decision import Decision, Policy
from ..features import Featurizer, SdcStart, Similarity
from ..model import Model, word_keys
from ..runs.episode import run_episode, with_start
from ..settings import settings
from ..turning import turned
from .corpus import Corpus, CorpusError, Direction, landmark_label, sdc_segments
from .dagger import DaggerResult, Example, Outcome, action_margins, dagger, graded, make_example
from .expert import Expert
from .rollouts import Workers


@dataclass
class SdcTask:
    name: str
    world: object                  # the corpus world with the robot at this SDC's start
    parse: Parse
    index: int
    segment: list[str]
    landmark: Optional[str]
    seed: int


def world_graph(world) -> PlaceGraph:
    nodes = [PlaceNode(pid, x, y) for pid, (x, y) in world.places.nodes.items()]
    return PlaceGraph(Places(visited=nodes[0].id, nodes=nodes, edges=list(world.places.edges)))


def sdc_tasks(corpora: Sequence[Corpus], parse_fn, skipped: Optional[list[str]] = None) -> list[SdcTask]:
    """One task per SDC of every direction (parse_fn(text, id) → Parse), each starting where and
    facing how the previous clause ended (`clause_starts`). A direction whose parse has another
    number of SDCs than its demonstration has segments ("make a left at the next corridor" is
    two clauses of one segment) has its clauses aligned to the segments (`aligned`), so every
    direction trains; one that still cannot be matched is skipped (and named in `skipped`)."""
    tasks = []
    for c, corpus in enumerate(corpora):
        for d, direction in enumerate(corpus.directions):
            parse = parse_fn(direction.text, f"train-{c}-{direction.id}")
            if not parse.sdcs:
                continue
            direction = aligned(direction, parse.sdcs, corpus.world)
            try:
                segments = sdc_segments(direction, len(parse.sdcs))
            except CorpusError as exc:
                if skipped is not None:
                    skipped.append(str(exc))
                continue
            poses = clause_starts(direction, segments, parse.sdcs, corpus.world.places.nodes)
            for i, (segment, pose) in enumerate(zip(segments, poses)):
                label = landmark_label(direction, i, corpus.world, parse.sdcs[i].landmark)
                tasks.append(SdcTask(f"{corpus.path.name}:{direction.id}:{i}", with_start(corpus.world, pose),
                                     parse, i, segment, label, seed=1000 * c + 10 * d + i))
    return tasks


SHARED_AFTER_MOVE = 0.5   # a clause that turns or faces where the clause before it ended ("go to X, turn left")
SHARED_OR_MERGED = 1.5    # any other clause on the segment of another, or one clause over two segments
TURNED_AT_END = math.radians(45)


def aligned(direction: Direction, sdcs: Sequence[SDC], world) -> Direction:
    """`direction` with one segment (and landmark and heading) per SDC: the monotone alignment of
    clauses to demonstrated segments that best agrees on landmarks, on moving or turning in place,
    and on the side turned, where a clause may share a segment with the clause before it (the
    turn at the end of a move, "at the picture, turn left") or span several. A direction without
    segments, or with one per SDC, is returned as it is."""
    if direction.segments is None or len(direction.segments) == len(sdcs) or not sdcs:
        return direction
    n, m = len(sdcs), len(direction.segments)
    agree = [[_agreement(sdc, direction, g, world) for g in range(m)] for sdc in sdcs]
    best = np.full((n + 1, m + 1), -np.inf)
    step = np.zeros((n + 1, m + 1), dtype=int)   # 0: paired with a new segment, 1: shares, 2: spans
    best[0, 0] = 0.0
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            shared = SHARED_AFTER_MOVE if i > 1 and _in_place(sdcs[i - 1]) and not _in_place(sdcs[i - 2]) \
                else SHARED_OR_MERGED
            options = (best[i - 1, j - 1], best[i - 1, j] - shared if i > 1 else -np.inf,
                       best[i, j - 1] - SHARED_OR_MERGED if j > 1 else -np.inf)
            step[i, j] = int(np.argmax(options))
            best[i, j] = options[step[i, j]] + agree[i - 1][j - 1]
    on: list[list[int]] = [[] for _ in range(n)]   # the segments of each clause
    i, j = n, m
    while i > 0:
        on[i - 1].insert(0, j - 1)
        i, j = {0: (i - 1, j - 1), 1: (i - 1, j), 2: (i, j - 1)}[int(step[i, j])]
    return _with_segments(direction, sdcs, on, agree)


def _with_segments(direction: Direction, sdcs: Sequence[SDC], on: list[list[int]], agree) -> Direction:
    """The direction cut as `on` says: a segment shared by several clauses moves with the first that
    moves (those before it stay at its start, those after at its end); its landmark goes to the
    clause that names it best, its end heading to the last clause on it."""
    sharing: dict[int, list[int]] = {}
    for c, segs in enumerate(on):
        for g in segs:
            sharing.setdefault(g, []).append(c)
    ranges, landmarks, headings = [], [None] * len(sdcs), [None] * len(sdcs)
    for c, segs in enumerate(on):
        cut = []
        for g in segs:
            a, b = direction.segments[g]
            clauses = sharing[g]
            mover = next((k for k in clauses if not _in_place(sdcs[k])), clauses[0])
            cut.append((a, b) if c == mover else (a, a) if clauses.index(c) < clauses.index(mover) else (b, b))
        ranges.append((cut[0][0], cut[-1][1]))
    for g, clauses in sharing.items():
        if direction.landmarks is not None and g < len(direction.landmarks):
            landmarks[max(clauses, key=lambda k: (agree[k][g], -k))] = direction.landmarks[g]
        if direction.headings is not None and g < len(direction.headings):
            headings[clauses[-1]] = direction.headings[g]
    return dataclasses.replace(direction, segments=ranges,
                               landmarks=None if direction.landmarks is None else landmarks,
                               headings=None if direction.headings is None else headings)


def _in_place(sdc: SDC) -> bool:
    """A clause done where the robot stands: a face, or a turn with nothing to go to or count."""
    if sdc.verb == "face":
        return True
    turns = sdc.heading is not None or sdc.verb == "turn"
    return turns and sdc.landmark is None and sdc.distance is None and sdc.ordinal is None


def _agreement(sdc: SDC, direction: Direction, g: int, world) -> float:
    """How well clause `sdc` says segment `g`: +2 when it names the segment's landmark, +1 when
    both move or both stay (a turn may stay at the end of a segment that turns there), -1 when
    one moves and the other does not, +1 when it turns the way the segment ends turned."""
    a, b = direction.segments[g]
    nodes = world.places.nodes
    route = direction.path[a:b + 1]
    moves = any(nodes[p] != nodes[q] for p, q in zip(route, route[1:]))
    arrived = _last_move(route, nodes, direction.start[2] if g == 0 else _arrival(direction, g, nodes))
    ends = direction.headings[g] if direction.headings and g < len(direction.headings) else None
    turned = None if ends is None else math.remainder(ends - arrived, math.tau)
    score = 0.0
    label = landmark_label(direction, g, world, None)
    if label and sdc.landmark and _names(sdc.landmark, label):
        score += 2.0
    if _in_place(sdc) == (not moves):
        score += 1.0
    elif not (moves and _in_place(sdc) and turned is not None and abs(turned) > TURNED_AT_END):
        score -= 1.0
    side = {"left": 1.0, "right": -1.0}.get(sdc.heading or "")
    if side and turned is not None and abs(turned) > TURNED_AT_END and side * turned > 0:
        score += 1.0
    return score


def _arrival(direction: Direction, g: int, nodes: dict) -> float:
    """The heading the robot has when segment `g` starts: the previous segment's end heading, else
    the direction of the path's last move before it, else the start heading."""
    if direction.headings and g - 1 < len(direction.headings) and direction.headings[g - 1] is not None:
        return direction.headings[g - 1]
    return _last_move(direction.path[:direction.segments[g][0] + 1], nodes, direction.start[2])


def _names(phrase: str, label: str) -> bool:
    """A landmark phrase names a label when a word of one begins a word of the other ("bricked
    hallway" names the brick floor, "butterfly painting" the butterfly picture)."""
    words = phrase.lower().split()
    return any(w.startswith(v) or v.startswith(w) for w in words for v in label.lower().split() if min(len(w), len(v)) >= 3)


def clause_starts(direction: Direction, segments: Sequence[Sequence[str]], sdcs: Sequence[SDC],
                  nodes: dict) -> list[tuple[float, float, float]]:
    """The pose each clause starts from: at its segment's first place, facing the way the previous
    clause left the robot, as `langmap follow` would (`Policy.sdc_start`): the heading of that
    clause's last move, turned in place as its words say (`turning.turned`: "turn left" starts
    the next clause facing left); a clause that faces a landmark without naming a heading ("face
    the easel") ends at the demonstration's heading for it when the corpus gives one."""
    heading = direction.start[2]
    poses = []
    for i, segment in enumerate(segments):
        x, y = nodes[segment[0]]
        poses.append((x, y, heading) if i else tuple(direction.start))
        heading = _last_move(segment, nodes, heading)
        commanded = turned(heading, sdcs[i])
        if commanded is not None:
            heading = commanded
        elif direction.headings and i < len(direction.headings) and direction.headings[i] is not None:
            heading = direction.headings[i]
    return poses


def _last_move(segment: Sequence[str], nodes: dict, heading: float) -> float:
    """The heading of the segment's last move between two distinct places, else `heading`."""
    for a, b in zip(segment[-2::-1], segment[:0:-1]):
        (x0, y0), (x1, y1) = nodes[a], nodes[b]
        if (x0, y0) != (x1, y1):
            return math.atan2(y1 - y0, x1 - x0)
    return heading


def canonical_paths(tasks: Sequence[SdcTask], featurizer: Featurizer) -> dict[str, list[float]]:
    """Mean demonstrated path features per verb, and over all SDCs under "*"."""
    rows: dict[str, list[np.ndarray]] = {}
    for task in tasks:
        graph = world_graph(task.world)
        start = SdcStart(task.segment[0], task.world.robot[2])
        vec, _, _ = featurizer.path_features(graph, start, task.segment[-1])
        for key in (task.parse.sdcs[task.index].verb or "<none>", "*"):
            rows.setdefault(key, []).append(vec)
    return {k: np.mean(v, axis=0).tolist() for k, v in rows.items()}


def vocabulary(tasks: Sequence[SdcTask]) -> list[str]:
    return sorted({k for t in tasks for k in word_keys(t.parse.sdcs[t.index])})


@dataclass
class RolloutSetup:
    """What every rollout of one training run shares; each worker gets it once (`rollouts.Workers`)."""

    tasks: list[SdcTask]
    model: Model                   # layout, vocabulary, canonical paths, ablation; the weights come per item
    features: dict                 # configs/policy.yaml `features`
    known_map: bool
    language_prior: bool
    mapper_config: Optional[dict]
    cap: int                       # actions a visited state keeps for its own iteration (`dagger.make_example`)
    max_steps: int                 # decisions per SDC
    margin_radius: float = 0.0     # m; `dagger.action_margins` (0: the thesis' uniform margin)
    landmark_margin: float = 1.0   # the margin of an action that grounds another landmark

    def __getstate__(self):
        return {k: v for k, v in self.__dict__.items() if k != "_policy"}

    def policy(self) -> Policy:
        """This process's policy over a copy of the model (the learner's model stays the learner's)."""
        if "_policy" not in self.__dict__:
            self._policy = Policy(copy.deepcopy(self.model), similarity=Similarity(), config=self.features)
        return self._policy


@dataclass(frozen=True)
class RolloutItem:
    index: int                     # into RolloutSetup.tasks
    weights: np.ndarray            # the current policy's
    follow_expert: bool
    seed: tuple[int, int, int]     # (learning seed, iteration, task index): the example subsampling's


@dataclass
class TracedStep:
    decision: Decision
    expert: int
    recovery: bool
    executed: int
    margins: Optional[np.ndarray] = None   # l_xa of every candidate (`dagger.action_margins`)


@dataclass
class Trace:
    """A rollout's decisions, enough to replay it without re-running the episode (`replay`)."""

    steps: list[TracedStep]
    reached: bool

    def nbytes(self) -> int:
        """The feature matrices it holds: with a known map a decision has ~23,000 candidates (91 MB)."""
        return sum(s.decision.features.nbytes for s in self.steps)


def run_rollout(setup: RolloutSetup, item: RolloutItem) -> tuple[Outcome, Trace]:
    """One training SDC through `run_episode` (the mapper, language and simulator `follow` runs),
    each state labelled with the expert's action (§4.4); the expert's action is executed when
    `follow_expert`, the policy's otherwise."""
    policy = setup.policy()
    policy.model.weights[...] = item.weights
    task = setup.tasks[item.index]
    rng = np.random.default_rng(item.seed)
    expert = Expert(task.segment, task.landmark, positions=task.world.places.nodes,
                    phrase=task.parse.sdcs[task.index].landmark)
    examples: list[Example] = []
    steps: list[TracedStep] = []

    def observe(decision, distribution, k, robot):
        robot_place = distribution.places.visited
        expert.visit(robot.place)
        known = {c.target for c in decision.candidates if c.target} | {robot_place}
        index = expert.choose(decision.candidates, robot_place, known)
        recovery = not expert.on_path(robot.place)
        margins = None                  # the uniform margin, without building it over every candidate
        if graded(setup.margin_radius, setup.landmark_margin):
            positions = {n.id: (n.x, n.y) for n in distribution.places.nodes}
            margins = action_margins(decision.candidates, index, robot_place, positions, setup.margin_radius,
                                     setup.landmark_margin)
        examples.append(make_example(decision, index, rng, setup.cap, recovery, margins))
        executed = index if item.follow_expert else decision.chosen
        steps.append(TracedStep(decision, index, recovery, executed, margins))
        return index if item.follow_expert else None

    run_episode(task.world, task.parse.text, policy, setup.mapper_config, seed=task.seed,
                known_map=setup.known_map, language_prior=setup.language_prior, max_steps=setup.max_steps,
                parse=task.parse, sdc_range=(task.index, task.index + 1), observer=observe)
    trace = Trace(steps, _reached(steps))
    return Outcome(examples, sum(int(s.expert != s.decision.chosen) for s in steps), trace.reached), trace


def _reached(steps: Sequence[TracedStep]) -> bool:
    """The rollout stopped where the expert stops."""
    last = steps[-1] if steps else None
    return bool(last and last.decision.candidates[last.executed].kind == "stop"
                and last.decision.candidates[last.expert].kind == "stop")


def replay(trace: Trace, task: SdcTask, model: Model, follow_expert: bool, rng: np.random.Generator,
           cap: int) -> Optional[Outcome]:
    """The rollout's outcome without running it, when the current policy executes the same action at
    every traced state: the episode is seeded and its states depend only on the actions executed, so
    a run would see the same states. None as soon as an action would differ (then run it)."""
    blocks = model.active_blocks(task.parse.sdcs[task.index])
    examples, wrong = [], 0
    for step in trace.steps:
        costs = model.costs(step.decision.features, blocks)
        chosen = int(np.argmin(costs))
        if (step.expert if follow_expert else chosen) != step.executed:
            return None
        decision = dataclasses.replace(step.decision, blocks=blocks, costs=costs, chosen=chosen)
        examples.append(make_example(decision, step.expert, rng, cap, step.recovery, step.margins))
        wrong += int(step.expert != chosen)
    return Outcome(examples, wrong, trace.reached)


class Rollouts:
    """`dagger`'s collect: every training SDC with the current weights, spread over `backend`'s
    workers; an SDC whose last rollout the policy would repeat action for action is replayed here.
    A trace larger than `trace_budget` bytes is not kept (that SDC is run again): replaying gives
    what running gives, and 59 known-map traces would not fit in memory."""

    def __init__(self, setup: RolloutSetup, backend, seed: int, trace_budget: int = 32 << 20):
        self.setup, self.backend, self.seed, self.trace_budget = setup, backend, int(seed), int(trace_budget)
        self.traces: dict[int, Trace] = {}
        self.ran = self.replayed = 0

    def __call__(self, model: Model, iteration: int, follow_expert: bool) -> Iterator[Outcome]:
        replayed: dict[int, Outcome] = {}
        live = []
        for i, task in enumerate(self.setup.tasks):
            seed = (self.seed, iteration, i)
            trace = self.traces.get(i)
            outcome = replay(trace, task, model, follow_expert, np.random.default_rng(seed), self.setup.cap) if trace else None
            if outcome is not None:
                replayed[i] = outcome
            else:
                live.append(RolloutItem(i, model.weights.copy(), follow_expert, seed))
        self.ran += len(live)
        self.replayed += len(replayed)
        results = self.backend.map(run_rollout, live)
        for i in range(len(self.setup.tasks)):
            if i in replayed:
                yield replayed[i]
            else:
                outcome, trace = next(results)
                if trace.nbytes() <= self.trace_budget:
                    self.traces[i] = trace
                else:
                    self.traces.pop(i, None)
                yield outcome


def train(corpora: Sequence[Corpus], iterations: Optional[int] = None, supervised: bool = False,
          known_map: bool = False, language_prior: bool = True, ablate: Sequence[str] = (),
          similarity: Optional[Similarity] = None, mapper_config=None, progress=None,
          provenance: Optional[dict] = None, workers: Workers = Workers()) -> DaggerResult:
    """Learn a model from demonstration corpora with DAgger (or supervised) in belief space,
    the rollouts spread over `workers`; the model is the same for any number of them."""

    cfg = settings("learning")
    similarity = similarity or Similarity()
    skipped: list[str] = []
    tasks = sdc_tasks(corpora, language.read, skipped)
    if skipped:
        print(f"skipped {len(skipped)} direction(s) whose parse does not match their segments, e.g. {skipped[0]}",
              file=sys.stderr)
    if not tasks:
        raise ValueError("the corpora hold no direction with a parsable SDC to train on")
    features_cfg = settings("features")
    canonical = canonical_paths(tasks, Featurizer(similarity, features_cfg))
    model = Model(similarity.names, vocabulary(tasks), int(features_cfg["moments"]), canonical=canonical,
                  provenance=dict(provenance or {}, tasks=len(tasks), skipped_directions=len(skipped)),
                  ablate=ablate)
    if mapper_config is None:
        mapper_config = {"particles": int(cfg["rollout_particles"])}
    setup = RolloutSetup(tasks, model, features_cfg, known_map, language_prior, mapper_config,
                         int(cfg["max_actions_per_state"]), int(settings("episode")["training_max_steps"]),
                         float(cfg["margin_radius"]), float(cfg["landmark_margin"]))
    n = int(iterations or cfg["iterations"])
    with workers.open(setup) as backend:
        rollouts = Rollouts(setup, backend, int(cfg["seed"]))
        if progress:
            progress.add(n * len(tasks))
        result = dagger(rollouts, model, n, cfg["gamma"], cfg["regularization"], int(cfg["passes"]),
                        int(cfg["seed"]), supervised, progress, int(cfg["max_actions_per_example"]))
    result.rollouts, result.replayed = rollouts.ran + rollouts.replayed, rollouts.replayed
    return result
