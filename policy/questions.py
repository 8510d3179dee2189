"""Asking instead of moving when the words do not decide what a clause's landmark is (thesis §9.3).

The belief over what grounds a clause's landmark is read from the distribution alone, particle by
particle: a particle that still holds a hypothesized node of the landmark's label (the mapper's
reading of the words, not yet seen) puts its mass on "one not seen yet"; otherwise its mass is
shared among its observed nodes of that label, those the map relates to the clause's nav landmark
when it names one (the particle's edges: then the words decide, and the policy does not ask while
the heaviest alternative's mass is mostly so related, nor offers one not seen yet: the relation
already tells where that one would be). Observed nodes of different particles within
`same_object_m` are one object. When no alternative holds most of the mass and the expected travel
saved by knowing the answer beats `price_m`, `Dialogue.consider` opens a question whose options
are described from the map (the nearest distinctive landmark, else the side of the robot they are
on). An answer is grounded against the options by the words it shares with them, and from then on
the policy decides on a view of the distribution without the options the answer ruled out: the
same code in process (policy/runs/episode.py) and on the wire (policy/peer.py).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Callable, Optional

import numpy as np

from bridge.messages import SDC, Answer, MapDistribution, MapNode, Parse, Question, QuestionOption
from bridge.schema import WireError
from language import relatedness

from .settings import settings
from .words import content_words, root_forms

UNSEEN_LABEL = "another one"


@dataclass
class Alternative:
    """One thing the clause's landmark may be: an observed object (`at`, map frame) or one not
    seen yet (`at` None), with its share of the particle mass and the nodes that stand for it."""

    mass: float
    at: Optional[np.ndarray]
    node_ids: set = field(default_factory=set)
    related: float = 0.0     # of the mass, from particles relating it to the clause's nav landmark as it says
    hypotheses: list = field(default_factory=list)   # (weight, mean) of unseen hypotheses

    def where(self) -> Optional[np.ndarray]:
        """Where going to it leads: the object, or the weighted mean of its hypotheses."""
        if self.at is not None or not self.hypotheses:
            return self.at
        weights = np.array([w for w, _ in self.hypotheses])
        return np.average(np.array([m for _, m in self.hypotheses]), axis=0, weights=weights + 1e-12)


def grounding_belief(distribution: MapDistribution, sdc: SDC, matches: Callable[[str], bool],
                     same_object_m: float) -> list[Alternative]:
    """The alternatives for `sdc.landmark` with their mass (see the module docstring), heaviest first."""
    objects: list[Alternative] = []
    unseen = Alternative(0.0, None)

    def object_at(node: MapNode) -> Alternative:
        mean = np.asarray(node.mean, dtype=float)
        for alt in objects:
            if float(np.hypot(*(alt.at - mean))) <= same_object_m:
                alt.node_ids.add(node.id)
                return alt
        objects.append(Alternative(0.0, mean, {node.id}))
        return objects[-1]

    for particle in distribution.particles:
        nodes = [n for n in particle.nodes if n.kind == "object" and matches(n.label)]
        guessed = [n for n in nodes if n.status == "hypothesized"]
        seen = [object_at(n) for n in nodes if n.status == "observed"]
        if guessed or not seen:
            unseen.mass += particle.weight
            unseen.node_ids.update(n.id for n in guessed)
            unseen.hypotheses += [(particle.weight / len(guessed), np.asarray(n.mean, float)) for n in guessed]
            continue
        related = {f for f, _, r in particle.edges if r == sdc.nav_relation} if sdc.nav_relation else set()
        ids = [n.id for n in nodes if n.status == "observed"]
        chosen = [alt for alt, i in zip(seen, ids) if i in related]
        for alt in chosen or seen:
            alt.mass += particle.weight / len(chosen or seen)
            alt.related += particle.weight / len(chosen) if chosen else 0.0
    alternatives = objects + ([unseen] if unseen.mass > 0 else [])
    return sorted(alternatives, key=lambda a: -a.mass)


def travel_saved(alternatives: list[Alternative], robot: np.ndarray) -> float:
    """Expected metres saved by knowing which alternative is meant: without the answer the robot
    goes to the heaviest one and, when it is not the one, on from there to the one meant; with
    it, straight to the one meant. Alternatives with nowhere to go count as that guess."""
    places = [a.where() for a in alternatives]
    guess = places[0]
    if guess is None:
        return 0.0
    without = with_answer = 0.0
    for alt, at in zip(alternatives, places):
        at = guess if at is None else at
        without += alt.mass * (float(np.hypot(*(guess - robot))) + float(np.hypot(*(at - guess))))
        with_answer += alt.mass * float(np.hypot(*(at - robot)))
    return without - with_answer


# ---------------------------------------------------------------- describing the options

def side_of(at: np.ndarray, robot: np.ndarray, heading: float) -> str:
    """Where `at` is as the robot sees it: ahead, behind, on the left or right."""
    bearing = math.atan2(at[1] - robot[1], at[0] - robot[0]) - heading
    bearing = math.atan2(math.sin(bearing), math.cos(bearing))
    if abs(bearing) <= math.pi / 6:
        return "ahead of you"
    if abs(bearing) >= 5 * math.pi / 6:
        return "behind you"
    return "on your left" if bearing > 0 else "on your right"


def landmarks(distribution: MapDistribution, matches: Callable[[str], bool]) -> list[tuple[str, np.ndarray]]:
    """The observed objects of other labels in the heaviest particle: what an option is described by."""
    heaviest = max(distribution.particles, key=lambda p: p.weight)
    return [(n.label, np.asarray(n.mean, float)) for n in heaviest.nodes
            if n.kind == "object" and n.status == "observed" and not matches(n.label)]


def describe(alternatives: list[Alternative], label: str, distribution: MapDistribution,
             matches: Callable[[str], bool], near_m: float) -> list[tuple[str, str]]:
    """(label, description) per alternative, each telling it from the others: the nearest other
    landmark within `near_m` when that differs between the options, else the robot's side, else
    both and the distance; "another one, not seen yet" for the unseen one."""
    robot = np.array([distribution.robot.x, distribution.robot.y])
    heading = float(distribution.robot.theta)
    marks = landmarks(distribution, matches)
    phrases = []
    for alt in alternatives:
        if alt.at is None:
            phrases.append([UNSEEN_LABEL])
            continue
        near = min(marks, key=lambda m: float(np.hypot(*(m[1] - alt.at))), default=None)
        by = f"near the {near[0]}" if near and float(np.hypot(*(near[1] - alt.at))) <= near_m else None
        side = side_of(alt.at, robot, heading)
        far = f"{float(np.hypot(*(alt.at - robot))):.0f} m away"
        phrases.append([p for p in (by, side, f"{by or side}, {far}") if p])
    chosen = []
    for i, options in enumerate(phrases):
        others = [p for j, other in enumerate(phrases) if j != i for p in other[:1]]
        chosen.append(next((p for p in options if p not in others and p not in chosen), options[-1]))
    return [(UNSEEN_LABEL, f"another {label}, a different one not seen yet") if p == UNSEEN_LABEL
            else (p, f"the {label} {p}") for p in chosen]


def question_text(label: str, descriptions: list[str]) -> str:
    head = ", ".join(descriptions[:-1])
    return f"Which {label}: {head}{',' if len(descriptions) > 2 else ''} or {descriptions[-1]}?"


# ---------------------------------------------------------------- answers

FILLER = frozenset("one ones it s that this please yes".split())   # words an answer wraps its choice in


def answer_scores(text: str, options: list[QuestionOption], strong: float = 0.85) -> list[float]:
    """How well an answer's words pick each option: of the telling words (not filler, not in every
    option) of the answer and of the option's label and description, the share of the fewer that
    the other holds (an overlap coefficient); two words meet when their root forms do or their
    similarity (language.relatedness) is at least `strong`."""
    option_words = [set(content_words(f"{o.label} {o.description}")) - FILLER for o in options]
    common = set.intersection(*option_words) if option_words else set()
    words = set(content_words(text)) - FILLER - common

    def match(word: str, other: str) -> bool:
        return bool(root_forms(word) & root_forms(other)) or relatedness(word, other) >= strong

    scores = []
    for owords in option_words:
        telling = owords - common
        shared = sum(any(match(w, o) for o in telling) for w in words)
        scores.append(shared / min(len(words), len(telling)) if words and telling else 0.0)
    return scores


def ground_answer(text: str, options: list[QuestionOption], least: float) -> int:
    """The option an answer picks; WireError naming `text` when none scores `least` or two tie."""
    scores = answer_scores(text, options)
    order = sorted(range(len(options)), key=lambda i: -scores[i])
    best = order[0]
    if scores[best] < least or (len(order) > 1 and scores[order[1]] == scores[best]):
        said = "; ".join(f"{o.label!r}" for o in options)
        raise WireError("text", f"{text[:60]!r} does not pick one of the options ({said})")
    return best


# ---------------------------------------------------------------- the dialogue of one command

@dataclass
class Grounded:
    """What an answer settled for one clause: the option chosen and the ones ruled out."""

    label: str
    chosen: QuestionOption
    ruled_out: list[QuestionOption]


def label_matcher(label: str, least: float) -> Callable[[str], bool]:
    """Whether a node's label is `label`: their relatedness reaches `least`."""
    return lambda other: relatedness(label, other) >= least


class Dialogue:
    """The questions of the command being followed: at most one open, at most one per clause (so
    never the same question twice), each answer kept as what its clause grounds to."""

    def __init__(self, config: Optional[dict] = None):
        self.config = config or settings("questions")
        self.reset(None)

    def reset(self, command_id: Optional[str]) -> None:
        self.command_id = command_id
        self.open: Optional[Question] = None
        self.asked: list[Question] = []
        self.grounded: dict[int, Grounded] = {}
        self._labels: dict[str, str] = {}        # question_id → the landmark it asks about

    def matcher(self, label: str) -> Callable[[str], bool]:
        return label_matcher(label, float(self.config["label_match"]))

    def consider(self, parse: Parse, sdc_index: int, distribution: MapDistribution) -> Optional[Question]:
        """A question to ask before deciding on clause `sdc_index`, opened; None to decide now."""
        sdc = parse.sdcs[sdc_index]
        if (self.open is not None or sdc.landmark is None or sdc.ordinal is not None
                or any(q.sdc_index == sdc_index for q in self.asked)):
            return None
        c = self.config
        matches = self.matcher(sdc.landmark)
        belief = grounding_belief(distribution, sdc, matches, float(c["same_object_m"]))
        offered = [a for a in belief if a.mass >= float(c["min_share"])]
        robot = np.array([distribution.robot.x, distribution.robot.y])
        seen = sum(a.at is not None for a in offered)
        if (len(offered) < 2 or seen < (2 if sdc.nav_relation else 1)
                or belief[0].mass > float(c["max_share"]) or belief[0].related > belief[0].mass / 2
                or travel_saved(offered, robot) < float(c["price_m"])):
            return None
        described = describe(offered, sdc.landmark, distribution, matches, float(c["near_m"]))
        options = [QuestionOption(label, text, sorted(a.node_ids),
                                  None if a.at is None else (float(a.at[0]), float(a.at[1])))
                   for a, (label, text) in zip(offered, described)]
        self.open = Question(command_id=parse.command_id, question_id=f"q{len(self.asked) + 1}",
                             text=question_text(sdc.landmark, [d for _, d in described]),
                             options=options, sdc_index=sdc_index)
        self.open.validate()
        self.asked.append(self.open)
        self._labels[self.open.question_id] = sdc.landmark
        return self.open

    def answer(self, answer: Answer) -> QuestionOption:
        """Ground an answer to the open question; WireError naming the field when it is not one
        (unknown or closed question, another command, words that pick no option), nothing changed."""
        question = self.open
        if question is None or answer.question_id != question.question_id:
            closed = any(q.question_id == answer.question_id for q in self.asked)
            raise WireError("question_id", f"{answer.question_id!r} is {'closed' if closed else 'not a question asked'}"
                                           f"{'' if question is None else f'; the open one is {question.question_id!r}'}")
        if answer.command_id is not None and answer.command_id != question.command_id:
            raise WireError("command_id", f"{answer.command_id!r} is not the command asked about "
                                          f"({question.command_id!r})")
        chosen = ground_answer(answer.text, question.options, float(self.config["answer_match"]))
        self.grounded[question.sdc_index] = Grounded(
            self._labels[question.question_id], question.options[chosen],
            [o for i, o in enumerate(question.options) if i != chosen])
        self.open = None
        return question.options[chosen]

    def expire(self) -> Optional[Question]:
        """Close the open question unanswered: the policy carries on with its best guess."""
        question, self.open = self.open, None
        return question

    def view(self, distribution: MapDistribution, sdc_index: int) -> MapDistribution:
        """The distribution the policy decides clause `sdc_index` on: as it is, or, once an answer
        grounded the clause, conditioned on it. An observed object chosen is the clause's only
        landmark: every other node of its label goes. "Not seen yet" chosen: the objects ruled out
        go, and a particle left with no node of the label hypothesizes it beyond the frontier."""
        grounded = self.grounded.get(sdc_index)
        if grounded is None:
            return distribution
        return conditioned(distribution, grounded, self.matcher(grounded.label), float(self.config["same_object_m"]))


def conditioned(distribution: MapDistribution, grounded: Grounded, matches: Callable[[str], bool],
                radius: float) -> MapDistribution:
    """The distribution with the clause's landmark grounded as `grounded` says (`Dialogue.view`);
    nodes within `radius` of an option's point are that option."""
    chosen = None if grounded.chosen.at is None else np.asarray(grounded.chosen.at)
    away = [np.asarray(o.at) for o in grounded.ruled_out if o.at is not None]

    def near(node: MapNode, points) -> bool:
        return any(float(np.hypot(*(np.asarray(node.mean) - a))) <= radius for a in points)

    def kept(node: MapNode) -> bool:
        if node.kind != "object" or not matches(node.label):
            return True
        if chosen is not None:
            return node.status == "observed" and near(node, [chosen])
        return node.status == "hypothesized" or not near(node, away)

    particles = [dataclasses.replace(p, nodes=[n for n in p.nodes if kept(n)]) for p in distribution.particles]
    if chosen is None:
        particles = beyond_frontier(particles, distribution, grounded.label, matches)
    return dataclasses.replace(distribution, particles=particles)


def beyond_frontier(particles: list, distribution: MapDistribution, label: str, matches: Callable[[str], bool]) -> list:
    """Each particle with no node of `label` gets one hypothesized at a frontier place (where the
    unobserved begins), the nearest frontiers to the robot shared out in turn: "one not seen yet"
    said as a map. Particles are returned as they are when there is no frontier left."""
    robot = np.array([distribution.robot.x, distribution.robot.y])
    frontiers = sorted((p for p in distribution.places.nodes if p.frontier),
                       key=lambda p: float(np.hypot(p.x - robot[0], p.y - robot[1])))
    if not frontiers:
        return particles
    out, k = [], 0
    for particle in particles:
        if any(n.kind == "object" and matches(n.label) for n in particle.nodes):
            out.append(particle)
            continue
        place = frontiers[k % len(frontiers)]
        k += 1
        guess = MapNode(id="unseen", kind="object", label=label, status="hypothesized", mean=(place.x, place.y),
                        cov=((1.0, 0.0), (0.0, 1.0)))
        out.append(dataclasses.replace(particle, nodes=particle.nodes + [guess]))
    return out
