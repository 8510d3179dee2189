import pytest

from bridge import keys


def test_keys_follow_the_design_table():
    assert keys.command() == "langmap/robot0/command"
    assert keys.language_parse("r2") == "langmap/r2/language/parse"
    assert keys.annotations("r2") == "langmap/r2/annotations"
    assert keys.observations("r2") == "langmap/r2/observations"
    assert keys.map_distribution("r2") == "langmap/r2/map/distribution"
    assert keys.map_compact("r2") == "langmap/r2/map/compact"
    assert keys.map_query("r2") == "langmap/r2/map"
    assert keys.policy_action("r2") == "langmap/r2/policy/action"
    assert keys.status("r2") == "langmap/r2/status"
    assert keys.errors("r2") == "langmap/r2/errors"
    assert keys.alive("r2", "mapper") == "langmap/r2/alive/mapper"
    assert keys.alive("r2") == "langmap/r2/alive/*"


@pytest.mark.parametrize("robot", ["", "a/b", "*", "r?x", "$r", "x" * 65, "robot 1"])
def test_robot_ids_cannot_escape_their_key_chunk(robot):
    with pytest.raises(ValueError, match="robot id"):
        keys.command(robot)
