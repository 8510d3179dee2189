"""run_episode, corpora and eval over the real language, mapper and simulator cores."""

import json

import pytest
import yaml

from policy import Policy
from policy.learning.corpus import CorpusError, load_corpus
from policy.learning.demonstrations import write_corpora
from policy.runs.episode import run_episode
from policy.runs.record import goal_error, reached, score_against
from policy.learning.evaluate import evaluate, random_destination, summary


@pytest.fixture(scope="module")
def policy():
    return Policy()


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    out = tmp_path_factory.mktemp("corpus")
    return load_corpus(write_corpora(["hydrant-cone:1H1C:behind:1"], out, first_seed=100)[0])


def test_episode_reaches_the_hydrant_behind_the_cone(policy, corpus):
    world = corpus.world
    result = run_episode(world, "go to the hydrant behind the cone", policy, seed=0)
    assert reached(result) is None  # unscored until related to a goal
    score_against(result, world)
    assert result.end_event == "arrived" and reached(result)
    assert goal_error(result) <= 1.5
    actions = [s.action for s in result.steps]
    assert actions[-1].kind == "stop" and actions[-1].landmark == "hydrant"
    assert all(a.kind != "stop" for a in actions[:-1])
    assert result.sdcs_completed == 1 and result.decisions == len(result.steps)
    assert result.steps[0].distribution is not None and result.steps[-1].distribution is not None
    assert result.final_distribution is result.steps[-1].distribution
    assert result.start_pose == tuple(world.robot) and result.end_pose == result.steps[-1].pose
    assert result.distance > 0 and not result.rejected


def test_episode_gives_up_at_max_steps(policy, corpus):
    result = score_against(run_episode(corpus.world, "go to the hydrant behind the cone", policy, seed=0,
                                       max_steps=1), corpus.world)
    assert result.end_event == "gave_up" and reached(result) is False and result.decisions == 1


def test_eval_scores_a_generated_corpus_and_the_random_baseline(policy, corpus):
    results = evaluate([corpus], policy)
    stats = summary(results)
    assert stats["directions"] == 1 and stats["success_rate"] == 1.0
    assert results[0].error <= 1.5 and results[0].demo_length > 0
    rand = summary(random_destination(corpus, 1.5))
    assert rand["mean_error_m"] > 3 * stats["mean_error_m"]


def test_corpus_errors_name_the_field(tmp_path, corpus):
    world = corpus.path.parent / corpus.directions[0].id
    bad = {"world": str(world) + ".yaml", "directions": [{"text": "go to the cone", "path": ["g0_0", "nowhere"]}]}
    path = tmp_path / "bad.corpus.yaml"
    path.write_text(yaml.safe_dump(bad))
    with pytest.raises(CorpusError, match=r"directions\[0\]\.path\[1\].*nowhere"):
        load_corpus(path)
    path.write_text(json.dumps({"directions": []}))
    with pytest.raises(CorpusError, match="needs `world`"):
        load_corpus(path)


def test_without_the_language_prior_nothing_is_hypothesized(policy, corpus):
    """The --no-language-prior baseline: annotations only name the command (thesis Table 7.5)."""
    plain = run_episode(corpus.world, "go to the hydrant behind the cone", policy, seed=0, max_steps=1,
                        language_prior=False)
    prior = run_episode(corpus.world, "go to the hydrant behind the cone", policy, seed=0, max_steps=1)

    def hypothesized(result):
        d = result.steps[0].distribution
        return sum(n.status == "hypothesized" for p in d.particles for n in p.nodes)

    assert plain.steps[0].distribution.command_id == plain.command_id
    assert hypothesized(plain) == 0 < hypothesized(prior)


def test_an_observation_the_mapper_refuses_is_skipped_not_fatal(policy, monkeypatch):
    """A robot standing on an object reports a detection with no bearing; the mapper refuses
    it (contracts.md: bad input raises and changes nothing) and the episode carries on.
    (The shipped simulator never reports one, sensor.min_range; a robot whose camera does is
    simulated here by setting it to 0.)"""
    import copy

    from bridge.sim import robot as sim_robot
    from bridge.sim.world import load_world

    careless = copy.deepcopy(sim_robot.load_config())
    careless["sensor"]["min_range"] = 0.0
    monkeypatch.setattr(sim_robot, "load_config", lambda: careless)

    world = load_world({"name": "on-the-cone", "robot": {"x": 1.0, "y": 1.0, "theta": 0.0},
                        "sensor": {"range": 6.0, "fov_deg": 120},
                        "walls": [[[0.5, 0.5], [6.5, 0.5], [6.5, 3.5], [0.5, 3.5], [0.5, 0.5]]],
                        "objects": [{"id": "cone1", "label": "cone", "x": 3.0, "y": 1.0}],
                        "regions": [], "places": {"grid": 1.0}})
    on_cone = world.places.nearest(3.0, 1.0)

    def drive_onto_the_cone(decision, distribution, k, robot):
        if robot.place != on_cone:
            return next(i for i, c in enumerate(decision.candidates) if c.target == on_cone)
        return None

    result = run_episode(world, "go to the cone", policy, seed=0, max_steps=3, noise=False,
                         observer=drive_onto_the_cone)
    assert result.rejected and "detection" in result.rejected[0]
    assert result.decisions >= 2                      # it decided again after the refused observation


def test_a_stop_with_a_heading_turns_the_robot_in_place(policy, corpus):
    """"turn left" alone: the stop carries final_heading and the simulated robot turns to it."""
    import math

    from bridge.messages import SDC, Annotations, Parse

    world = corpus.world
    parse = Parse(command_id="turn", text="turn left", sdcs=[SDC(verb="turn", heading="left")],
                  annotations=Annotations(command_id="turn"))

    def stop_at_once(decision, distribution, k, robot):
        return next(i for i, c in enumerate(decision.candidates) if c.kind == "stop")

    result = run_episode(world, parse.text, policy, seed=0, parse=parse, observer=stop_at_once, noise=False)
    stop = result.steps[-1].action
    assert stop.kind == "stop" and stop.final_heading is not None
    expected = math.atan2(math.sin(world.robot[2] + math.pi / 2), math.cos(world.robot[2] + math.pi / 2))
    assert math.isclose(stop.final_heading, expected, abs_tol=1e-9)
    assert math.isclose(math.remainder(result.end_pose[2] - expected, 2 * math.pi), 0.0, abs_tol=1e-6)
    assert result.end_pose[:2] == pytest.approx(world.robot[:2]) and result.end_event == "arrived"
