"""`langmap follow` end to end over real in-process Zenoh: four peers on a private hub."""

import json

from bridge.cli import main
from bridge.sim import hydrant_cone
from bridge.sim.world import dump_world
from policy.follow import follow_world
from policy.story import reached, tell

TEXT = "go to the hydrant behind the cone"


def test_follow_reaches_the_hydrant_behind_the_cone_with_a_generous_range():
    world = hydrant_cone.generate("1H1C", seed=0, sensor_range=10.0, relation="behind")
    run, sim = follow_world(world, TEXT, seed=0, max_steps=30, timeout=60)
    story = "\n".join(tell(run))
    assert run.end_event == "arrived", story
    assert reached(run), story
    assert run.parse is not None and len(run.parse.sdcs) == 1
    assert run.steps[-1].action.kind == "stop" and run.sdcs_completed == 1
    assert run.end_pose == tuple(sim.robot.pose) and run.distance == sim.robot.distance > 0
    assert "saw a hydrant" in story


def test_follow_command_prints_json_and_rejects_bad_input(tmp_path, capsys):
    assert main(["follow", "--max-steps", "0", "--world", "w.yaml", TEXT]) == 2
    assert main(["follow", TEXT]) == 2  # neither --world nor --connect
    assert "--world FILE is required" in capsys.readouterr().err
    missing = tmp_path / "missing.yaml"
    assert main(["follow", "--world", str(missing), TEXT]) == 1
    assert "cannot read the world file" in capsys.readouterr().err

    path = tmp_path / "w.yaml"
    dump_world(hydrant_cone.generate("1H1C", seed=0, sensor_range=10.0, relation="behind").raw, path)
    assert main(["follow", "--world", str(path), "--json", "--max-steps", "30", "--timeout", "60", TEXT]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["reached"] is True and out["end"] == "arrived"
    assert out["decisions"] == len(out["actions"]) and out["actions"][-1]["kind"] == "stop"
