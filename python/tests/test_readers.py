"""read_run on a checked-in run folder and on a fresh one; read/write_experience on known bytes."""

import shutil
import struct

import numpy as np
import pandas as pd
import pytest

import horde
from conftest import FIXTURES, ROOT, run_cli

RUN = FIXTURES / "random_walk_run"  # horde run configs/examples/random_walk.yaml run.steps=3000 run.log.interval=1000


def test_a_run_folder_reads_into_dicts_and_dataframes():
    run = horde.read_run(RUN)
    assert run.config["environment"] == {"type": "random_walk", "states": 7, "start": 0, "right_reward": 1,
                                         "left_reward": 0}
    assert run.overrides == ["run.steps=3000", "run.log.interval=1000"]
    assert run.meta["seed"] == 1
    assert run.status["status"] == "done"
    assert run.summary["steps"] == 3000
    assert list(run.metrics.columns) == ["step", "demon", "metric", "value"]
    assert run.metrics["step"].dtype == np.int64 and run.metrics["value"].dtype == np.float64
    assert run.demons == ["v_target", "q_target", "v_behaviour"]
    assert sorted(set(run.metrics["step"])) == [1000, 2000, 3000]
    assert len(run.metrics) == 3 * 3 * 3  # steps × demons × (prediction, td_error, ude)
    assert len(run.episodes) == run.summary["episodes"]
    assert list(run.timing.columns) == ["step", "wall_time"]


def test_wide_tables_pivot_the_long_metrics():
    run = horde.read_run(RUN)
    table = run.wide()
    assert table.shape == (3, 9)
    assert list(table.columns.get_level_values(0).unique()) == ["v_target", "q_target", "v_behaviour"]
    one = run.wide("prediction")
    assert list(one.columns) == ["v_target", "q_target", "v_behaviour"] and list(one.index) == [1000, 2000, 3000]
    long = run.metrics
    expected = long[(long.step == 2000) & (long.demon == "q_target") & (long.metric == "prediction")]["value"].item()
    assert one.loc[2000, "q_target"] == expected
    assert one.loc[2000, "v_target"] == 0.262091428 and table.loc[1000, ("v_target", "ude")] == 0.222782254
    with pytest.raises(KeyError, match="metric 'rupee' is not in .*it has: prediction, td_error, ude"):
        run.wide("rupee")


def test_a_folder_without_config_is_not_a_run(tmp_path):
    with pytest.raises(ValueError, match="not a run folder"):
        horde.read_run(tmp_path)
    shutil.copytree(RUN, tmp_path / "run")
    (tmp_path / "run" / "meta.json").write_text('{"seed": 1,\n "host": }')
    with pytest.raises(ValueError, match=r"meta.json:2:10: Expecting value"):
        horde.read_run(tmp_path / "run")


def test_a_fresh_run_and_its_experience_read_back(cli, tmp_path):
    out = run_cli(cli, "run", "configs/examples/random_walk.yaml", "run.steps=2500", "run.log.interval=500",
                  "run.record.trajectory=true", "--out", str(tmp_path / "run"), "--quiet")
    assert out.returncode == 0, out.stderr
    run = horde.read_run(tmp_path / "run")
    assert run.summary["steps"] == 2500 and run.status["status"] == "done"
    assert run.wide("td_error").shape == (5, 3)
    x = horde.read_experience(tmp_path / "run" / "experience.hxp")
    assert x.signals == ["state"] and x.actions == 2 and x.version == 2
    assert x.episodes == run.summary["episodes"] == len(run.episodes)
    assert len(x) == 2500 + 1 + x.episodes  # every transition, each episode's first step
    assert x.observation.shape == (len(x), 1) and x.observation.dtype == np.float64
    assert set(np.unique(x.observation)) <= set(range(9))
    last = x.step_type == 2
    assert np.all(x.action[last] == -1) and np.all(np.isnan(x.behaviour_probability[last]))
    assert np.all(x.behaviour_probability[~last] == 0.5)
    # Written back from the arrays: the same bytes.
    horde.write_experience(tmp_path / "copy.hxp", x.signals, x.actions, x.step_type, x.reward, x.discount,
                           x.observation, x.action, x.behaviour_probability, x.ranges)
    assert (tmp_path / "copy.hxp").read_bytes() == (tmp_path / "run" / "experience.hxp").read_bytes()


def header(signals=("a",), actions=2, version=2, ranges=None):
    out = b"HORDEXP1" + struct.pack("<III", version, actions, len(signals))
    for s in signals:
        out += struct.pack("<I", len(s)) + s.encode()
    if version == 2:
        for r in ranges or [None] * len(signals):
            out += b"\x00" if r is None else b"\x01" + struct.pack("<dd", *r)
    return out


def record(step_type, reward, discount, obs, action=None, prob=None):
    out = struct.pack("<Bdd", step_type, reward, discount) + struct.pack(f"<{len(obs)}d", *obs)
    return out if action is None else out + struct.pack("<Id", action, prob)


def test_known_bytes_read_as_known_arrays(tmp_path):
    path = tmp_path / "known.hxp"
    path.write_bytes(header(("a", "b"), 3, ranges=[(0.0, 1.0), None]) + record(0, 0, 1, [0.5, 7], 2, 0.25)
                     + record(1, 1.5, 1, [0.25, 8], 0, 1.0) + record(2, -1, 0, [1.0, 9]))
    x = horde.read_experience(path)
    assert x.ranges == [(0.0, 1.0), None] and x.actions == 3
    assert x.step_type.tolist() == [0, 1, 2]
    assert x.reward.tolist() == [0, 1.5, -1] and x.discount.tolist() == [1, 1, 0]
    assert x.observation.tolist() == [[0.5, 7], [0.25, 8], [1.0, 9]]
    assert x.action.tolist() == [2, 0, -1]
    assert x.behaviour_probability[:2].tolist() == [0.25, 1.0]
    assert x.episodes == 1


@pytest.mark.parametrize("data, message", [
    (b"HORDEXP2" + bytes(12), "byte 0: not a Horde experience file (bad magic)"),
    (header(version=3), "byte 8: unsupported format version 3"),
    (header() + record(0, 0, 1, [1.0], 0, 0.5)[:-4], "byte 26: truncated record (action)"),
    (header() + record(0, 0, 1, [1.0])[:10], "byte 26: truncated record (observation)"),
    (header() + record(0, 0, 1, [1.0], 5, 0.5), "byte 51: action 5 out of range (the recording has 2 actions)"),
    (header() + record(0, 0, 1, [1.0], 1, 0.0), "byte 55: behaviour probability 0.0 outside (0, 1]"),
    (header() + b"\x07" + bytes(40), "byte 26: unknown step type 7"),
])
def test_bad_files_name_the_byte(tmp_path, data, message):
    path = tmp_path / "bad.hxp"
    path.write_bytes(data)
    with pytest.raises(horde.ExperienceError) as e:
        horde.read_experience(path)
    assert str(e.value) == f"{path}: {message}" or str(e.value).startswith(f"{path}: {message}")


def test_the_writer_names_the_bad_step(tmp_path):
    path = tmp_path / "w.hxp"
    ok = dict(signals=["a"], actions=2, step_type=[0, 1, 2], reward=[0, 0, 0], discount=[1, 1, 0],
              observation=[[0], [1], [2]], action=[0, 1, 0], behaviour_probability=[0.5, 0.5, 0])
    horde.write_experience(path, **ok)
    assert horde.read_experience(path).observation.tolist() == [[0], [1], [2]]
    for change, message in [({"action": [0, 2, 0]}, "step 1: action 2 out of range"),
                            ({"behaviour_probability": [0.5, 1.5, 0]}, "step 1: behaviour probability 1.5"),
                            ({"step_type": [1, 1, 2]}, "step 0: expected the first step of an episode"),
                            ({"step_type": [0, 0, 2]}, "step 1: an episode starts before the previous one ended"),
                            ({"observation": [[0, 1]] * 3}, "observation: expected shape (3, 1), got (3, 2)")]:
        with pytest.raises(ValueError, match=r"write_experience: " + message.replace("(", r"\(").replace(")", r"\)")):
            horde.write_experience(path, **{**ok, **change})


def test_written_experience_is_learned_by_the_replay_environment(tmp_path):
    # A 2-state chain written from arrays, replayed by a TD(0) demon on a table: v(0) -> reward of 0 -> 1.
    path = tmp_path / "chain.hxp"
    types, rewards, discounts, obs, actions, probs = [], [], [], [], [], []
    for _ in range(50):
        types += [0, 2]
        rewards += [0, 2.0]
        discounts += [1, 0]
        obs += [[0.0], [1.0]]
        actions += [0, -1]
        probs += [1.0, np.nan]
    horde.write_experience(path, ["s"], 1, types, rewards, discounts, obs, actions, probs, ranges=[(0.0, 1.0)])
    model = horde.load(f"""
environment: {{type: replay, file: {path}}}
features: {{table: {{type: one_hot, signal: s, size: 2}}}}
policies: {{only: {{type: uniform}}}}
demons:
  - {{name: v, learner: {{type: td, alpha: 0.5}}, question: {{target: only, gamma: 0.9, r: reward}},
      answer: {{behaviour: only, features: table}}}}
""", name="chain.yaml")
    h = horde.Horde(model)
    assert h.run(steps=1000) == 50 and h.replay_ended
    assert h.weights("v")[0] == pytest.approx(2.0 * (1 - 0.5 ** 50))


def test_a_soccer_series_reads_with_its_games_and_baseline(cli, tmp_path):
    out = run_cli(cli, "run", "configs/soccer/greedy_gq_3v3.yaml", "environment.games=2", "run.compare_with=hand_tuned",
                  "--out", str(tmp_path / "series"), "--quiet")
    assert out.returncode == 0, out.stderr
    run = horde.read_run(tmp_path / "series")
    assert run.config["environment"]["type"] == "soccer_roles"
    assert run.demons == ["agent1.roles", "agent2.roles"]  # each learning agent's role demon
    assert run.games["game"].tolist() == [0, 1] and len(run.baseline) == 2
    assert {"goals_for", "opponent", "decisions"} <= set(run.games.columns)
    assert run.wide("prediction").shape == (2, 2)
