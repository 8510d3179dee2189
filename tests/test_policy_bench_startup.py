"""`langmap bench startup`: whole-process runs of the commands, their medians and costliest imports."""

import argparse
import json

from policy.experiments import startup


def parse(argv):
    parser = argparse.ArgumentParser()
    startup.configure(parser, "startup")
    return parser.parse_args(argv)


def test_say_and_help_are_timed_as_whole_processes(capsys):
    assert startup.run(parse(["--commands", "help,say", "--runs", "2", "--json"])) == 0
    out = json.loads(capsys.readouterr().out)
    rows = {r["command"]: r for r in out["rows"]}
    assert set(rows) == {"help", "say"}
    for r in rows.values():
        assert r["runs"] == 2 and 0 < r["min_s"] <= r["median_s"] <= r["max_s"]
        assert r["imports"] and all(isinstance(m, str) and s >= 0 for m, s in r["imports"])
    assert rows["say"]["target_s"] == 0.3 and isinstance(rows["say"]["met"], bool)
    assert rows["help"]["target_s"] is None and rows["help"]["met"] is None
    assert "bridge.messages" in [m for m, _ in rows["say"]["imports"]]    # say encodes a Command


def test_unknown_commands_are_refused_with_the_flag_named(capsys):
    assert startup.run(parse(["--commands", "help,fly"])) == 2
    assert "--commands" in capsys.readouterr().err
    assert startup.run(parse(["--runs", "0"])) == 2
    assert "--runs" in capsys.readouterr().err
