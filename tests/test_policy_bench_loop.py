"""`langmap bench loop` on a tiny configuration: every stage, floor and ratio is reported, and
the decisions it timed are the ones `Policy.decide` makes on the same distributions."""

import argparse
import json

from policy.experiments import loop as bench_loop
from policy.decision import Policy

TINY = ["--particles", "2,4", "--places", "50", "--steps", "2", "--floor-updates", "2"]


def parse(argv):
    parser = argparse.ArgumentParser()
    bench_loop.configure(parser, "loop")
    return parser.parse_args(argv)


def test_json_has_every_stage_floor_ratio_and_exponent(capsys):
    assert bench_loop.run(parse([*TINY, "--json"])) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["schema"] == "langmap.bench.loop/1"
    assert [r["particles"] for r in out["rows"]] == [2, 4]
    for row in out["rows"]:
        assert row["places"] > 0 and row["actions"] > 0
        for stage in bench_loop.STAGES:
            s = row["stages"][stage]
            assert s["n"] >= 1 and 0 < s["p50_ms"] <= s["p95_ms"], (stage, s)
        assert row["stages"]["step"]["n"] == 2
        for floor in ("bare_gtsam", "empty_query", "matmul"):
            assert row["floors"][floor]["n"] >= 1 and row["floors"][floor]["p50_ms"] > 0, floor
        for stage in ("mapper_update", "map_query", "enumeration", "features", "cost"):
            assert row["ratio_to_floor_p50"][stage] > 0, stage
        assert row["wire_bytes_per_particle"] > 0
    scaling = out["scaling"]
    assert isinstance(scaling["step_exponent_in_particles"]["50"], float)
    assert scaling["step_exponent_in_places"]["2"] is None     # one world: no fit in places
    assert scaling["heap_kb_per_particle"]["50"] > 0


def test_timed_decisions_are_the_policys():
    result = bench_loop.measure(parse(TINY), keep_decisions=True)
    decisions = [d for row in result["_raw"] for d in row.decisions]
    assert len(decisions) == 4
    policy, command = Policy(), None
    for sdcs, k, dist, action in decisions:
        if dist.command_id != command:
            policy.reset()
            command = dist.command_id
        assert policy.decide(sdcs, k, dist) == action


def test_bad_lists_are_refused_with_the_flag_named(capsys):
    assert bench_loop.run(parse(["--particles", "10,x"])) == 2
    assert "--particles" in capsys.readouterr().err
    assert bench_loop.run(parse(["--places", "0"])) == 2
    assert "--places" in capsys.readouterr().err


def test_any_world_file_gets_the_same_stage_table(capsys):
    world = "configs/worlds/office_kitchen.yaml"
    assert bench_loop.run(parse(["--world", world, "--particles", "3", "--steps", "2", "--floor-updates", "2",
                                 "--json"])) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["world"] == world and len(out["rows"]) == 1
    row = out["rows"][0]
    assert row["particles"] == 3 and row["places"] > 0 and row["stages"]["step"]["n"] == 2
    assert row["floors"]["bare_gtsam"]["n"] >= 1 and row["ratio_to_floor_p50"]["mapper_update"] > 0


def test_world_directions_name_what_the_world_holds():
    from bridge.sim.world import load_world
    world = load_world("configs/worlds/office_kitchen.yaml")
    texts = bench_loop.world_directions(world, seed=0)
    labels = {o.label for o in world.objects} | {r.label for r in world.regions}
    assert texts and all(t == world.command or t.removeprefix("go to the ") in labels for t in texts)
    assert texts == bench_loop.world_directions(world, seed=0)


def test_a_bad_world_file_is_refused_with_the_flag_named(capsys, tmp_path):
    assert bench_loop.run(parse(["--world", str(tmp_path / "missing.yaml")])) == 2
    assert "--world" in capsys.readouterr().err
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nrobot: {x: 0}\n")
    assert bench_loop.run(parse(["--world", str(bad)])) == 2
    assert "--world" in capsys.readouterr().err
