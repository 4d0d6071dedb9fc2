"""Python as the stream: an external environment stepped from Python learns exactly what the
replay environment learns from the same recorded stream, bit for bit, Lua cumulant included."""

import numpy as np
import pytest

import horde
from conftest import EXTERNAL_CONFIG, Line, drive

STEPS = 600


def external_run(tmp_path, threads=1):
    """Drives the Line environment from Python, recording every time step; returns the per-step arrays."""
    model = horde.load(EXTERNAL_CONFIG, name="line.yaml")
    h = horde.Horde(model, threads=threads, record=str(tmp_path / "line.hxp"))
    rows = []
    drive(h, STEPS, lambda h: rows.append((h.predictions.copy(), h.td_errors.copy(), h.ude.copy())))
    h.flush()
    return h, rows


def test_external_stepping_equals_the_replay_of_its_recording_bit_for_bit(tmp_path):
    h, rows = external_run(tmp_path)
    replay = horde.load(EXTERNAL_CONFIG, ["~environment", f"+environment={{type: replay, file: {tmp_path}/line.hxp}}"],
                        name="line.yaml")
    assert replay.environment == "replay"
    r = horde.Horde(replay)
    for k, (prediction, delta, ude) in enumerate(rows):
        assert r.run(steps=1) == 1
        assert np.array_equal(r.predictions, prediction), f"step {k + 1}"
        assert np.array_equal(r.td_errors, delta), f"step {k + 1}"
        assert np.array_equal(r.ude, ude), f"step {k + 1}"
    assert np.array_equal(r.weights("control"), h.weights("control"))
    assert np.array_equal(r.weights("x_soon"), h.weights("x_soon"))
    assert r.episodes == h.episodes > 3
    assert not np.all(rows[-1][0] == 0)  # the demons learned something


def test_thread_count_does_not_change_the_numbers(tmp_path):
    (tmp_path / "one").mkdir()
    (tmp_path / "two").mkdir()
    _, one = external_run(tmp_path / "one", threads=1)
    _, two = external_run(tmp_path / "two", threads=2)
    assert all(np.array_equal(a[0], b[0]) for a, b in zip(one, two))


def test_the_lua_cumulant_runs_each_step():
    model = horde.load(EXTERNAL_CONFIG, name="line.yaml")
    h = horde.Horde(model)
    h.start([0.25, 0.0])
    h.step([0.5, 0.05], reward=-0.01)
    values = dict(zip(model.signals, h.signals))
    assert values["x"] == 0.5 and values["v"] == 0.05 and values["reward"] == -0.01
    assert values["demons.x_soon.question.r"] == 1.0  # the Lua cumulant s.x * 2


def test_python_written_experience_is_the_recorded_file_byte_for_byte(tmp_path):
    model = horde.load(EXTERNAL_CONFIG, name="line.yaml")
    h = horde.Horde(model, record=str(tmp_path / "recorded.hxp"))
    env = Line()
    types, rewards, discounts, observations, actions, probabilities = [], [], [], [], [], []

    def log(step_type, obs, reward, discount, action, probability):
        types.append(step_type)
        rewards.append(reward)
        discounts.append(discount)
        observations.append(obs)
        actions.append(action)
        probabilities.append(probability)

    obs = env.reset()
    a = h.start(obs)
    log(0, obs, 0.0, 1.0, a, h.behaviour_probability())
    for _ in range(200):
        obs, reward, terminal, truncated = env.step(a)
        a = h.step(obs, reward=reward, terminal=terminal, truncated=truncated)
        ended = a < 0
        log(2 if ended else 1, obs, reward, 0.0 if terminal else 1.0, max(a, 0), h.behaviour_probability())
        if ended:
            obs = env.reset()
            a = h.start(obs)
            log(0, obs, 0.0, 1.0, a, h.behaviour_probability())
    h.flush()
    horde.write_experience(tmp_path / "written.hxp", model.observation, model.actions, types, rewards, discounts,
                           observations, actions, probabilities, ranges=model.ranges)
    assert (tmp_path / "written.hxp").read_bytes() == (tmp_path / "recorded.hxp").read_bytes()


def test_misuse_is_refused_with_a_clear_message():
    model = horde.load(EXTERNAL_CONFIG, name="line.yaml")
    h = horde.Horde(model)
    with pytest.raises(RuntimeError, match="call start"):
        h.step([0.0, 0.0], reward=1.0)
    with pytest.raises(ValueError, match="a time step of 3 signals, the model was compiled for 2"):
        h.start([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="flat vector"):
        h.start([[0.0, 0.0]])
    h.start(np.zeros(2))
    with pytest.raises(ValueError, match="terminal=True with discount"):
        h.step([0.0, 0.0], reward=0.0, terminal=True, discount=0.5)
    with pytest.raises(RuntimeError, match="environment is external"):
        h.run(steps=10)
    builtin = horde.Horde(horde.load("configs/examples/random_walk.yaml"))
    with pytest.raises(RuntimeError, match="steps its own 'random_walk' environment"):
        builtin.start([3.0])


def test_a_truncated_step_closes_the_episode_without_terminal():
    h = horde.Horde(horde.load(EXTERNAL_CONFIG, name="line.yaml"))
    h.start([0.0, 0.0])
    assert h.step([0.1, 0.0], reward=0.0, truncated=True) == -1
    assert not h.in_episode and h.episodes == 1
    assert h.start([0.0, 0.0]) in (0, 1, 2)


class GymLine:
    """Line with the Gymnasium API: reset() -> (obs, info), step() -> 5-tuple, float32 observations."""

    def __init__(self):
        self.line = Line()

    def reset(self, seed=None):
        return np.asarray(self.line.reset(), dtype=np.float32), {}

    def step(self, action):
        obs, reward, terminal, truncated = self.line.step(action)
        return np.asarray(obs, dtype=np.float32), reward, terminal, truncated, {}


def test_drive_plays_a_gymnasium_style_env_as_the_manual_loop_does():
    model = horde.load(EXTERNAL_CONFIG, name="line.yaml")
    by_hand = horde.Horde(model)
    env = GymLine()
    lengths = []
    for _ in range(4):
        obs, _ = env.reset()
        a = by_hand.start(obs.astype(np.float64))
        steps = 0
        while a >= 0:
            obs, reward, terminated, truncated, _ = env.step(a)
            a = by_hand.step(obs.astype(np.float64), reward=reward, terminal=terminated, truncated=truncated)
            steps += 1
        lengths.append(steps)
    driven = horde.Horde(model)
    results = horde.drive(driven, GymLine(), episodes=4)
    assert [steps for steps, _ in results] == lengths
    assert driven.episodes == 4 and np.array_equal(driven.predictions, by_hand.predictions)
    assert all(steps <= 60 for steps in lengths)


def test_divergence_raises_naming_the_demon_and_its_line():
    h = horde.Horde(horde.load("configs/examples/baird.yaml"))
    with pytest.raises(horde.DivergenceError, match=r"demon 'semi_gradient_td' \(declared at "
                                                    r"configs/examples/baird.yaml:32:5\) diverged at step"):
        h.run(steps=100000)
