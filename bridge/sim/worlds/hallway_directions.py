"""Route directions over a hallway world, written the way people write them, with demonstrations.

People directing someone through a building count (the second right, two blocks, the third
door on your left), say "at the end of the hall", turn without naming anything, name halls by
their floors and walls ("go down the blue-tiled hall", "turn left at the fish picture"), say
what not to do ("don't turn into the brick hallway"), where to face at the end ("face the
easel"), repeat themselves ("you'll pass a lamp on your right"), and now and then get a count
or a side wrong. The thesis learns from demonstrations of such directions (§4.5.1, Appendix
A.1); this composer writes them over any hallway world (`hallways.py`, or a hand-made one) from
its place graph, regions and objects alone.

The robot's state is a place and a heading. Each clause is built from that state: its route
follows the place graph (a turn in place adds no place), its text is drawn from several
phrasings of the same meaning, and a clause that ends facing somewhere says so (`headings`,
and the goal's `heading` when the direction ends facing; docs/contracts.md, world and corpus
files). A clause's route is exactly what its words mean here: a count is checked against the
junctions the route passes, a floor against the region under it, a side against which side of
the robot the landmark is on as it goes by.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from ..config import load_config
from ..geometry import line_of_sight, to_frame, wrap_angle
from ..world import World, WorldObject
from .hallways import CORNER, INTERSECTION

SIDES = {"left": math.pi / 2, "right": -math.pi / 2}
ORDINALS = ["first", "second", "third", "fourth", "fifth"]
NUMBERS = ["one", "two", "three", "four", "five", "six"]
AXIS_TOLERANCE = math.radians(30)   # an edge this close to a bearing goes that way
SIDE_MIN_OFFSET = 0.3               # m sideways before an object is on one side of the path
JUNCTION_LABELS = (INTERSECTION, CORNER)


@dataclass
class Clause:
    text: str
    route: list[str]                # places from where the clause starts to where it ends
    heading: float                  # map-frame heading when the clause ends
    landmark: Optional[str] = None  # object or region id the clause refers to
    faces: bool = False             # the clause ends by turning to face somewhere


# -- phrasings: each list says one thing many ways; {slots} are filled per clause
HALL = ["hall", "hallway", "corridor", "hall", "hallway"]
END_OF_HALL = ["go to the end of the {hall}", "walk to the end of this {hall}", "follow the {hall} all the way to the end",
               "go straight until the {hall} ends", "keep going until you can't go any further",
               "continue down the {hall} until you reach the end", "go all the way down the {hall}",
               "head down to the end of the {hall}", "walk forward until you hit the end of the {hall}",
               "walk down the {hall} to the end", "go straight to the end"]
END_AT_T = ["go straight until you reach a T", "walk down the {hall} until it ends at a T intersection",
            "go forward until the {hall} ends in a T", "go to the end of the {hall} where it meets another {hall}"]
WITHOUT_TURNING = [" without turning into the {floor} {hall}", ", ignoring the {floor} {hall} on your {side}",
                   " past the {floor} {hall} on your {side}", " (don't turn into the {floor} {hall})"]
NTH_OPENING = ["take the {ord} {side}", "make the {ord} {side}", "take the {ord} {side} turn",
               "turn {side} at the {ord} opening", "take the {ord} {hall} on your {side}",
               "turn {side} into the {ord} {hall}"]
NEXT_OPENING = ["take the next {side}", "turn {side} at the next opening", "make a {side} at the next {hall}",
                "take the first {side}", "turn {side} at the first chance you get"]
NTH_INTERSECTION = ["turn {side} at the {ord} intersection", "at the {ord} intersection, turn {side}",
                    "go straight to the {ord} intersection and turn {side}", "make a {side} at the {ord} intersection"]
NEXT_INTERSECTION = ["turn {side} at the next intersection", "at the intersection, turn {side}",
                     "go straight to the intersection and turn {side}", "walk down to the intersection and go {side}",
                     "turn {side} at the intersection ahead"]
PASS_INTERSECTIONS = ["pass {num} {crossings} and turn {side} at the next one",
                      "go straight through {num} {crossings}, then turn {side}",
                      "go past {num} {crossings} and take a {side}"]
COUNT_SEGMENTS = ["go forward {num} {unit}", "go straight {num} {unit}", "walk {num} {unit} down the {hall}",
                  "move {num} {unit} ahead", "continue {num} more {unit}", "go {num} {unit} forward"]
TO_NTH_INTERSECTION = ["go forward to the {ord} intersection", "walk to the {ord} intersection",
                       "go straight until the {ord} intersection", "continue to the {ord} intersection"]
TO_NEXT_INTERSECTION = ["go straight to the intersection", "walk to the next intersection", "go to the intersection",
                        "walk down the {hall} to the intersection", "head to the intersection ahead"]
METRES = ["go forward about {m} meters", "walk {m} meters straight ahead", "move forward {m} m",
          "go straight for about {m} meters", "walk ahead roughly {feet} feet", "go about {feet} feet down the {hall}"]
TURN = ["turn {side}", "make a {side}", "go {side}", "take a {side}", "hang a {side}", "turn to your {side}",
        "turn {side} here"]
TURN_AROUND = ["turn around", "turn back", "do a u-turn", "turn 180 degrees", "turn around so you face the other way"]
FLOOR_TURN = ["turn into the {floor} {hall}", "take the {floor} {hall} on your {side}",
              "go {side} into the {hall} with the {noun}", "turn {side} onto the {noun}",
              "turn {side} into the {floor} {hall}", "take the {floor} {hall}"]
FOLLOW_FLOOR = ["go down the {floor} {hall}", "follow the {floor} {hall}", "walk along the {hall} with the {noun}",
                "take the {floor} {hall} to its end", "continue down the {floor} {hall} until it ends",
                "follow the {noun} as far as it goes"]
FOLLOW_IT = ["follow it to the end", "go down it", "walk all the way down it", "follow that {hall}"]
UNTIL_FLOOR = ["walk until you reach the {noun}", "go straight until the floor turns to {noun}",
               "continue until you get to the {floor} {hall}", "keep going till you see the {noun}",
               "go forward until you are on the {noun}"]
PICTURE_TURN = ["turn {side} at the {thing}", "at the {thing}, turn {side}", "when you get to the {thing}, go {side}",
                "take a {side} at the {thing}", "turn {side} where the {thing} is", "make a {side} at the {thing}"]
GO_TO = ["go to the {thing}", "walk forward until you reach the {thing}", "continue to the {thing}",
         "stop at the {thing}", "go straight until you come to the {thing}", "head to the {thing}",
         "walk to the {thing} {where}", "walk down the {hall} to the {thing}", "go up the {hall} to the {thing}",
         "keep going until you get to the {thing}"]
GO_PAST = ["go past the {thing}", "walk past the {thing} {where}", "continue past the {thing}",
           "keep going past the {thing}"]
NTH_DOOR = ["go to the {ord} door on your {side}", "stop at the {ord} door on the {side}",
            "walk to the {ord} door on your {side}", "find the {ord} door on the {side} and stop there"]
FACE = ["face the {thing}", "turn to face the {thing}", "turn so that the {thing} is in front of you",
        "look at the {thing}", "turn towards the {thing}"]
FACE_HALL = ["face the {floor} {hall}", "turn so you are looking down the {floor} {hall}",
             "orient yourself towards the {hall} with the {noun}"]
REMARKS = ["You'll pass {a} {thing} on your {side}.", "You should see {a} {thing} on the {side}.",
           "There is {a} {thing} on your {side} along the way."]
FLOOR_REMARKS = ["The floor there is {noun}.", "It's the {hall} with the {noun}.", "That {hall} has {noun}."]
JOINERS = [", then ", ". Then ", ". ", ", and ", ". After that, ", ". Once there, ", ", ", " and then "]
OPENERS = ["", "", "", "", "Okay, ", "From here, ", "Starting here, "]


def _article(word: str) -> str:
    return "an" if word[0] in "aeiou" else "a"


class HallwayRoutes:
    """What a direction giver knows of a hallway world: where each place leads, and what is where."""

    def __init__(self, world: World, words: dict):
        self.world, self.words = world, words
        self.nodes = world.places.nodes
        self.neighbors = {p: sorted(n) for p, n in world.places.neighbors.items()}
        self.region = {p: world.region_at(*xy) for p, xy in self.nodes.items()}
        self.near: dict[str, list[WorldObject]] = {p: [] for p in self.nodes}
        for o in world.objects:
            self.near[world.places.nearest(o.x, o.y)].append(o)

    # -- the graph as seen from a heading
    def bearing(self, a: str, b: str) -> float:
        (x0, y0), (x1, y1) = self.nodes[a], self.nodes[b]
        return math.atan2(y1 - y0, x1 - x0)

    def exit(self, place: str, heading: float) -> Optional[str]:
        """The neighbour in direction `heading`, if a corridor goes that way."""
        best = [n for n in self.neighbors[place] if abs(wrap_angle(self.bearing(place, n) - heading)) <= AXIS_TOLERANCE]
        return best[0] if best else None

    def is_decision(self, place: str) -> bool:
        """A junction a person would count: a dead end, a corner, a T or a crossing."""
        n = self.neighbors[place]
        if len(n) != 2:
            return True
        return abs(wrap_angle(self.bearing(place, n[0]) - self.bearing(place, n[1]))) < math.pi - AXIS_TOLERANCE

    def is_intersection(self, place: str) -> bool:
        return len(self.neighbors[place]) >= 3

    def straight_run(self, place: str, heading: float) -> list[str]:
        """Places straight ahead until the corridor stops going that way (the end of the hall)."""
        route = [place]
        while (n := self.exit(route[-1], heading)) is not None and n not in route:
            route.append(n)
        return route

    def floor(self, place: str) -> Optional[str]:
        r = self.region[place]
        return None if r is None or r.label in JUNCTION_LABELS else r.label

    def floor_ahead(self, place: str, heading: float) -> Optional[tuple[str, str]]:
        """(label, region id) of the floor of the corridor leaving `place` along `heading`."""
        n = self.exit(place, heading)
        if n is None or self.floor(n) is None:
            return None
        return self.floor(n), self.region[n].id

    def side_of(self, obj: WorldObject, place: str, heading: float) -> Optional[str]:
        x, y = self.nodes[place]
        ahead, left = to_frame((x, y, heading), obj.x, obj.y)
        if abs(left) < SIDE_MIN_OFFSET:
            return None
        return "left" if left > 0 else "right"

    def passed(self, route: list[str], heading: float) -> list[tuple[int, WorldObject, Optional[str]]]:
        """Objects beside the route in the order it meets them: (route index, object, side)."""
        out = []
        for k, p in enumerate(route):
            h = self.bearing(route[k - 1], p) if k else heading
            out += [(k, o, self.side_of(o, p, h)) for o in self.near[p]]
        return out

    # -- words
    def floor_words(self, label: str) -> dict:
        return self.words["floors"].get(label) or {"adjectives": [label], "nouns": [label]}

    def thing(self, label: str, pick) -> str:
        """A phrase for an object label: synonyms, and pictures named by their subject."""
        if label.endswith(" picture"):
            subject = label[: -len(" picture")]
            return pick([f"{subject} picture", f"picture of the {subject}", f"{subject} painting",
                         f"painting of {_article(subject)} {subject}", f"{subject} picture"])
        return pick(self.words["synonyms"].get(label, [label]))


class Composer:
    """Builds directions one clause at a time from a (place, heading) state. Headings stay on
    the corridors' axes until the last clause: only that one may face an object."""

    def __init__(self, world: World, rng, params: dict):
        self.rng, self.p = rng, params
        self.routes = HallwayRoutes(world, params)
        self.world = world

    def pick(self, options):
        return options[int(self.rng.integers(len(options)))]

    def say(self, templates: list[str], **slots) -> str:
        slots.setdefault("hall", self.pick(HALL))
        return self.pick(templates).format(**slots)

    def floor_slots(self, label: str) -> dict:
        w = self.routes.floor_words(label)
        return {"floor": self.pick(w["adjectives"]), "noun": self.pick(w["nouns"])}

    # -- clause builders: each returns a Clause from (place, heading), or None when it does not fit
    def end_of_hall(self, place, heading) -> Optional[Clause]:
        route = self.routes.straight_run(place, heading)
        if len(route) < 3:
            return None
        end = route[-1]
        h = self.routes.bearing(route[-2], end)
        at_t = all(self.routes.exit(end, h + s) for s in SIDES.values())
        text = self.say(END_AT_T if at_t and self.rng.random() < 0.5 else END_OF_HALL)
        return Clause(text + self.avoided(route, heading), route, h)

    def avoided(self, route, heading) -> str:
        """Sometimes, what not to take on the way: a side hall of another floor the route passes."""
        if self.rng.random() >= self.p["negation"]:
            return ""
        here = self.routes.floor(route[1]) if len(route) > 1 else None
        for k, p in enumerate(route[1:-1], start=1):
            h = self.routes.bearing(route[k - 1], p)
            for side, turn in SIDES.items():
                ahead = self.routes.floor_ahead(p, h + turn)
                if ahead and ahead[0] != here:
                    return self.say(WITHOUT_TURNING, side=side, floor=self.floor_slots(ahead[0])["floor"])
        return ""

    def nth_turn(self, place, heading) -> Optional[Clause]:
        """"take the second right": the k-th junction on the way with an opening on that side."""
        side = self.pick(list(SIDES))
        run = self.routes.straight_run(place, heading)
        openings = [k for k, p in enumerate(run) if k and self.routes.exit(p, heading + SIDES[side])]
        if not openings:
            return None
        k = int(self.rng.integers(min(len(openings), 3)))
        route = run[: openings[k] + 1]
        if k == 0 and self.rng.random() < 0.4:
            text = self.say(NEXT_OPENING, side=side)
        else:
            text = self.say(NTH_OPENING, side=side, ord=ORDINALS[k])
        return Clause(text, route, heading + SIDES[side])

    def nth_intersection(self, place, heading) -> Optional[Clause]:
        """"turn right at the third intersection", "pass two intersections and turn left"."""
        side = self.pick(list(SIDES))
        run = self.routes.straight_run(place, heading)
        crossings = [k for k, p in enumerate(run) if k and self.routes.is_intersection(p)]
        usable = [n for n, k in enumerate(crossings) if self.routes.exit(run[k], heading + SIDES[side])]
        if not usable:
            return None
        n = self.pick(usable[:3])
        route = run[: crossings[n] + 1]
        if n and self.rng.random() < 0.4:
            text = self.say(PASS_INTERSECTIONS, side=side, num=NUMBERS[n - 1],
                            crossings="intersection" + ("s" if n > 1 else ""))
        else:
            said = NEXT_INTERSECTION if n == 0 and self.rng.random() < 0.5 else NTH_INTERSECTION
            text = self.say(said, side=side, ord=ORDINALS[n])
        return Clause(text, route, heading + SIDES[side])

    def count_segments(self, place, heading) -> Optional[Clause]:
        """"go forward two segments": to the n-th junction ahead; or to the n-th intersection."""
        run = self.routes.straight_run(place, heading)
        if self.rng.random() < 0.3:
            stops = [k for k, p in enumerate(run) if k and self.routes.is_intersection(p)]
            if not stops:
                return None
            n = int(self.rng.integers(min(len(stops), 3)))
            said = TO_NEXT_INTERSECTION if n == 0 and self.rng.random() < 0.5 else TO_NTH_INTERSECTION
            return Clause(self.say(said, ord=ORDINALS[n]), run[: stops[n] + 1], heading)
        stops = [k for k, p in enumerate(run) if k and self.routes.is_decision(p)]
        if not stops:
            return None
        n = int(self.rng.integers(min(len(stops), 3)))
        unit = self.pick(["segment", "block"]) + ("s" if n else "")
        text = self.say(COUNT_SEGMENTS, num=NUMBERS[n], unit=unit)
        return Clause(text, run[: stops[n] + 1], heading)

    def metres(self, place, heading) -> Optional[Clause]:
        run = self.routes.straight_run(place, heading)
        if len(run) < 3:
            return None
        k = int(self.rng.integers(2, min(len(run), 6)))
        d = math.dist(self.routes.nodes[place], self.routes.nodes[run[k]])
        return Clause(self.say(METRES, m=round(d), feet=5 * round(d / 0.3048 / 5)), run[: k + 1], heading)

    def turn(self, place, heading) -> Optional[Clause]:
        if self.rng.random() < 0.2:
            return Clause(self.say(TURN_AROUND), [place], heading + math.pi)
        sides = [s for s, t in SIDES.items() if self.routes.exit(place, heading + t)]
        if not sides:
            return None
        side = self.pick(sides)
        return Clause(self.say(TURN, side=side), [place], heading + SIDES[side])

    def floor_turn(self, place, heading) -> Optional[Clause]:
        """At a junction, "turn into the brick hallway": a side hall named by its floor, only one such."""
        options = {s: self.routes.floor_ahead(place, heading + t) for s, t in SIDES.items()}
        options = {s: f for s, f in options.items() if f}
        floors_here = [f[0] for f in options.values()] + [
            f[0] for f in [self.routes.floor_ahead(place, heading)] if f]
        named = [s for s, f in options.items() if floors_here.count(f[0]) == 1]
        if not named:
            return None
        side = self.pick(named)
        label, region = options[side]
        return Clause(self.say(FLOOR_TURN, side=side, **self.floor_slots(label)), [place],
                      heading + SIDES[side], landmark=region)

    def follow_floor(self, place, heading, anaphora: bool = False) -> Optional[Clause]:
        """"go down the blue-tiled hall": straight on while the floor ahead stays that floor."""
        ahead = self.routes.floor_ahead(place, heading)
        if ahead is None:
            return None
        label, region = ahead
        run = self.routes.straight_run(place, heading)
        end = 1
        for k in range(1, len(run)):
            if self.routes.floor(run[k]) not in (None, label):
                break
            if self.routes.is_decision(run[k]):
                end = k
        if end < 2 and len(run) > 2:
            return None
        text = self.say(FOLLOW_IT) if anaphora else self.say(FOLLOW_FLOOR, **self.floor_slots(label))
        return Clause(text, run[: end + 1], heading, landmark=region)

    def until_floor(self, place, heading) -> Optional[Clause]:
        run = self.routes.straight_run(place, heading)
        here = self.routes.floor(run[1]) if len(run) > 1 else None
        for k in range(2, len(run)):
            label = self.routes.floor(run[k])
            if label and label != here:
                return Clause(self.say(UNTIL_FLOOR, **self.floor_slots(label)), run[: k + 1], heading,
                              landmark=self.routes.region[run[k]].id)
        return None

    def object_ahead(self, place, heading, wanted: Callable[[WorldObject], bool]):
        """The first object along the straight run that `wanted` accepts and whose label is
        the only one of its kind on the run: (route index, object, side, run)."""
        run = self.routes.straight_run(place, heading)
        passed = [(k, o, s) for k, o, s in self.routes.passed(run, heading) if k]
        labels = [o.label for _, o, _ in passed]
        for k, o, s in passed:
            if wanted(o) and labels.count(o.label) == 1:
                return k, o, s, run
        return None

    def picture_turn(self, place, heading) -> Optional[Clause]:
        """"turn left at the fish picture": the picture hangs at (or just before) the junction."""
        side = self.pick(list(SIDES))
        found = self.object_ahead(place, heading, lambda o: o.label.endswith("picture"))
        if not found:
            return None
        k, obj, _, run = found
        turn_at = next((j for j in range(k, min(k + 2, len(run)))
                        if self.routes.is_decision(run[j]) and self.routes.exit(run[j], heading + SIDES[side])), None)
        if turn_at is None:
            return None
        return Clause(self.say(PICTURE_TURN, side=side, thing=self.routes.thing(obj.label, self.pick)),
                      run[: turn_at + 1], heading + SIDES[side], landmark=obj.id)

    def go_to(self, place, heading) -> Optional[Clause]:
        found = self.object_ahead(place, heading, lambda o: o.label != "door")
        if not found:
            return None
        k, obj, side, run = found
        where = f"on your {side}" if side else "at the end of the hall" if k == len(run) - 1 else "ahead"
        return Clause(self.say(GO_TO, thing=self.routes.thing(obj.label, self.pick), where=where),
                      run[: k + 1], heading, landmark=obj.id)

    def go_past(self, place, heading) -> Optional[Clause]:
        found = self.object_ahead(place, heading, lambda o: o.label != "door")
        if not found:
            return None
        k, obj, side, run = found
        beyond = next((j for j in range(k + 1, len(run)) if self.routes.is_decision(run[j])), None)
        if beyond is None or side is None:
            return None
        return Clause(self.say(GO_PAST, thing=self.routes.thing(obj.label, self.pick), where=f"on your {side}"),
                      run[: beyond + 1], heading, landmark=obj.id)

    def nth_door(self, place, heading) -> Optional[Clause]:
        side = self.pick(list(SIDES))
        run = self.routes.straight_run(place, heading)
        doors = [(k, o) for k, o, s in self.routes.passed(run, heading) if k and o.label == "door" and s == side]
        if not doors:
            return None
        n = int(self.rng.integers(min(len(doors), 3)))
        k, door = doors[n]
        return Clause(self.say(NTH_DOOR, ord=ORDINALS[n], side=side), run[: k + 1], heading, landmark=door.id)

    def face(self, place, heading) -> Optional[Clause]:
        """"face the easel": something within a few metres in sight; else a hall by its floor."""
        x, y = self.routes.nodes[place]
        near = [o for o in self.world.objects if o.label != "door"
                and 0.3 < math.dist((x, y), (o.x, o.y)) <= self.p["face_within"]
                and line_of_sight((x, y), (o.x, o.y), self.world.segments)]
        if not near:
            return self.face_hall(place, heading)
        obj = self.pick(sorted(near, key=lambda o: o.id))
        return Clause(self.say(FACE, thing=self.routes.thing(obj.label, self.pick)), [place],
                      math.atan2(obj.y - y, obj.x - x), landmark=obj.id, faces=True)

    def face_hall(self, place, heading) -> Optional[Clause]:
        """"face the brick hallway": turn in place towards the one hall of that floor here."""
        halls = [(t, f) for t in (0.0, math.pi / 2, math.pi, -math.pi / 2)
                 if (f := self.routes.floor_ahead(place, heading + t))]
        labels = [f[0] for _, f in halls]
        unique = [(t, f) for t, f in halls if labels.count(f[0]) == 1 and abs(t) > 0.1]
        if not unique:
            return None
        t, (label, region) = self.pick(unique)
        return Clause(self.say(FACE_HALL, **self.floor_slots(label)), [place], heading + t, landmark=region, faces=True)

    # -- remarks that add nothing new (redundancy people add)
    def remark(self, clause: Clause, heading: float) -> str:
        passed = [(o, s) for k, o, s in self.routes.passed(clause.route, heading)
                  if k and s and o.label != "door" and o.id != clause.landmark]
        if passed and self.rng.random() < 0.6:
            obj, side = self.pick(passed)
            thing = self.routes.thing(obj.label, self.pick)
            return self.say(REMARKS, a=_article(thing), thing=thing, side=side)
        label = self.routes.floor(clause.route[-1]) or (self.routes.floor(clause.route[-2])
                                                       if len(clause.route) > 1 else None)
        return self.say(FLOOR_REMARKS, **self.floor_slots(label)) if label else ""

    # -- mistakes people make
    def mistake(self, text: str) -> tuple[str, Optional[str]]:
        """Now and then a side swapped or a count off by one, in the words only (the route is
        what was meant); returns the text and what went wrong, or None."""
        r = self.rng.random()
        if r < self.p["mistakes"]["swap_side"] and re.search(r"\b(left|right)\b", text):
            return re.sub(r"\b(left|right)\b", lambda m: "right" if m.group(1) == "left" else "left", text), \
                "left and right swapped"
        if r < self.p["mistakes"]["swap_side"] + self.p["mistakes"]["off_by_one"]:
            for words, lowest in ((ORDINALS, 0), (NUMBERS, 1)):  # "one" stays: its noun is singular
                m = re.search(r"\b(" + "|".join(words[lowest:]) + r")\b", text)
                if m:
                    k = words.index(m.group(1))
                    other = words[k + 1] if k == lowest or self.rng.random() < 0.5 else words[k - 1]
                    return text[: m.start()] + other + text[m.end():], f"{other!r} said for {m.group(1)!r}"
        return text, None

    # -- directions
    def direction(self, ident: str) -> Optional[dict]:
        """One direction of several clauses from a random start, or None when this start does not work."""
        nodes = self.routes.nodes
        start = self.pick(sorted(nodes))
        heading = self.routes.bearing(start, self.pick(self.routes.neighbors[start]))
        count = int(self.rng.choice(np.arange(1, len(self.p["clauses"]) + 1), p=self.p["clauses"]))
        kinds = list(self.p["clause_weights"])
        weights = np.array([self.p["clause_weights"][k] for k in kinds], dtype=float)
        clauses: list[Clause] = []
        place, h = start, heading
        for _ in range(count):
            clause = None
            for _ in range(int(self.p["max_tries"])):
                kind = kinds[int(self.rng.choice(len(kinds), p=weights / weights.sum()))]
                if clauses and kind == "follow_floor" and clauses[-1].landmark and len(clauses[-1].route) == 1 \
                        and self.rng.random() < 0.5:
                    clause = self.follow_floor(place, h, anaphora=True)
                else:
                    clause = getattr(self, kind)(place, h)
                if clause and not (clauses and len(clause.route) == 1 and len(clauses[-1].route) == 1):
                    break
                clause = None
            if clause is None:
                return None
            clauses.append(clause)
            place, h = clause.route[-1], wrap_angle(clause.heading)
        if all(len(c.route) == 1 for c in clauses) and len(clauses) > 1:
            return None
        if not clauses[-1].faces and self.rng.random() < self.p["face_at_end"]:
            last = self.face(place, h)
            if last:
                clauses.append(last)
        return self._assemble(ident, start, heading, clauses)

    def _assemble(self, ident, start, heading, clauses: list[Clause]) -> dict:
        path, segments, headings, mistakes = [start], [], [], []
        body, h, sentence_ended = self.pick(OPENERS), heading, True
        for i, c in enumerate(clauses):
            segments.append([len(path) - 1, len(path) - 1 + len(c.route) - 1])
            path += c.route[1:]
            text, slip = self.mistake(c.text)
            if slip:
                mistakes.append(f"clause {i + 1}: {slip}")
            joiners = JOINERS if len(clauses[i - 1].route) > 1 else [j for j in JOINERS if "there" not in j]
            joiner = "" if not i else ". " if sentence_ended else self.pick(joiners)
            if not body or joiner.endswith(". "):
                text = text[0].upper() + text[1:]
            body += joiner + text
            remark = self.remark(c, h) if self.rng.random() < self.p["redundancy"] else ""
            body += ". " + remark.rstrip(".") if remark else ""
            sentence_ended = bool(remark)
            h = wrap_angle(c.heading)
            headings.append(round(h, 6))
        x, y = self.routes.nodes[path[-1]]
        goal = {"x": x, "y": y}
        arrived = self.routes.bearing(path[-2], path[-1]) if len(path) > 1 else heading
        if clauses[-1].faces or abs(wrap_angle(h - arrived)) > 1e-6:
            goal["heading"] = headings[-1]  # it ends facing somewhere other than the way it came
        sx, sy = self.routes.nodes[start]
        out = {"id": ident, "text": body[0].upper() + body[1:] + ".",
               "start": {"x": sx, "y": sy, "theta": round(heading, 6)},
               "path": path, "segments": segments, "landmarks": [c.landmark for c in clauses],
               "headings": headings, "goal": goal}
        if mistakes:
            out["mistakes"] = mistakes
        return out


def compose(world: World, count: int, seed: int = 0, params: Optional[dict] = None) -> list[dict]:
    """`count` directions over a hallway world, deterministic per seed."""
    p = params or load_config()["generators"]["hallway-directions"]
    composer = Composer(world, np.random.default_rng(seed), p)
    out: list[dict] = []
    texts: set[str] = set()
    for _ in range(count * int(p["max_tries"])):
        if len(out) == count:
            break
        d = composer.direction(f"{world.name}-d{len(out) + 1}")
        if d is not None and d["text"] not in texts:
            texts.add(d["text"])
            out.append(d)
    if len(out) < count:
        raise ValueError(f"world {world.name!r}: composed only {len(out)} of {count} directions")
    return out
