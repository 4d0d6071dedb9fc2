#!/usr/bin/env python3
"""Cart-pole written in Python, learned by a Horde in C++: one Greedy-GQ(λ) controller and
100 predictive GTD(λ) demons, every step, off-policy, from the stream this script feeds.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/cartpole.py [--episodes N] [--seed S]

The simulator is the classic one (Barto, Sutton & Anderson 1983; the equations of Florian
2007 with Euler steps of 0.02 s), written below; the Horde only sees its four signals, the
reward (-1 when the pole falls or the cart leaves the track, else 0) and the step types. cartpole.lua declares the demons:
the controller, and 5 cumulants × 5 timescales × 4 target policies of predictions.
"""

import argparse
import math
import os
import random
import sys
import time

import numpy as np

import horde

HERE = os.path.dirname(os.path.abspath(__file__))


class CartPole:
    """The cart-pole balancing task: push the cart left or right; the episode ends when the pole
    falls past 12 degrees or the cart leaves the track (±2.4 m), or after `limit` steps."""

    gravity, cart_mass, pole_mass, half_length, force, dt = 9.8, 1.0, 0.1, 0.5, 10.0, 0.02

    def __init__(self, seed, limit=500):
        self.random = random.Random(seed)
        self.limit = limit
        self.state = [0.0] * 4
        self.t = 0

    def reset(self):
        self.state = [self.random.uniform(-0.05, 0.05) for _ in range(4)]
        self.t = 0
        return list(self.state)

    def step(self, action):
        x, x_dot, theta, theta_dot = self.state
        force = self.force if action == 1 else -self.force
        total = self.cart_mass + self.pole_mass
        cos, sin = math.cos(theta), math.sin(theta)
        temp = (force + self.pole_mass * self.half_length * theta_dot ** 2 * sin) / total
        theta_acc = (self.gravity * sin - cos * temp) / (
            self.half_length * (4.0 / 3.0 - self.pole_mass * cos ** 2 / total))
        x_acc = temp - self.pole_mass * self.half_length * theta_acc * cos / total
        x, x_dot = x + self.dt * x_dot, x_dot + self.dt * x_acc
        theta, theta_dot = theta + self.dt * theta_dot, theta_dot + self.dt * theta_acc
        self.state = [x, x_dot, theta, theta_dot]
        self.t += 1
        fallen = abs(x) > 2.4 or abs(theta) > 12 * math.pi / 180
        observation = [min(max(v, lo), hi) for v, (lo, hi) in zip(self.state, RANGES)]
        return observation, (-1.0 if fallen else 0.0), fallen, self.t >= self.limit and not fallen


RANGES = [(-2.4, 2.4), (-3.0, 3.0), (-0.21, 0.21), (-3.5, 3.5)]  # as cartpole.lua declares them


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=200, help="episodes to play (default 200)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the simulator and the Horde")
    parser.add_argument("--threads", type=int, default=1, help="learning threads")
    parser.add_argument("--record", help="write the experience to this .hxp file (replayable offline)")
    args = parser.parse_args(argv)
    model = horde.load(os.path.join(HERE, "cartpole.lua"))
    h = horde.Horde(model, seed=args.seed, threads=args.threads, record=args.record)
    env = CartPole(args.seed)
    lengths = []
    begin = time.perf_counter()
    for episode in range(1, args.episodes + 1):
        action = h.start(np.asarray(env.reset()))
        while action >= 0:
            obs, reward, fallen, cut = env.step(action)
            action = h.step(np.asarray(obs), reward=reward, terminal=fallen, truncated=cut)
        lengths.append(env.t)
        if episode % max(1, args.episodes // 10) == 0 or episode == args.episodes:
            recent = lengths[-max(1, args.episodes // 10):]
            print(f"episode {episode}: {env.t} steps (mean of the last {len(recent)}: {np.mean(recent):.1f})")
    seconds = time.perf_counter() - begin
    h.flush()
    demons = model.demons
    ude = h.ude
    print(f"{h.steps} steps in {seconds:.2f} s ({h.steps / seconds:,.0f} steps/s) with {len(demons)} demons")
    quiet = [demons[k] for k in np.argsort(ude)[:3]]
    print("lowest UDE (most settled predictions):", ", ".join(quiet))
    print(f"first tenth mean length {np.mean(lengths[:max(1, len(lengths) // 10)]):.1f}, "
          f"last tenth {np.mean(lengths[-max(1, len(lengths) // 10):]):.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
