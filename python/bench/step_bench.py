#!/usr/bin/env python3
"""The cost of driving a Horde from Python: one step of 1 Greedy-GQ(λ) controller + 300 GTD(λ)
predictions (step_bench.lua) fed from a Python loop, against the same steps fed by a C++ loop.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/step_bench.py [--steps N] [--repetitions R] [--threads T]
        [OVERRIDE ...]

Both sides build a fresh Horde with the same seed and feed it the same stream (random
observations in the declared ranges, a reward per step), so they do identical learning work:
the C++ side through Horde._drive (begin, then step(ts) in a C++ loop, GIL released once),
the Python side through h.step(obs, reward=r) once per step, obs a row of a numpy array (and,
for comparison, a Python list). Times are the process's CPU time (time.process_time), which
other processes on a loaded machine disturb less than wall time; with --threads 1 it is the
step's own time. The difference of the minima (and of the medians) is the Python overhead.
Results: docs/PERFORMANCE.md ("Python-driven steps").
"""

import argparse
import os
import statistics
import sys
import time

import numpy as np

import horde

HERE = os.path.dirname(os.path.abspath(__file__))


def stream(steps, signals, seed=7):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1, 1, size=(steps, signals)), rng.normal(size=steps)


def time_cpp(model, obs, rewards, threads):
    h = horde.Horde(model, seed=1, threads=threads)
    begin = time.process_time()
    h._drive(obs, rewards)
    return (time.process_time() - begin) / (len(obs) - 1), h


def time_python(model, obs, rewards, threads, as_list=False):
    h = horde.Horde(model, seed=1, threads=threads)
    rows = [list(map(float, o)) for o in obs] if as_list else list(obs)
    step = h.step
    begin = time.process_time()
    h.start(rows[0])
    for k in range(1, len(rows)):
        step(rows[k], reward=rewards[k])
    return (time.process_time() - begin) / (len(rows) - 1), h


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("overrides", nargs="*", help="config overrides, e.g. features.tiles.tilings=1 (a cheaper "
                                                     "step, so that the overhead stands out of the noise)")
    args = parser.parse_args(argv)
    model = horde.load(os.path.join(HERE, "step_bench.lua"), args.overrides)
    obs, rewards = stream(args.steps, len(model.observation))
    cpp, py, py_list = [], [], []
    for _ in range(args.repetitions):  # interleaved, so that machine load hits all sides alike
        t, a = time_cpp(model, obs, rewards, args.threads)
        cpp.append(t)
        t, b = time_python(model, obs, rewards, args.threads)
        py.append(t)
        t, _ = time_python(model, obs, rewards, args.threads, as_list=True)
        py_list.append(t)
        assert np.array_equal(a.predictions, b.predictions), "the two loops must learn the same numbers"
    us = 1e6
    c, p, q = (statistics.median(x) * us for x in (cpp, py, py_list))
    if args.overrides:
        print("overrides:", " ".join(args.overrides))
    print(f"{len(model.demons)} demons ({model.learners.count('greedy_gq')} greedy_gq), {args.steps} steps, "
          f"{args.repetitions} repetitions, {args.threads} thread(s); median µs per step (min-max)")
    print(f"C++ loop (Horde._drive):       {c:8.2f}  ({min(cpp) * us:.2f}-{max(cpp) * us:.2f})")
    print(f"Python loop, numpy rows:       {p:8.2f}  ({min(py) * us:.2f}-{max(py) * us:.2f})")
    print(f"Python loop, list rows:        {q:8.2f}  ({min(py_list) * us:.2f}-{max(py_list) * us:.2f})")
    lo = min(cpp) * us
    print(f"Python overhead per step, difference of minima: {min(py) * us - lo:.2f} µs (numpy rows), "
          f"{min(py_list) * us - lo:.2f} µs (lists); of medians: {p - c:.2f} µs, {q - c:.2f} µs")
    worst = max(p, q) - c
    print(f"target: at most 20 µs more than the C++ step (medians): {'met' if worst <= 20 else 'MISSED'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
