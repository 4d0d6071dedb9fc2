"""horde.load: compiled models from paths and text, and every bad input as a located ConfigError."""

import subprocess

import pytest

import horde
from conftest import EXTERNAL_CONFIG, ROOT, run_cli


def test_a_shipped_config_loads_with_its_names():
    model = horde.load(ROOT / "configs/examples/random_walk.yaml")
    assert model.environment == "random_walk"
    assert model.observation == ["state"]
    assert model.actions == 2
    assert model.demons == ["v_target", "q_target", "v_behaviour"]
    assert model.learners == ["gtd", "gq", "td"]
    assert model.run["steps"] == 320000 and model.run["seed"] == 1
    assert not model.external


def test_overrides_apply_as_on_the_command_line():
    model = horde.load(ROOT / "configs/examples/random_walk.yaml", ["run.seed=7", "~demons.q_target"])
    assert model.run["seed"] == 7
    assert model.demons == ["v_target", "v_behaviour"]


def test_overrides_given_as_one_string_are_refused():
    with pytest.raises(TypeError, match="overrides: expected a list of 'key=value' strings, got the string 'run.seed=7'"):
        horde.load(ROOT / "configs/examples/random_walk.yaml", "run.seed=7")


def test_text_loads_and_declares_the_external_signals_with_ranges():
    model = horde.load(EXTERNAL_CONFIG, name="line.yaml")
    assert model.external and model.environment == "external"
    assert model.observation == ["x", "v"]
    assert model.ranges == [(-1.0, 1.0), (-0.1, 0.1)]
    assert model.actions == 3
    assert model.demons == ["control", "x_soon", "speed"]


def test_check_is_the_report_of_horde_check(cli):
    path = ROOT / "configs/examples/mountain_car.yaml"
    out = run_cli(cli, "check", str(path))
    assert out.returncode == 0
    assert horde.load(str(path)).check() == out.stdout


def test_an_unknown_key_is_located_in_the_text():
    text = EXTERNAL_CONFIG.replace("  actions: 3\n", "  actons: 3\n")
    with pytest.raises(horde.ConfigError) as e:
        horde.load(text, name="line.yaml")
    first = e.value.diagnostics[0]
    assert first["location"] == "line.yaml:3:3"
    assert (first["file"], first["line"], first["column"]) == ("line.yaml", 3, 3)
    assert "actons" in first["text"] and "did you mean 'actions'" in first["text"]
    assert str(e.value).startswith("line.yaml:3:3: error: ")


def test_every_problem_of_a_file_is_reported_with_its_line(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(EXTERNAL_CONFIG.replace("gamma: 0.8", "gamma: 1.8").replace("r: v}", "r: speed_of_light}"))
    with pytest.raises(horde.ConfigError) as e:
        horde.load(path)
    locations = [d["location"] for d in e.value.diagnostics]
    assert len(locations) == 2
    assert all(loc.startswith(f"{path}:") for loc in locations)
    assert {d["line"] for d in e.value.diagnostics} == {18, 22}
    assert "2 errors" in str(e.value)


def test_a_range_without_its_max_is_located_at_the_environment():
    text = EXTERNAL_CONFIG.replace("{name: v, min: -0.1, max: 0.1}", "{name: v, min: -0.1}")
    with pytest.raises(horde.ConfigError) as e:
        horde.load(text, name="line.yaml")
    assert e.value.diagnostics[0]["location"].startswith("line.yaml:2:")
    assert "'v': give both min and max, or neither" in str(e.value)


def test_an_empty_range_and_a_repeated_name_are_refused():
    for bad, message in [("{name: v, min: 0.1, max: -0.1}", "'v': min 0.1"),
                         ("{name: x, min: -0.1, max: 0.1}", "x")]:
        with pytest.raises(horde.ConfigError) as e:
            horde.load(EXTERNAL_CONFIG.replace("{name: v, min: -0.1, max: 0.1}", bad), name="line.yaml")
        assert e.value.diagnostics[0]["location"].startswith("line.yaml:2:")
        assert message in str(e.value)


def test_a_bad_override_is_located_at_the_override():
    with pytest.raises(horde.ConfigError) as e:
        horde.load(ROOT / "configs/examples/random_walk.yaml", ["run.sed=3"])
    assert "override #1" in e.value.diagnostics[0]["location"]


def test_a_missing_file_is_a_config_error(tmp_path):
    with pytest.raises(horde.ConfigError) as e:
        horde.load(tmp_path / "absent.yaml")
    assert "absent.yaml" in str(e.value)


def test_a_config_without_demons_cannot_make_a_python_horde():
    with pytest.raises(horde.ConfigError, match="plays on its own"):
        horde.load(ROOT / "configs/soccer/hand_tuned_3v3.yaml")


def test_the_horde_cli_cannot_run_an_external_environment(cli, tmp_path):
    path = tmp_path / "line.yaml"
    path.write_text(EXTERNAL_CONFIG)
    out = run_cli(cli, "run", str(path), "run.steps=10", "--out", str(tmp_path / "run"), "--quiet")
    assert out.returncode == 2
    assert "driven from outside" in out.stderr
    assert not (tmp_path / "run").exists()  # bad input makes no run folder
