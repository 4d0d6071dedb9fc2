#!/usr/bin/python3
"""What one role decision does, measured from a soccer series' recorded experience.

    /usr/bin/python3 scripts/role_effects.py RUN_DIR [--signal ball_dx|goal|reward] [--first-game G]

RUN_DIR is a soccer_roles series run with run.record.trajectory=true (one
experience_agent<slot>.hxp per learning agent). Every decision (a step with an action) whose
interval the next record closes is grouped by the role the hand-tuned assignment advised at
that moment (the hand_tuned_role signal) and the role the agent took; the outcome is the closed
interval's value of --signal: ball_dx (the ball's progress, the paper's reward without its
constant and crowding terms), goal (goal_for - goal_against: +1, 0 or -1) or reward (the
reward the demon was given). Prints, per advised role, each taken role's mean outcome with its
95 % interval and its difference from following the advice. docs/EXPERIMENTS.md uses it to
show how small one decision's effect is beside its noise. Needs the horde Python package
(PYTHONPATH=build/python). Exit status 2 on bad input, with a message naming the file.
"""
import argparse
import glob
import math
import os
import sys

import numpy as np

# The actions in order (soccer/roles.h kChoosable; tests/scripts/role_effects_test.py checks it).
ROLE_NAMES = ["FL", "FR", "EX1L", "EX1R", "ST", "EX1M", "WL", "WR", "WM", "BL", "BR", "BM"]
SIGNALS = ("ball_dx", "goal", "reward")


class InputError(Exception):
    """Bad input: the message names the file and what was expected."""


def decisions(experience, signal, first_game=0):
    """(advised, taken, outcome) arrays of the decisions whose interval the next record closes."""
    names = {n: i for i, n in enumerate(experience.signals)}
    needed = ["hand_tuned_role", "game"] + {"ball_dx": ["ball_dx"], "goal": ["goal_for", "goal_against"],
                                            "reward": []}[signal]
    missing = [n for n in needed if n not in names]
    if missing:
        raise InputError(f"no signal {', '.join(missing)}: expected a soccer_roles recording")
    obs = experience.observation
    acted = (experience.action[:-1] >= 0) & (experience.step_type[1:] != 0)  # the next record continues the episode
    acted &= obs[:-1, names["game"]] >= first_game
    if signal == "ball_dx":
        outcome = obs[1:, names["ball_dx"]]
    elif signal == "goal":
        outcome = obs[1:, names["goal_for"]] - obs[1:, names["goal_against"]]
    else:
        outcome = experience.reward[1:]
    advised = np.rint(obs[:-1, names["hand_tuned_role"]]).astype(int)
    return advised[acted], experience.action[:-1][acted], outcome[acted]


def effects(advised, taken, outcome):
    """{advised: [(taken, n, mean, half-width of the 95 % interval)]}, best mean first."""
    table = {}
    for a in np.unique(advised):
        rows = []
        for t in np.unique(taken[advised == a]):
            y = outcome[(advised == a) & (taken == t)]
            half = 1.96 * y.std(ddof=1) / math.sqrt(len(y)) if len(y) > 1 else math.inf
            rows.append((int(t), len(y), float(y.mean()), half))
        table[int(a)] = sorted(rows, key=lambda r: -r[2])
    return table


def markdown(table, signal):
    lines = [f"| advised | taken | decisions | mean {signal} | 95 % interval | minus following the advice |",
             "|---|---|---|---|---|---|"]
    for a, rows in table.items():
        follow = next((r for r in rows if r[0] == a), None)
        for t, n, mean, half in rows:
            if follow is None or t == a:
                diff = ""
            else:
                d_half = math.sqrt(half ** 2 + follow[3] ** 2)
                diff = f"{mean - follow[2]:+.3f} ± {d_half:.3f}"
            lines.append(f"| {ROLE_NAMES[a]} | {ROLE_NAMES[t]} | {n} | {mean:+.3f} | ± {half:.3f} | {diff} |")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", help="a soccer series folder recorded with run.record.trajectory=true")
    parser.add_argument("--signal", default="ball_dx", help="ball_dx (default), goal or reward")
    parser.add_argument("--first-game", type=int, default=0, help="leave out the decisions of earlier games")
    args = parser.parse_args(argv)
    try:
        if args.signal not in SIGNALS:
            raise InputError(f"--signal {args.signal}: expected one of {', '.join(SIGNALS)}")
        files = sorted(glob.glob(os.path.join(args.run, "experience_agent*.hxp")))
        if not files:
            raise InputError(f"{args.run}: no experience_agent*.hxp (run the series with run.record.trajectory=true)")
        from horde.experience import read_experience  # here: --help works without the package
        parts = []
        for f in files:
            try:
                parts.append(decisions(read_experience(f), args.signal, args.first_game))
            except InputError as e:
                raise InputError(f"{f}: {e}") from None
            except Exception as e:  # horde.ExperienceError names the file and byte itself
                raise InputError(str(e)) from None
        advised, taken, outcome = (np.concatenate([p[i] for p in parts]) for i in range(3))
        if len(outcome) == 0:
            raise InputError(f"{args.run}: no decision closed by a later record")
    except InputError as e:
        print(f"role_effects.py: error: {e}", file=sys.stderr)
        return 2
    print(f"{len(outcome)} decisions of {len(files)} agents in {args.run}")
    print(markdown(effects(advised, taken, outcome), args.signal))
    return 0


if __name__ == "__main__":
    sys.exit(main())
