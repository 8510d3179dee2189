"""The one configs directory, YAML loader and merge that every package's loader builds on."""

import pytest

from bridge.config import config_path, load_yaml, merged


def test_config_path_finds_shipped_files_and_names_a_missing_one():
    assert config_path("sim.yaml").is_file()
    assert config_path("worlds", "office-floor").is_dir()
    with pytest.raises(FileNotFoundError, match="no worlds/nowhere.yaml in the configs directory"):
        config_path("worlds", "nowhere.yaml")


def test_load_yaml_wants_a_mapping(tmp_path):
    (tmp_path / "empty.yaml").write_text("")
    (tmp_path / "list.yaml").write_text("- a\n- b\n")
    assert load_yaml(tmp_path / "empty.yaml") == {}
    with pytest.raises(ValueError, match=r"list.yaml: expected a mapping at the top level, found list"):
        load_yaml(tmp_path / "list.yaml")


def test_merged_replaces_recursively_and_shares_nothing():
    base = {"noise": {"range": 0.1, "bearing": 0.02}, "ids": [1, 2], "speed": 1.0}
    override = {"noise": {"range": 0.3}, "ids": [3], "new": {"k": 1}}
    out = merged(base, override)
    assert out == {"noise": {"range": 0.3, "bearing": 0.02}, "ids": [3], "speed": 1.0, "new": {"k": 1}}
    out["noise"]["bearing"] = 9
    out["new"]["k"] = 9
    assert base["noise"]["bearing"] == 0.02 and override["new"]["k"] == 1
    assert merged(base, None) == base
