"""The record of a run: scoring as thesis §7.3 does, and the story told from it."""

from bridge.messages import (SDC, Action, Annotations, MapDistribution, MapNode, Parse, Particle,
                             PlaceNode, Places, RobotEstimate)
from policy.runs.record import Run, Step, outcome, reached
from policy.runs.story import summary, tell

COV = ((0.1, 0.0), (0.0, 0.1))


def node(i, label, status, x, y):
    return MapNode(id=i, kind="object", label=label, status=status, mean=(x, y), cov=COV)


def distribution(seq, particles, places=()):
    return MapDistribution(seq=seq, observation_seq=seq, stamp=0.0, ess=len(particles),
                           robot=RobotEstimate(0.0, 0.0, 0.0),
                           places=Places(nodes=[PlaceNode(p, x, y) for p, x, y in places]),
                           particles=particles)


def hydrant_run(end_event="arrived", end=(5.2, 0.3, 0.0)):
    parse = Parse(command_id="c1", text="go to the hydrant behind the cone",
                  sdcs=[SDC(verb="go", relation="to", landmark="hydrant behind cone")],
                  annotations=Annotations(command_id="c1"))
    cone = node("o1", "cone", "observed", 3.0, 0.0)
    first = distribution(1, [Particle(0.7, [cone, node("h1", "hydrant", "hypothesized", 4.5, 0.1)]),
                             Particle(0.3, [cone, node("h2", "hydrant", "hypothesized", 4.0, -2.0)])],
                         places=[("p4", 4.0, 0.0)])
    second = distribution(2, [Particle(1.0, [cone, node("o2", "hydrant", "observed", 5.0, 0.0)])])
    steps = [Step(Action("c1", 0, "explore", target="p4", path=["p4"], landmark="hydrant", cost=1.5), first, (4.0, 0.0, 0.0)),
             Step(Action("c1", 0, "stop"), second, end)]
    return Run(text=parse.text, command_id="c1", parse=parse, start_pose=(0.0, 0.0, 0.0), steps=steps,
               final_distribution=second, end_event=end_event, end_pose=end, distance=5.4, goal=(5.0, 0.0))


def test_a_stop_within_the_radius_is_a_success_and_elsewhere_is_not():
    assert reached(hydrant_run()) is True
    assert reached(hydrant_run(end=(6.6, 0.0, 0.0))) is False  # 1.6 m away
    assert reached(hydrant_run(end_event="max_steps")) is False  # near, but it never declared arrival


def test_without_a_goal_there_is_nothing_to_score():
    run = hydrant_run()
    run.goal = None
    assert reached(run) is None
    assert outcome(run)["reached"] is None


def test_a_region_goal_counts_a_stop_anywhere_inside_it():
    run = hydrant_run(end=(9.0, 0.0, 0.0))
    run.goal_region = [(4.0, -5.0), (12.0, -5.0), (12.0, 5.0), (4.0, 5.0)]
    assert reached(run) is True
    assert "success within 1.5 m or anywhere in the goal region" in summary(run)
    run.end_pose = (2.0, 0.0, 0.0)
    assert reached(run) is False


def test_outcome_counts_decisions_and_the_sdcs_the_policy_stopped():
    out = outcome(hydrant_run())
    assert (out["decisions"], out["sdcs_completed"], out["sdcs_total"]) == (2, 1, 1)
    assert out["goal_error_m"] == round((0.2 ** 2 + 0.3 ** 2) ** 0.5, 3)
    assert [a["kind"] for a in out["actions"]] == ["explore", "stop"]


def test_the_story_tells_what_it_believed_saw_and_where_it_stopped():
    lines = tell(hydrant_run())
    text = "\n".join(lines)
    assert "1 clause" in text
    assert "saw a cone at (3.0, 0.0)" in text
    assert "believed a hydrant exists with p=1.00" in text  # both particles hold one
    assert "place p4 (4.0, 0.0)" in text and "looking for the hydrant" in text
    assert "saw a hydrant at (5.0, 0.0)" in text
    assert text.count("saw a cone") == 1  # told once, not at every step
    assert lines[-1].endswith("the goal was reached.")
    assert "REACHED" in summary(hydrant_run())
    assert "did NOT reach" in summary(hydrant_run(end=(0.0, 0.0, 0.0)))
