"""save/load through the checkpoint format: a restored Horde continues exactly as the original."""

import numpy as np
import pytest

import horde
from conftest import EXTERNAL_CONFIG, ROOT, Line


def test_a_builtin_run_resumes_bit_identically(tmp_path):
    model = horde.load(ROOT / "configs/examples/random_walk.yaml")
    h = horde.Horde(model, seed=5)
    h.run(steps=3000)
    h.save(tmp_path / "rw.ckpt")
    h.run(steps=2000)
    for restored in (horde.Horde.load(tmp_path / "rw.ckpt", model), horde.Horde.load(tmp_path / "rw.ckpt")):
        assert restored.steps == 3000 and restored.seed == 5
        restored.run(steps=2000)
        assert np.array_equal(restored.predictions, h.predictions)
        assert np.array_equal(restored.weights("q_target"), h.weights("q_target"))
        assert restored.episodes == h.episodes


def test_an_external_run_resumes_bit_identically(tmp_path):
    model = horde.load(EXTERNAL_CONFIG, name="line.yaml")
    h = horde.Horde(model)
    env = Line()
    a = h.start(env.reset())
    stream = []
    for k in range(400):
        obs, reward, terminal, truncated = env.step(a)
        stream.append((obs, reward, terminal, truncated))
        a = h.step(obs, reward=reward, terminal=terminal, truncated=truncated)
        if a < 0:
            a = h.start(env.reset())
        if k == 199:
            h.save(str(tmp_path / "line.ckpt"))
            resume_action = a
    restored = horde.Horde.load(str(tmp_path / "line.ckpt"), model, threads=2)
    assert restored.action() == resume_action
    for obs, reward, terminal, truncated in stream[200:]:
        b = restored.step(obs, reward=reward, terminal=terminal, truncated=truncated)
        if b < 0:
            restored.start(Line().reset())
    assert np.array_equal(restored.predictions, h.predictions)
    assert np.array_equal(restored.weights("control"), h.weights("control"))


def test_a_checkpoint_of_another_config_is_refused(tmp_path):
    h = horde.Horde(horde.load(ROOT / "configs/examples/random_walk.yaml"))
    h.run(steps=10)
    h.save(tmp_path / "rw.ckpt")
    other = horde.load(ROOT / "configs/examples/random_walk.yaml", ["demons.v_target.learner.alpha=0.01"])
    with pytest.raises(horde.CheckpointError, match="rw.ckpt"):
        horde.Horde.load(tmp_path / "rw.ckpt", other)
    (tmp_path / "cut.ckpt").write_bytes((tmp_path / "rw.ckpt").read_bytes()[:100])
    with pytest.raises(horde.CheckpointError, match="cut.ckpt"):
        horde.Horde.load(tmp_path / "cut.ckpt")


def test_save_before_start_is_refused(tmp_path):
    h = horde.Horde(horde.load(EXTERNAL_CONFIG, name="line.yaml"))
    with pytest.raises(horde.CheckpointError, match="before start"):
        h.save(tmp_path / "x.ckpt")
