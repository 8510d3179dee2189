"""A clause whose verb turns ("turn right onto the grass carpet") turns as "turn right" does (policy/turning.py)."""

import math

from bridge.messages import SDC
from policy.distance import counted, goes_along
from policy.turning import named_heading, turned

ONTO = SDC(verb="turn right", relation="to", landmark="grass carpet")


def test_the_verb_names_the_turn_when_the_parse_gives_no_heading():
    assert named_heading(ONTO) == "right"
    assert named_heading(SDC(verb="turn around", relation="to", landmark="lamp")) == "back"
    assert named_heading(SDC(verb="go", relation="to", landmark="lamp")) is None
    assert named_heading(SDC(verb="turn left", heading="right")) == "right"       # a parsed heading wins
    assert math.isclose(turned(0.0, ONTO), -math.pi / 2)
    assert turned(0.0, SDC(verb="go", relation="down", landmark="hall")) is None


def test_a_counted_turn_into_a_hall_counts_openings_on_its_side_and_is_not_along():
    assert counted(SDC(verb="turn right", relation="to", landmark="hall", ordinal=2)) == (2.0, "opening:right")
    assert not goes_along(ONTO)                                   # it turns into the carpeted hall
