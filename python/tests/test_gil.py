"""run() releases the GIL: another Python thread runs while it learns, and can stop it."""

import threading
import time

import pytest

import horde
from conftest import ROOT


def test_another_thread_runs_python_during_run_and_stops_it(tmp_path):
    h = horde.Horde(horde.load(ROOT / "configs/examples/random_walk.yaml"))
    done = {}

    def learn():
        done["steps"] = h.run(steps=10**12)  # returns only when stopped

    worker = threading.Thread(target=learn)
    worker.start()
    # With the GIL held by run(), this thread could not execute one more line until run()
    # returned, which it never does on its own: the loop below, h.stop() and join() all need
    # run() to have let go of the GIL.
    while not h.running:
        time.sleep(0.001)
    with pytest.raises(RuntimeError, match="Horde.save: the Horde is in use by another thread"):
        h.save(tmp_path / "unused.ckpt")
    h.stop()
    worker.join(timeout=120)
    assert not worker.is_alive()
    assert 0 < done["steps"] < 10**12
    assert h.steps == done["steps"] and not h.running
