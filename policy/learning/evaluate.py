"""`langmap eval`: follow every direction of any corpus from its start and score it (§4.5.1).

Success is `policy.runs.record.reached`, as for `langmap follow` and the benches: stopping (on
the last SDC) within a radius of the direction's goal (default 1.5 m, thesis §7.3), or
anywhere inside it when the direction's last landmark is a region ("walk into the kitchen").
Also reported: whether it stopped at the demonstration's last place, the mean ending error,
and the ratio of distance traveled to the demonstration's length. `--random` scores the
thesis' random-destination baseline in expectation over the world's places, by the same rule.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import asdict, dataclass
from typing import Optional, Sequence

import numpy as np

from bridge.sim.world import Goal

from ..decision import Policy
from ..geometry import wrap
from ..model import ModelError
from ..runs.episode import run_episode, with_start
from ..runs.record import SUCCESS_RADIUS_M, Run, at_goal, goal_error, reached, score_against
from . import rollouts
from .corpus import Corpus, CorpusError, Direction, load_corpus
from .progress import Progress, quiet_argument, wanted
from .rollouts import Workers


@dataclass
class DirectionResult:
    corpus: str
    id: str
    text: str
    success: float                  # 1/0 for a run; the expected share for the random baseline
    at_last_place: bool
    error: float
    distance: float
    demo_length: float
    decisions: int
    end_event: str
    near_last_place: bool = False            # stopped at the path's last place or a place next to it
    heading_error: Optional[float] = None    # |end heading − goal heading| (rad), when the goal names one


def demo_length(world, path: Sequence[str]) -> float:
    pts = np.array([world.places.nodes[p] for p in path], float)
    return float(np.hypot(*np.diff(pts, axis=0).T).sum()) if len(pts) > 1 else 0.0


def direction_goal(world, direction: Direction) -> Goal:
    """The direction's goal point, and its region when its last landmark is one ("walk into the kitchen")."""
    last = direction.landmarks[-1] if direction.landmarks else None
    region = last if any(r.id == last for r in world.regions) else None
    return Goal(direction.goal[0], direction.goal[1], region=region)


def score_direction(run: Run, corpus: Corpus, direction: Direction,
                    radius: float = SUCCESS_RADIUS_M) -> DirectionResult:
    """Score a run of `direction` (followed from its start) against its goal (`record.reached`)."""
    world = corpus.world
    score_against(run, with_start(world, direction.start), direction_goal(world, direction), radius)
    end_place = world.places.nearest(run.end_pose[0], run.end_pose[1])
    last = direction.path[-1]
    arrived = run.end_event == "arrived"
    heading_error = (None if direction.goal_heading is None
                     else abs(float(wrap(run.end_pose[2] - direction.goal_heading))))
    return DirectionResult(corpus.path.name, direction.id, direction.text, float(bool(reached(run))),
                           arrived and end_place == last, float(goal_error(run)),
                           float(run.distance), demo_length(world, direction.path), run.decisions, run.end_event,
                           arrived and (end_place == last or end_place in world.places.neighbors[last]), heading_error)


def random_destination(corpus: Corpus, radius: float) -> list[DirectionResult]:
    """Thesis Table 4.1's random baseline: a uniformly random place, in expectation."""
    out = []
    world = corpus.world
    pts = np.array(list(world.places.nodes.values()), float)
    for d in corpus.directions:
        unrun = score_against(Run(d.text, d.id), world, direction_goal(world, d), radius)  # its goal, to ask at_goal
        errors = np.hypot(pts[:, 0] - d.goal[0], pts[:, 1] - d.goal[1])
        out.append(DirectionResult(corpus.path.name, d.id, d.text, float(np.mean([at_goal(unrun, x, y) for x, y in pts])),
                                   False, float(errors.mean()), float("nan"), demo_length(world, d.path),
                                   0, "random"))
    return out


@dataclass
class EvalSetup:
    """What every episode of one evaluation shares; each worker gets it once (`rollouts.Workers`)."""

    corpora: list[Corpus]
    model: object                   # a Policy, a Model, a model file, or None for the shipped default
    radius: float
    known_map: bool
    language_prior: bool
    seed: int
    max_steps: Optional[int]
    mapper_config: Optional[dict] = None   # the mapper's own defaults when None

    def __getstate__(self):
        state = {k: v for k, v in self.__dict__.items() if k != "_policy"}
        if isinstance(self.model, Policy):           # a worker builds its own policy around the model
            state["model"] = self.model.model
        return state

    def policy(self) -> Policy:
        if "_policy" not in self.__dict__:
            self._policy = self.model if isinstance(self.model, Policy) else Policy(self.model)
        return self._policy


def follow_direction(setup: EvalSetup, item: tuple[int, int]) -> DirectionResult:
    """Direction `item` = (corpus, direction) followed from its start and scored."""
    corpus = setup.corpora[item[0]]
    d = corpus.directions[item[1]]
    run = run_episode(with_start(corpus.world, d.start), d.text, setup.policy(), setup.mapper_config, seed=setup.seed,
                      known_map=setup.known_map, language_prior=setup.language_prior, max_steps=setup.max_steps)
    return score_direction(run, corpus, d, setup.radius)


def evaluate(corpora: Sequence[Corpus], model=None, radius: float = SUCCESS_RADIUS_M, known_map: bool = False,
             language_prior: bool = True, seed: int = 0, max_steps: Optional[int] = None,
             progress=None, workers: Workers = Workers(), mapper_config: Optional[dict] = None) -> list[DirectionResult]:
    """Every direction followed with `model` (a Policy, a Model, a file or None), spread over `workers`;
    the results are in corpus order and the same for any number of workers."""
    setup = EvalSetup(list(corpora), model, radius, known_map, language_prior, seed, max_steps, mapper_config)
    setup.policy()                    # a bad model file fails here, before any worker starts
    items = [(c, d) for c, corpus in enumerate(setup.corpora) for d in range(len(corpus.directions))]
    if progress:
        progress.add(len(items))
    results = []
    with workers.open(setup) as backend:
        for result in backend.map(follow_direction, items):
            results.append(result)
            if progress:
                progress.step(result.success)
    return results


def summary(results: Sequence[DirectionResult]) -> dict:
    n = len(results)
    ratios = [r.distance / r.demo_length for r in results if r.demo_length > 0 and math.isfinite(r.distance)]
    return {"directions": n,
            "success_rate": sum(r.success for r in results) / n if n else 0.0,
            "at_last_place_rate": sum(r.at_last_place for r in results) / n if n else 0.0,
            "mean_error_m": float(np.mean([r.error for r in results])) if n else float("nan"),
            "path_length_ratio": float(np.mean(ratios)) if ratios else float("nan")}


def _ok(success: float) -> str:
    return "yes" if success == 1 else "no" if success == 0 else f"{success:.0%}"


def configure(parser, command: str) -> None:
    parser.add_argument("--corpus", nargs="+", required=True, metavar="FILE", help="corpus files (docs/contracts.md, world and corpus files)")
    parser.add_argument("--model", default=None, help="policy model (default: the shipped default model)")
    parser.add_argument("--radius", type=float, default=SUCCESS_RADIUS_M,
                        help="success radius around the goal, m (default %(default)s)")
    parser.add_argument("--known-map", action="store_true", help="baseline: the simulator reveals everything")
    parser.add_argument("--no-language-prior", action="store_true", help="baseline: the mapper ignores annotations")
    parser.add_argument("--random", action="store_true", help="baseline: a random destination (in expectation)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--max-steps", type=int, default=None)
    parser.add_argument("--json", action="store_true", help="print per-direction results and the summary as JSON")
    rollouts.add_arguments(parser)
    quiet_argument(parser)


def run(args) -> int:
    if not args.radius > 0:
        print(f"langmap eval: --radius must be a positive number of metres, got {args.radius:g}", file=sys.stderr)
        return 2
    try:
        corpora = [load_corpus(p) for p in args.corpus]
    except CorpusError as exc:
        print(f"langmap eval: {exc}", file=sys.stderr)
        return 2
    if args.random:
        results = [r for c in corpora for r in random_destination(c, args.radius)]
    else:
        try:
            with Progress("eval", wanted(args.quiet, args.json)) as progress:
                results = evaluate(corpora, args.model, args.radius, args.known_map, not args.no_language_prior,
                                   args.seed, args.max_steps, progress, rollouts.from_args(args))
        except (ModelError, rollouts.BackendError) as exc:
            print(f"langmap eval: {exc}", file=sys.stderr)
            return 2
    stats = summary(results)
    if args.json:
        print(json.dumps({"summary": stats, "directions": [asdict(r) for r in results]}, indent=1))
        return 0
    print(f"{'direction':<44} {'ok':>3} {'error m':>8} {'dist m':>7} {'demo m':>7} {'steps':>5}  end")
    for r in results:
        print(f"{(r.corpus + ':' + r.id)[:44]:<44} {_ok(r.success):>3} {r.error:8.2f} "
              f"{r.distance:7.2f} {r.demo_length:7.2f} {r.decisions:5d}  {r.end_event}")
    print(f"\nsuccess (within {args.radius:g} m or in a goal region): {stats['success_rate']:.0%} of "
          f"{stats['directions']}   at the path's last place: {stats['at_last_place_rate']:.0%}   mean ending error: "
          f"{stats['mean_error_m']:.2f} m   path-length ratio: {stats['path_length_ratio']:.2f}")
    return 0
