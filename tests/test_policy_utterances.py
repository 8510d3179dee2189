"""What a later utterance changes for the policy: the clause it describes, stop, go back (thesis §9.3)."""

import math

import language
from bridge.messages import Action, MapDistribution, Particle, PlaceNode, Places, RobotEstimate
from bridge.sim.corrections import correction
from bridge.sim.worlds import hydrant_cone
from language.utterance import Running, read_utterance
from policy.experiments.corrections import CONDITIONS, correction_rows, format_rows
from policy.utterances import amended, back, halt


def test_an_addition_about_the_clause_landmark_gives_it_the_navigation_landmark():
    command = language.read("go to the kitchen then turn left", "c1")
    addition = read_utterance("the kitchen is down the hall on the left", Running(command))
    sdcs = amended(command.sdcs, 0, addition)
    assert (sdcs[0].landmark, sdcs[0].nav_relation, sdcs[0].nav_landmark, sdcs[0].side) == \
        ("kitchen", "down", "hall", "left")
    assert sdcs[1] == command.sdcs[1] and command.sdcs[0].nav_landmark is None   # the command itself is kept
    other = read_utterance("the cone is behind the bench", Running(command))
    assert amended(command.sdcs, 0, other) == command.sdcs                        # about another thing: map only


def distribution(visited: str) -> MapDistribution:
    places = Places(visited=visited, nodes=[PlaceNode("a", 0, 0), PlaceNode("b", 1, 0), PlaceNode("c", 2, 0)],
                    edges=[("a", "b"), ("b", "c")])
    return MapDistribution(seq=1, observation_seq=3, stamp=0.0, ess=1.0, robot=RobotEstimate(2.0, 0.0, 0.0),
                           places=places, particles=[Particle(weight=1.0)], command_id="c1")


def test_go_back_returns_to_the_last_place_decided_at_and_stop_stays():
    action = back("c1", 0, distribution("c"), ["a", "c", "c"])
    assert (action.kind, action.target, action.path) == ("backtrack", "a", ["c", "b", "a"])
    assert back("c1", 0, distribution("a"), ["a"]) is None                 # nowhere to go back to
    assert halt("c1", 2).kind == "stop" and halt("c1", 2).sdc_index == 2


def test_the_scripted_person_corrects_only_a_heading_for_the_wrong_object():
    world = hydrant_cone.generate("2H1C", seed=3, sensor_range=3.0)
    goal = next(o for o in world.objects if o.id == world.goal.object)
    wrong = next(o for o in world.objects if o.label == "hydrant" and o.id != goal.id)

    def place_near(o, distance=0.0):
        return min(world.places.nodes, key=lambda p: abs(math.dist(world.places.nodes[p], (o.x, o.y)) - distance))

    stop = Action(command_id="c1", sdc_index=0, kind="stop")
    assert correction(world, stop, place_near(wrong)) == "not that one"
    assert correction(world, stop, place_near(wrong), name_label=True) == "the other hydrant"
    assert correction(world, stop, place_near(goal)) is None
    move = Action(command_id="c1", sdc_index=0, kind="explore", target=place_near(wrong))
    assert correction(world, move, place_near(wrong, 2.0)) == "not that one"     # in sight, going for it
    assert correction(world, move, world.start_place) is None                    # exploring near it, unseen
    assert math.dist(world.places.nodes[world.start_place], (wrong.x, wrong.y)) > world.sensor.range


def test_the_correction_rows_compare_three_conditions_on_the_same_worlds():
    rows = correction_rows(runs=4, seed=3, jobs=1)
    assert [r["condition"] for r in rows] == list(CONDITIONS)
    assert len({r["runs"] for r in rows}) == 1 and rows[0]["runs"] >= 1     # world 3 heads wrong first
    assert rows[0]["said"] is None and rows[1]["said"] == "not that one"
    assert rows[1]["success"] > rows[0]["success"]
    assert "corrected once" in format_rows(rows)


def test_bench_dialogue_prints_the_corrections_beside_the_questions(capsys):
    from bridge.cli import main

    assert main(["bench", "dialogue", "--runs", "1", "--jobs", "1", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "2H1C null" in out and "questions" in out.lower()
    assert "had a wrong heading, corrected once with 'not that one'" in out
    assert all(condition in out for condition in CONDITIONS)
