"""scripts/role_effects.py on a hand-made recording: the decisions grouped by advised and taken
role, means and intervals computed by hand, the episode boundaries respected, the role names in
the action order of soccer/roles.h, and bad input refused with exit status 2 and a message."""
import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
SCRIPT = os.path.join(ROOT, "scripts", "role_effects.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
import role_effects  # noqa: E402
from horde.experience import write_experience  # noqa: E402

SIGNALS = ["hb", "ball_dx", "goal_for", "goal_against", "game", "hand_tuned_role"]
ST, WM, BM = 4, 8, 11


def record(path, steps):
    """steps: (type, ball_dx, goal_for, goal_against, advised, action) per record, game 0."""
    obs = np.array([[1.0, dx, gf, ga, 0, adv] for _, dx, gf, ga, adv, _ in steps])
    kind = np.array([s[0] for s in steps], dtype=np.uint8)
    action = np.array([s[5] for s in steps], dtype=np.int64)
    prob = np.where(action >= 0, 1.0, np.nan)
    write_experience(path, SIGNALS, 12, kind, np.zeros(len(steps)), np.ones(len(steps)), obs, action, prob)


@pytest.fixture
def run(tmp_path):
    # Agent 1: advised ST three times, took ST, WM, WM; the outcomes (next record's ball_dx) are
    # +1, +2 and +4; a goal for us closes the third interval. A new episode starts after the
    # last record, so the last record's action-less step closes nothing.
    record(str(tmp_path / "experience_agent1.hxp"), [
        (0, 0, 0, 0, ST, ST), (1, 1, 0, 0, ST, WM), (1, 2, 0, 0, ST, WM), (2, 4, 1, 0, ST, -1),
        (0, 9, 0, 0, BM, BM), (2, -3, 0, 1, BM, -1)])
    # Agent 2: advised ST, took ST: outcome +3.
    record(str(tmp_path / "experience_agent2.hxp"), [(0, 0, 0, 0, ST, ST), (2, 3, 0, 0, ST, -1)])
    return str(tmp_path)


def test_role_names_follow_the_action_order_of_the_simulator():
    src = open(os.path.join(ROOT, "soccer", "roles.h")).read()
    body = re.search(r"kChoosable = \{(.*?)\};", src, re.S).group(1)
    assert role_effects.ROLE_NAMES == re.findall(r"Role::k(\w+)", body)


def test_decisions_are_grouped_by_advice_and_action_with_hand_computed_means(run, capsys):
    assert role_effects.main([run]) == 0
    out = capsys.readouterr().out
    assert out.startswith(f"5 decisions of 2 agents in {run}")
    # ST advised, ST taken: +1 (agent 1) and +3 (agent 2): mean 2, sd sqrt(2), 95 %: 1.96 sqrt(2)/sqrt(2).
    assert "| ST | ST | 2 | +2.000 | ± 1.960 |  |" in out
    # ST advised, WM taken: +2 and +4: mean 3, the same interval; difference 1 ± 1.96 sqrt(2).
    assert f"| ST | WM | 2 | +3.000 | ± 1.960 | +1.000 ± {1.96 * math.sqrt(2):.3f} |" in out
    # BM advised once: one value has no interval.
    assert "| BM | BM | 1 | -3.000 | ± inf |  |" in out
    assert out.index("| ST | WM") < out.index("| ST | ST")  # best mean first


def test_goal_outcome_counts_the_goal_of_the_closed_interval(run, capsys):
    assert role_effects.main([run, "--signal", "goal"]) == 0
    out = capsys.readouterr().out
    assert "| ST | WM | 2 | +0.500 |" in out  # 0 and +1
    assert "| BM | BM | 1 | -1.000 |" in out


def test_bad_input_exits_2_with_a_message(tmp_path):
    def fails(*args):
        r = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)
        assert r.returncode == 2, r.stdout + r.stderr
        return r.stderr

    assert "no experience_agent*.hxp (run the series with run.record.trajectory=true)" in fails(str(tmp_path))
    assert "--signal speed: expected one of ball_dx, goal, reward" in fails(str(tmp_path), "--signal", "speed")
    (tmp_path / "experience_agent1.hxp").write_bytes(b"not a recording")
    assert "experience_agent1.hxp: byte 0" in fails(str(tmp_path))
    other = tmp_path / "other"
    other.mkdir()
    write_experience(str(other / "experience_agent1.hxp"), ["x"], 2, np.array([0, 2], dtype=np.uint8), np.zeros(2),
                     np.ones(2), np.zeros((2, 1)), np.array([0, -1]), np.array([1.0, np.nan]))
    assert "experience_agent1.hxp: no signal hand_tuned_role, game" in fails(str(other))
