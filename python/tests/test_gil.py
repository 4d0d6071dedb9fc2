"""run() releases the GIL: another Python thread runs while it learns, and can stop it."""

import _thread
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


def test_ctrl_c_interrupts_run_with_keyboard_interrupt():
    h = horde.Horde(horde.load(ROOT / "configs/examples/random_walk.yaml"))

    def interrupt_when_running():
        while not h.running:
            time.sleep(0.001)
        _thread.interrupt_main()  # as SIGINT (Ctrl-C) would

    presser = threading.Thread(target=interrupt_when_running)
    presser.start()
    with pytest.raises(KeyboardInterrupt):
        h.run(steps=10**12)
    presser.join(timeout=120)
    assert not h.running and 0 < h.steps < 10**12
    before = h.steps
    assert h.run(steps=10) == 10 and h.steps == before + 10  # the Horde carries on
