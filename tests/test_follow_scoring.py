"""One run, one verdict: `langmap eval` and the Table 7.5 bench score the same kitchen run alike."""

import dataclasses
import math

import pytest

from bridge.sim.geometry import point_in_polygon
from policy import Policy
from policy.experiments.table7 import KITCHEN_COMMAND, Trial, make_world, run_trial, score_trial
from policy.learning.corpus import load_corpus
from policy.learning.demonstrations import write_corpora
from policy.learning.evaluate import evaluate, random_destination, score_direction
from policy.runs.episode import run_episode
from policy.runs.record import SUCCESS_RADIUS_M, Run, goal_error, reached, score_against

SEED = 0  # the bench's first environment and noise seed


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    """The office-kitchen world of seed SEED as a one-direction corpus (its command, to the kitchen)."""
    return load_corpus(write_corpora(["office-kitchen:1"], tmp_path_factory.mktemp("kitchen"), first_seed=SEED)[0])


@pytest.fixture(scope="module")
def bench_world():
    return make_world(Trial("office-kitchen", "", None, None, KITCHEN_COMMAND, env_seed=SEED, run_seed=SEED))


def kitchen(world):
    return next(r.polygon for r in world.regions if r.id == world.goal.region)


def test_the_corpus_direction_is_the_bench_trial(corpus, bench_world):
    direction, = corpus.directions
    assert direction.text == KITCHEN_COMMAND and direction.goal == (bench_world.goal.x, bench_world.goal.y)
    assert direction.start == tuple(bench_world.robot) and direction.landmarks == [bench_world.goal.region]


def test_eval_and_the_bench_judge_one_followed_run_alike(corpus):
    """The same episode (same world, command and seed) run by `evaluate` and by the bench's trial."""
    result, = evaluate([corpus], Policy(), seed=SEED)
    run = run_trial(Trial("office-kitchen", "", None, None, KITCHEN_COMMAND, env_seed=SEED, run_seed=SEED))
    assert isinstance(run, Run) and reached(run) is not None
    assert result.success == float(reached(run))
    assert result.error == pytest.approx(goal_error(run))
    assert (result.distance, result.decisions, result.end_event) == (pytest.approx(run.distance), run.decisions,
                                                                      run.end_event)


def ended_at(run: Run, x: float, y: float, end_event: str = "arrived") -> Run:
    return dataclasses.replace(run, end_pose=(x, y, 0.0), end_event=end_event)


def test_a_stop_in_the_kitchen_far_from_its_centre_is_a_success_for_both(corpus, bench_world):
    """The run the old radius-only eval failed and the bench passed: inside the kitchen, > 1.5 m from its goal point."""
    direction, = corpus.directions
    followed = run_episode(bench_world, KITCHEN_COMMAND, Policy(), seed=SEED, max_steps=2)
    goal = (bench_world.goal.x, bench_world.goal.y)
    polygon = kitchen(bench_world)
    corner = max((p for p in bench_world.places.nodes.values() if point_in_polygon(*p, polygon)),
                 key=lambda p: math.dist(p, goal))
    outside = max(bench_world.places.nodes.values(), key=lambda p: math.dist(p, goal))
    assert math.dist(corner, goal) > SUCCESS_RADIUS_M and not point_in_polygon(*outside, polygon)

    for (x, y), end_event, verdict in ((corner, "arrived", True), (corner, "gave_up", False),
                                       (outside, "arrived", False), (goal, "arrived", True)):
        by_eval = score_direction(ended_at(followed, x, y, end_event), corpus, direction)
        by_bench = score_trial(ended_at(followed, x, y, end_event), bench_world)
        assert by_eval.success == float(reached(by_bench)) == float(verdict), ((x, y), end_event)
        assert by_eval.error == pytest.approx(goal_error(by_bench)) == pytest.approx(math.dist((x, y), goal))


def test_the_radius_is_a_parameter_of_the_scoring_and_the_region_rule_holds_at_any(corpus, bench_world):
    direction, = corpus.directions
    followed = run_episode(bench_world, KITCHEN_COMMAND, Policy(), seed=SEED, max_steps=1)
    goal = (bench_world.goal.x, bench_world.goal.y)
    near = (goal[0] + 4.0, goal[1]) if not point_in_polygon(goal[0] + 4.0, goal[1], kitchen(bench_world)) \
        else (goal[0] - 4.0, goal[1])
    assert not point_in_polygon(*near, kitchen(bench_world))
    assert score_direction(ended_at(followed, *near), corpus, direction, radius=5.0).success == 1.0
    assert score_direction(ended_at(followed, *near), corpus, direction, radius=1.5).success == 0.0
    with pytest.raises(ValueError, match="success radius must be a positive"):
        score_against(followed, bench_world, success_radius=0.0)


def test_the_random_baseline_counts_the_places_inside_the_goal_region(corpus):
    """Scored by the same rule as the runs: every kitchen place is a success, not only those near its centre."""
    world = corpus.world
    direction, = corpus.directions
    places = list(world.places.nodes.values())
    in_kitchen = sum(point_in_polygon(*p, kitchen(world)) for p in places)
    near = sum(math.dist(p, direction.goal) <= SUCCESS_RADIUS_M for p in places)
    share, = random_destination(corpus, SUCCESS_RADIUS_M)
    assert near < in_kitchen <= share.success * len(places) + 1e-9


def test_the_commands_refuse_a_radius_that_is_not_positive(corpus, capsys):
    from bridge.cli import main

    assert main(["eval", "--corpus", str(corpus.path), "--radius", "0"]) == 2
    assert "--radius must be a positive number" in capsys.readouterr().err
    assert main(["bench", "corpus", "--radius", "-5"]) == 2
    assert "--radius must be a positive number" in capsys.readouterr().err
