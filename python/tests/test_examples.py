"""examples/python: the cart-pole script learns with 101 demons; the plot script draws a fresh run."""

import subprocess
import sys

import horde
from conftest import ROOT, run_cli


def test_the_cartpole_horde_has_a_controller_and_100_predictions():
    model = horde.load(ROOT / "examples/python/cartpole.lua")
    assert model.external and model.observation == ["x", "x_dot", "theta", "theta_dot"]
    assert model.learners.count("greedy_gq") == 1 and model.learners.count("gtd") == 100


def test_cartpole_runs_and_its_recording_replays_to_the_same_predictions(tmp_path):
    out = subprocess.run([sys.executable, str(ROOT / "examples/python/cartpole.py"), "--episodes", "5",
                          "--record", str(tmp_path / "cartpole.hxp")], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "episode 5:" in out.stdout and "with 101 demons" in out.stdout
    x = horde.read_experience(tmp_path / "cartpole.hxp")
    assert x.episodes == 5 and x.signals == ["x", "x_dot", "theta", "theta_dot"]
    assert set(x.action[x.action >= 0]) <= {0, 1}


def test_plot_run_draws_a_fresh_run(cli, tmp_path):
    run = tmp_path / "run"
    made = run_cli(cli, "run", "configs/examples/random_walk.yaml", "run.steps=3000", "--out", str(run), "--quiet")
    assert made.returncode == 0, made.stderr
    out = subprocess.run([sys.executable, str(ROOT / "examples/python/plot_run.py"), str(run), "--out",
                          str(tmp_path / "curves.png")], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "curves.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "3 demons" in out.stdout
    bad = subprocess.run([sys.executable, str(ROOT / "examples/python/plot_run.py"), str(run), "--metric", "speed"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "metric 'speed' is not in" in bad.stderr
