"""Shared fixtures of the horde package's tests: the repository root, the horde CLI, small configs."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIXTURES = pathlib.Path(__file__).resolve().parent / "fixtures"

# A point on a line moved by 3 actions (left, stay, right): signals x in [-1, 1] and v in
# [-0.1, 0.1]; the Greedy-GQ(λ) controller and two GTD(λ) predictions, one with a Lua cumulant.
EXTERNAL_CONFIG = """\
environment:
  type: external
  actions: 3
  signals: [{name: x, min: -1, max: 1}, {name: v, min: -0.1, max: 0.1}]
features:
  tiles: {type: tile_coder, signals: [x, v], resolution: 4, tilings: 4, memory: 4096}
policies:
  explore: {type: epsilon_greedy, demon: control, epsilon: 0.2}
  stay: {type: constant_action, action: 1}
  greedy: {type: greedy, demon: control}
demons:
  - name: control
    learner: {type: greedy_gq, alpha: 0.05, alpha_w: 0.0005}
    question: {target: greedy, gamma: 0.9, r: reward}
    answer: {behaviour: explore, features: tiles, lambda: 0.6}
  - name: x_soon
    learner: {type: gtd, alpha: 0.05, alpha_w: 0.0005}
    question: {target: stay, gamma: 0.8, r: {lua: "function(s) return s.x * 2 end"}}
    answer: {behaviour: explore, features: tiles, lambda: 0.5}
  - name: speed
    learner: {type: gtd, alpha: 0.05, alpha_w: 0.0005}
    question: {target: explore, gamma: 0.5, r: v}
    answer: {behaviour: explore, features: tiles, lambda: 0.5}
run: {seed: 3}
"""


class Line:
    """The environment of EXTERNAL_CONFIG in Python: episodes end at |x| >= 1 or after 60 steps."""

    def __init__(self):
        self.x, self.v, self.t = 0.0, 0.0, 0

    def reset(self):
        self.x, self.v, self.t = 0.0, 0.0, 0
        return [self.x, self.v]

    def step(self, action):
        self.v = max(-0.1, min(0.1, self.v + 0.02 * (action - 1)))
        self.x += self.v
        self.t += 1
        terminal = abs(self.x) >= 1
        reward = 1.0 if self.x >= 1 else -0.01
        return [max(-1.0, min(1.0, self.x)), self.v], reward, terminal, self.t >= 60 and not terminal


def drive(h, steps, on_step=None):
    """Feeds h `steps` transitions of Line; calls on_step(h) after each."""
    env = Line()
    a = h.start(env.reset())
    for _ in range(steps):
        obs, reward, terminal, truncated = env.step(a)
        a = h.step(obs, reward=reward, terminal=terminal, truncated=truncated)
        if on_step:
            on_step(h)
        if a < 0:
            a = h.start(env.reset())


@pytest.fixture
def cli():
    """The horde program of this build (ctest passes HORDE_CLI)."""
    path = os.environ.get("HORDE_CLI", str(ROOT / "build" / "apps" / "horde"))
    if not os.path.exists(path):
        pytest.skip("the horde program is not built")
    return path


def run_cli(cli, *args, cwd=ROOT):
    return subprocess.run([cli, *args], cwd=cwd, capture_output=True, text=True)
