"""`langmap follow` and `langmap demo` end to end over real in-process Zenoh: four peers on a private hub."""

import io

from bridge.cli import main
from bridge.messages import Question, QuestionOption
from bridge.sim.answering import Oracle
from bridge.sim.worlds import hydrant_cone
from policy.runs.follow import ask_the_terminal, follow_world
from policy.runs.picture import draw_run, path_by_sdc, path_length
from policy.runs.record import reached
from policy.runs.story import tell

TEXT = "go to the hydrant behind the cone"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def test_follow_reaches_the_hydrant_behind_the_cone_with_a_generous_range(tmp_path):
    world = hydrant_cone.generate("1H1C", seed=0, sensor_range=10.0, relation="behind")
    run, sim = follow_world(world, TEXT, seed=0, max_steps=30, timeout=60)
    story = "\n".join(tell(run))
    assert run.end_event == "arrived", story
    assert reached(run), story
    assert run.parse is not None and len(run.parse.sdcs) == 1
    assert run.steps[-1].action.kind == "stop" and run.sdcs_completed == 1
    assert run.end_pose == tuple(sim.robot.pose) and run.distance == sim.robot.distance > 0
    assert "saw a hydrant" in story
    points, _ = path_by_sdc(run, world)
    assert points[-1] == tuple(sim.robot.pose[:2])  # the path the actions name is the one the robot drove
    assert abs(path_length(points) - sim.robot.distance) < 1e-6
    draw_run(world, run, tmp_path / "run.png")
    assert (tmp_path / "run.png").read_bytes().startswith(PNG_MAGIC)


def test_follow_refuses_bad_input_with_a_clear_message(tmp_path, capsys):
    assert main(["follow", "--max-steps", "0", "--world", "w.yaml", TEXT]) == 2
    assert main(["follow", TEXT]) == 2  # neither --world nor --connect
    assert "--world FILE is required" in capsys.readouterr().err
    assert main(["follow", "--world", str(tmp_path / "missing.yaml"), TEXT]) == 1
    assert "cannot read the world file" in capsys.readouterr().err
    assert main(["follow", "--world", "w.yaml", "--oracle", TEXT]) == 2      # the oracle answers only with --ask
    assert "needs --ask and --world" in capsys.readouterr().err


def test_follow_with_ask_puts_the_answer_it_is_given_and_the_run_keeps_question_and_answer():
    world = hydrant_cone.generate("2H1C", seed=3, sensor_range=3.0)   # its first hydrant in sight is not the goal
    oracle, asked = Oracle(world), []

    def answerer(question):
        asked.append(question)
        return oracle(question)

    run, sim = follow_world(world, "go to the hydrant", seed=3, max_steps=40, timeout=120, answerer=answerer)
    assert asked and run.questions == asked and all(q.command_id == run.command_id for q in asked)
    picked = {o.label for o in asked[0].options if o.description == oracle(asked[0])}
    assert run.answers[:1] == sorted(picked)             # the policy took the answer put on the wire
    assert run.end_event == "arrived" and reached(run), "\n".join(tell(run))


def test_the_terminal_answers_with_a_number_or_words_and_an_empty_line_is_no_answer():
    question = Question(command_id="c", question_id="q1", text="Which hydrant?", options=[
        QuestionOption(label="on your left", description="the hydrant on your left", node_ids=["n1"], at=(1.0, 2.0)),
        QuestionOption(label="another one", description="another hydrant, not seen yet", node_ids=[], at=None)])
    out = io.StringIO()
    assert ask_the_terminal(question, io.StringIO("2\n"), out) == "another hydrant, not seen yet"
    assert "Which hydrant?" in out.getvalue() and "1. the hydrant on your left" in out.getvalue()
    assert ask_the_terminal(question, io.StringIO("the left one\n"), out) == "the left one"
    assert ask_the_terminal(question, io.StringIO("7\n"), out) == "7"        # no such option: said as words
    assert ask_the_terminal(question, io.StringIO("\n"), out) is None
    assert ask_the_terminal(question, io.StringIO(""), out) is None           # end of input


def test_demo_follows_the_direction_and_writes_its_picture(tmp_path, capsys):
    out = tmp_path / "demo.png"
    assert main(["demo", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert 'Direction: "go to the hydrant behind the cone"' in printed
    assert "The hydrant was REACHED" in printed or "The hydrant was NOT reached" in printed
    assert out.read_bytes().startswith(PNG_MAGIC)
