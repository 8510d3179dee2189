"""`langmap bench soak --places N`: a corridor of N objects, latency and memory at checkpoints."""

import argparse
import json

from mapper import bench
from mapper.core import Mapper
from mapper.scripted import ScriptedRobot


def parse(argv):
    parser = argparse.ArgumentParser()
    bench.configure(parser, "soak")
    args = parser.parse_args(argv)
    args.command = "bench soak"
    return args


def test_a_longer_corridor_is_driven_and_reported(capsys):
    assert bench.run(parse(["--places", "40", "--observations", "60", "--particles", "2", "--json"])) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["places"] == 40 and [r["observations"] for r in out["rows"]] == [60]
    row = out["rows"][0]
    assert row["rss_mb"] > 0 and 0 < row["p50_ms"] <= row["p95_ms"]
    assert 1 < row["poses"] < 60       # keyframes: fewer poses than observations on the way back
    assert 1 <= row["tracks"] <= 2     # particles share a Track until their associations differ


def test_nonpositive_sizes_are_refused(capsys):
    assert bench.run(parse(["--places", "0"])) == 2
    assert "--places" in capsys.readouterr().err


def test_an_object_under_the_scripted_robot_is_not_reported_and_the_fold_takes_the_rest():
    # a dense corridor puts objects on the robot's line: one under it has no bearing, and a
    # detection of it would be refused by the mapper as the simulator's camera never sends it
    robot = ScriptedRobot([("cone", 0.02, 0.0), ("cone", 0.2, 0.1), ("hydrant", 2.0, 0.5)])
    obs = robot.move((0.0, 0.0, 0.0))
    assert [d.label for d in obs.detections] == ["hydrant"]
    Mapper({"particles": 2}, seed=0).fold_observation(obs)


def test_the_heap_a_fold_freed_goes_back_to_the_os():
    """glibc keeps freed small blocks mapped; the mapper trims after every update
    (core.release_freed_memory), so resident memory follows what is live, not its high-water mark."""
    import pytest

    from mapper import core

    if core._MALLOC_TRIM is None:
        pytest.skip("not glibc: nothing to trim")
    blocks = [bytearray(1000) for _ in range(100_000)]    # ~100 MB of blocks below glibc's mmap threshold
    keep = blocks[-1]                                      # the last one pins the top of the heap
    del blocks
    before = bench.rss_mb()
    core.release_freed_memory()
    assert bench.rss_mb() < before - 50
    assert len(keep) == 1000
