"""`langmap bench soak --places N`: a corridor of N objects, latency and memory at checkpoints."""

import argparse
import json

from mapper import bench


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


def test_nonpositive_sizes_are_refused(capsys):
    assert bench.run(parse(["--places", "0"])) == 2
    assert "--places" in capsys.readouterr().err
