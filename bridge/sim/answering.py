"""A simulated person answering the policy's questions from the world's truth (the oracle's core).

The person knows which object the direction means (the world's goal). Each option of a question
says where it is in the mapper's `map` frame, the robot's start pose; an option within `radius`
of the goal is the one meant, and without such an option the one "not seen yet" is. The answer
is that option's own description, as a person who reads the question would answer it.
"""

from __future__ import annotations

import math
from typing import Optional

from bridge.messages import Question

from . import geometry as geo
from .world import Goal, World

ANSWER_RADIUS_M = 2.0   # a stop within 1.5 m counts as reaching the goal; an option's estimate may be off by more


class Oracle:
    """`Oracle(world)(question)` → the answer's text, or None when it cannot tell (no goal, or no
    option near the goal and none not seen yet)."""

    def __init__(self, world: World, goal: Optional[Goal] = None, radius: float = ANSWER_RADIUS_M):
        self.origin = tuple(world.robot)
        self.goal = goal or world.goal
        self.radius = float(radius)

    def choice(self, question: Question) -> Optional[int]:
        """The index of the option the goal is."""
        if self.goal is None:
            return None
        placed = [(i, math.dist(geo.from_frame(self.origin, *o.at), (self.goal.x, self.goal.y)))
                  for i, o in enumerate(question.options) if o.at is not None]
        near = [(d, i) for i, d in placed if d <= self.radius]
        if near:
            return min(near)[1]
        return next((i for i, o in enumerate(question.options) if o.at is None), None)

    def __call__(self, question: Question) -> Optional[str]:
        i = self.choice(question)
        return None if i is None else question.options[i].description
