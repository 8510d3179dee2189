"""One direction followed in-process, no Zenoh (thesis Algorithm 1 over the real cores).

The same loop as the wire's (docs/contracts.md, "The follow loop"): the language package
reads the direction, the simulated robot senses, the mapper folds observations and the
direction's annotations into its distribution, the policy decides on that distribution;
a stop ends the SDC, a stop on the last one ends the run. As on the policy peer, a clause
that says how to go (a mode or path constraints) is decided by the cost-map planner
(policy/costmaps/clauses.py) and every other clause by the place-graph policy. Training,
evaluation and the benches call this so that they all exercise what `langmap follow` runs,
and get the same `Run` record as `follow`, scored by the same `record.score_against` /
`record.reached`.
"""

from __future__ import annotations

import dataclasses
import itertools
import time
from typing import Callable, Optional

import language
from bridge.messages import Action, Answer, MapDistribution, Parse, Question
from bridge.schema import WireError
from bridge.sim.robot import SimRobot
from language.utterance import Running, read_utterance
from mapper import Mapper

from .. import utterances
from ..across import Across
from ..costmaps.clauses import ConstrainedClauses
from ..decision import Decision, Policy
from ..questions import Dialogue
from ..settings import settings
from .record import Run, Step

Pose = tuple[float, float, float]
# observer(decision, distribution, sdc_index, robot) → index of the candidate to execute instead, or None
Observer = Callable[[Decision, MapDistribution, int, object], Optional[int]]
# oracle(question) → the answer's text, or None when nobody answers
Oracle = Callable[[Question], Optional[str]]
# speaker(action, robot) → what a person watching says before the action runs, or None
Speaker = Callable[[Action, object], Optional[str]]
_RUNS = itertools.count()


def with_start(world, pose: Pose):
    """The same world with the robot starting at `pose` (training starts each SDC at its own start)."""
    return dataclasses.replace(world, robot=tuple(float(v) for v in pose))


def run_episode(world, text: str, policy: Policy, mapper_config=None, seed: int = 0, known_map: bool = False,
                language_prior: bool = True, max_steps: Optional[int] = None, *, noise: bool = True,
                parse: Optional[Parse] = None, sdc_range: Optional[tuple[int, int]] = None,
                observer: Optional[Observer] = None, clauses: Optional[ConstrainedClauses] = None,
                dialogue: Optional[Dialogue] = None, oracle: Optional[Oracle] = None,
                speaker: Optional[Speaker] = None, across: Optional[Across] = None) -> Run:
    """Follow `text` through `world` from its start pose; see the module docstring.

    `parse` skips the language step (training reuses one parse per direction); `sdc_range`
    follows only SDCs [first, last) (training solves SDCs from their own starts, §4.5.1);
    `observer` sees every decision of the place-graph policy and may substitute the action
    executed (DAgger's expert); `clauses` decides the clauses it handles (default: those with a
    mode or constraints, on the shipped cost-map model) and keeps their planning state for the
    caller to read. A clause the cost-map planner finds nothing left to look for gives the run up.
    With a `dialogue` the policy may ask before a decision (policy/questions.py); `oracle` answers
    at once in place of the wire's wait, or nobody does when it is None or returns None.
    `speaker` hears of every action before it runs and may say something that adds to the
    command (language/utterance.py): folded into the same distribution, then decided again.
    `across` may reopen an earlier clause when a later one cannot be grounded from its stop
    (policy/across.py; default: per configs/policy.yaml, except in a run an `observer` steers or
    that follows an `sdc_range`, whose clauses are each the expert's).
    The run is unscored: `record.score_against` relates it to the goal its caller means.
    Steps keep their distribution at the first, each stop and the last decision.
    """

    command_id = parse.command_id if parse else f"episode-{seed}-{next(_RUNS)}"
    parse = parse or language.read(text, command_id)
    max_steps = int(max_steps or settings("episode")["max_steps"])
    first, last = sdc_range or (0, len(parse.sdcs))
    policy.reset()
    clauses = clauses if clauses is not None else ConstrainedClauses()
    clauses.reset()
    if dialogue is not None:
        dialogue.reset(command_id)
    if across is None and observer is None and sdc_range is None:
        across = Across()
    if across is not None:
        across.reset(command_id)
    mapper = Mapper(mapper_config, seed=seed)
    mapper.config["language_prior"] = bool(language_prior)   # without it annotations only set command_id
    robot = SimRobot(world, seed=seed, noise=noise, known_map=known_map)
    run = Run(text=text, command_id=command_id, parse=parse, start_pose=tuple(robot.pose), end_event="gave_up")
    started = time.monotonic()

    def fold(fold_input, message, what):
        """The mapper refuses bad input and keeps its state (contracts.md); so does the loop."""
        try:
            fold_input(message)
        except WireError as exc:
            run.rejected.append(f"{what}: {exc}")

    fold(mapper.fold_observation, robot.initial_observation(), "observation 0")
    fold(mapper.fold_annotations, parse.annotations, "annotations")

    steps = run.steps
    k = first
    distribution = mapper.distribution()
    while k < last and len(steps) < max_steps:
        if distribution.places.visited is None:
            run.rejected.append("the mapper has no current place to decide from")
            break
        if across is not None:
            reopened = across.consider(parse, k, distribution)
            if reopened is not None:
                run.reopened.append(reopened)
                policy.reopen(command_id, reopened.sdc_index)
                k = reopened.sdc_index
            distribution = across.view(distribution, k)
        if dialogue is not None:
            distribution = consult(dialogue, parse, k, distribution, oracle, run)
        if clauses.handles(parse.sdcs[k]):
            try:
                action, _ = clauses.decide(distribution.command_id, k, parse.sdcs[k], distribution)
            except ValueError as exc:
                run.rejected.append(f"SDC {k}: {exc}")
                break
        else:
            decision = policy.evaluate(parse.sdcs, k, distribution)
            if observer is not None:
                override = observer(decision, distribution, k, robot)
                if override is not None:
                    decision.chosen = override
            action = decision.action(distribution.command_id, k)
        said = speaker(action, robot) if speaker is not None else None
        if said is not None:
            heard = _hear(said, parse, run, action, distribution, mapper)
            if heard is not None:
                parse = dataclasses.replace(parse, sdcs=utterances.amended(parse.sdcs, k, heard))
                if heard.control == "stop":
                    break
                distribution = mapper.distribution()
                back = (utterances.back(command_id, k, distribution, policy.history.places)
                        if heard.control == "back" else None)
                if back is None:
                    continue                    # the same command, history kept, on the changed belief
                action = back
        keep = not steps or action.kind == "stop"
        steps.append(Step(action, distribution if keep else None, tuple(robot.pose)))
        if action.kind == "stop":
            if across is not None and k + 1 < last:
                across.stopped(k, distribution)
            k += 1
            if action.final_heading is None:
                continue                        # a stop that turns in place still reports what it sees
        for observation in robot.execute(action):
            fold(mapper.fold_observation, observation, f"observation {observation.seq}")
        distribution = mapper.distribution()
        steps[-1].pose = tuple(robot.pose)
    if k >= last and last > first:
        run.end_event = "arrived"
    if steps and steps[-1].distribution is None:
        steps[-1].distribution = distribution
    run.final_distribution = distribution
    run.end_pose, run.distance = tuple(robot.pose), float(robot.distance)
    run.wall_time = time.monotonic() - started
    return run


def consult(dialogue: Dialogue, parse: Parse, k: int, distribution: MapDistribution, oracle: Optional[Oracle],
            run: Run) -> MapDistribution:
    """Ask if the dialogue would, take the oracle's answer (or none), and return the distribution
    the policy decides clause `k` on: the in-process twin of the policy peer's question and wait."""
    question = dialogue.consider(parse, k, distribution)
    if question is not None:
        run.questions.append(question)
        reply = oracle(question) if oracle is not None else None
        picked = None
        if reply is not None:
            try:
                picked = dialogue.answer(Answer(question.question_id, reply, parse.command_id)).label
            except WireError as exc:
                run.rejected.append(f"answer to {question.question_id}: {exc}")
        if picked is None:
            dialogue.expire()
        run.answers.append(picked)
    return dialogue.view(distribution, k)


def _hear(text: str, parse: Parse, run: Run, action: Action, distribution: MapDistribution,
          mapper: Mapper) -> Optional[Parse]:
    """An utterance said during the run, read against what the robot does and folded into the
    mapper, as the language peer and the mapper do on the wire; None (kept in `run.rejected`) if refused."""
    running = Running(parse, len(run.utterances), action.sdc_index, action.landmark,
                      action.target or distribution.places.visited)
    try:
        heard = read_utterance(text, running)
        mapper.fold_annotations(heard.annotations)
    except ValueError as exc:       # WireError included: refused, named, nothing changed
        run.rejected.append(f"utterance {text!r}: {exc}")
        return None
    run.utterances.append(text)
    return heard
