"""The results as numpy arrays: shapes, dtypes, zero-copy views, and values known by hand."""

import numpy as np
import pytest

import horde
from conftest import EXTERNAL_CONFIG, drive

# One TD(0) demon on one-hot features of a state index: v(s) += α (r - v(s)) exactly.
TABULAR = """\
environment: {type: external, actions: 2, signals: [{name: s, min: 0, max: 3}]}
features: {table: {type: one_hot, signal: s, size: 4}}
policies: {coin: {type: uniform}}
demons:
  - name: now
    learner: {type: td, alpha: 0.5}
    question: {target: coin, gamma: 0, r: reward}
    answer: {behaviour: coin, features: table, lambda: 0}
"""


def test_per_demon_arrays_are_read_only_float32_views_of_the_live_reports():
    model = horde.load(EXTERNAL_CONFIG, name="line.yaml")
    h = horde.Horde(model, rupee=True)
    views = [h.predictions, h.td_errors, h.ude, h.rupee]
    for v in views:
        assert v.shape == (3,) and v.dtype == np.float32
        assert not v.flags.writeable
        assert v.base is not None  # a view, not a copy
    with pytest.raises(ValueError):
        views[0][0] = 1
    drive(h, 300)
    # The same view objects, taken before any step, show the latest step's values (zero copy).
    assert np.array_equal(views[0], h.predictions) and np.any(views[0] != 0)
    assert np.array_equal(views[1], h.td_errors) and np.any(views[1] != 0)
    assert np.all(views[2] >= 0) and np.all(views[3] > 0)


def test_weights_are_a_view_for_the_controller_and_a_copy_for_bank_demons():
    h = horde.Horde(horde.load(EXTERNAL_CONFIG, name="line.yaml"))
    drive(h, 200)
    control = h.weights("control")
    assert control.shape == (4096, 3) and control.dtype == np.float32  # features × actions
    assert not control.flags.writeable and control.base is not None
    assert np.count_nonzero(control) > 0
    speed = h.weights("speed")
    assert speed.shape == (4096,) and speed.dtype == np.float32
    assert np.array_equal(h.weights(2), speed)  # by index, the order of model.demons
    with pytest.raises(KeyError, match="no demon named 'sped'"):
        h.weights("sped")
    with pytest.raises(IndexError, match="out of range"):
        h.weights(3)


def test_td0_on_a_table_learns_the_hand_computed_values():
    h = horde.Horde(horde.load(TABULAR, name="table.yaml"))
    h.start([1.0])
    h.step([2.0], reward=1.0)            # v(1) = 0 + 0.5 (1 - 0) = 0.5
    assert h.predictions[0] == 0 and h.td_errors[0] == 1
    h.step([1.0], reward=3.0)            # v(2) = 0.5 * 3 = 1.5
    h.step([2.0], reward=1.0, terminal=True)  # v(1) = 0.5 + 0.5 (1 - 0.5) = 0.75
    assert h.predictions[0] == np.float32(0.5) and h.td_errors[0] == np.float32(0.5)
    assert h.weights("now").tolist() == [0.0, 0.75, 1.5, 0.0]
    assert h.steps == 3 and h.episodes == 1
    assert h.policy("coin").tolist() == [0.5, 0.5]
    assert h.signals.dtype == np.float64
