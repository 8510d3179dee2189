"""Training on corpora: SDC tasks, canonical verb paths, and DAgger rollouts in belief space.

Each SDC of each training direction is a task solved from its own start pose with a fresh
mapper that has folded the direction's annotations (§4.5.1: SDCs are solved independently
so later ones get data too; §6.2: in belief space). The expert is the demonstration
segment (`expert.Expert`). Canonical verb paths for the stop features are the mean path
features of the demonstrated segments per verb (§3.4, "Features of the stop action").
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

import language
from bridge.messages import PlaceNode, Places, Parse

from ..actions import PlaceGraph
from ..decision import Policy
from ..features import Featurizer, SdcStart, Similarity
from ..model import Model, word_keys
from ..runs.episode import run_episode, with_start
from ..settings import settings
from .corpus import Corpus, CorpusError, landmark_label, sdc_segments
from .dagger import DaggerResult, Example, dagger, make_example
from .expert import Expert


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
    """One task per SDC of every direction (parse_fn(text, id) → Parse). A direction whose parse
    has a different number of SDCs than its demonstration has segments is skipped (and named
    in `skipped`): its segments cannot be matched to the clauses."""
    tasks = []
    for c, corpus in enumerate(corpora):
        nodes = corpus.world.places.nodes
        for d, direction in enumerate(corpus.directions):
            parse = parse_fn(direction.text, f"train-{c}-{direction.id}")
            try:
                segments = sdc_segments(direction, len(parse.sdcs))
            except CorpusError as exc:
                if skipped is not None:
                    skipped.append(str(exc))
                continue
            if not parse.sdcs:
                continue
            for i, segment in enumerate(segments):
                if i == 0:
                    pose = direction.start
                else:
                    (x0, y0), (x1, y1) = nodes[direction.path[direction.path.index(segment[0]) - 1]], nodes[segment[0]]
                    heading = math.atan2(y1 - y0, x1 - x0) if (x1, y1) != (x0, y0) else direction.start[2]
                    pose = (x1, y1, heading)
                label = landmark_label(direction, i, corpus.world, parse.sdcs[i].landmark)
                tasks.append(SdcTask(f"{corpus.path.name}:{direction.id}:{i}", with_start(corpus.world, pose),
                                     parse, i, segment, label, seed=1000 * c + 10 * d + i))
    return tasks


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


class Rollouts:
    """`dagger`'s rollout: run one task with the current policy, label states with the expert."""

    def __init__(self, policy: Policy, known_map: bool = False, language_prior: bool = True,
                 mapper_config=None, config: Optional[dict] = None):
        self.policy = policy
        self.known_map = known_map
        self.language_prior = language_prior
        self.mapper_config = mapper_config
        self.config = config or settings("learning")
        self.max_steps = int(settings("episode")["training_max_steps"])
        self.rng = np.random.default_rng(self.config["seed"])

    def __call__(self, task: SdcTask, model: Model, follow_expert: bool) -> tuple[list[Example], int]:
        expert = Expert(task.segment, task.landmark, positions=task.world.places.nodes)
        examples: list[Example] = []
        wrong = [0]

        def observe(decision, distribution, k, robot):
            robot_place = distribution.places.visited
            expert.visit(robot.place)
            known = {c.target for c in decision.candidates if c.target} | {robot_place}
            index = expert.choose(decision.candidates, robot_place, known)
            examples.append(make_example(decision, index, self.rng, int(self.config["max_actions_per_example"]),
                                         recovery=not expert.on_path(robot.place)))
            wrong[0] += int(index != decision.chosen)
            return index if follow_expert else None

        run_episode(task.world, task.parse.text, self.policy, self.mapper_config, seed=task.seed,
                    known_map=self.known_map, language_prior=self.language_prior, max_steps=self.max_steps,
                    parse=task.parse, sdc_range=(task.index, task.index + 1), observer=observe)
        return examples, wrong[0]


def train(corpora: Sequence[Corpus], iterations: Optional[int] = None, supervised: bool = False,
          known_map: bool = False, language_prior: bool = True, ablate: Sequence[str] = (),
          similarity: Optional[Similarity] = None, mapper_config=None, progress=None,
          provenance: Optional[dict] = None) -> DaggerResult:
    """Learn a model from demonstration corpora with DAgger (or supervised) in belief space."""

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
                  provenance=dict(provenance or {}, tasks=len(tasks)), ablate=ablate)
    policy = Policy(model, similarity=similarity, config=features_cfg)
    rollout = Rollouts(policy, known_map, language_prior, mapper_config, cfg)
    return dagger(tasks, model, rollout, int(iterations or cfg["iterations"]), cfg["gamma"], cfg["regularization"],
                  int(cfg["passes"]), int(cfg["seed"]), supervised, progress)
