#!/usr/bin/python3
"""The paper's experiments from their run folders: the table and the plots of docs/EXPERIMENTS.md.

    /usr/bin/python3 scripts/experiments.py GRID_DIR [--predictions RUN_DIR ...] [--out DIR]

GRID_DIR is the sweep folder of configs/experiments/paper_grid.yaml (cells/<variant>/seed<S>/,
each with its games.csv). Writes into --out (default GRID_DIR/figures):
  table.md, table.csv      per learner cell: the final bin's goal difference (mean over seeds and
                           its 95 % CI), W/D/L rates, the per-game sd, the games to reach the
                           hand-tuned level, and the three baselines on the same game seeds
  goal_difference.png      per team size and opponent: the learner's goal difference per bin of
                           20 games, mean over seeds with a 95 % band, beside horizontal lines for
                           hand-tuned, SCRAM and static
  win_rate.png             the same for the win rate
  rupee.png                (with --predictions: horde_3v3/horde_5v5 run folders) RUPEE over the
                           games for a few prediction families, averaged over the 12 target roles
Off-PAC plays the two opponents in round robin (game g against opponents[g % 2]); a game's random
streams depend only on (run.seed, g), so its baselines are the per-opponent baseline cells' games
of the matching opponent. Matplotlib (Debian's python3-matplotlib) draws; nothing else is needed.
"""
import argparse
import csv
import json
import math
import os
import sys

BIN = 20
SIZES = ["3v3", "5v5", "7v7"]
OPPONENTS = ["marker", "scram_team"]
BASELINES = [("hand_tuned", "hand-tuned"), ("scram", "SCRAM"), ("static", "static")]
# Student's t, two-sided 95 %: the 0.975 quantile for 1..30 degrees of freedom (standard tables).
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042]


class DataError(Exception):
    """A run folder or file that cannot be read as the grid needs it."""


def t975(df):
    """The 0.975 quantile of Student's t with df degrees of freedom (normal beyond 30)."""
    return T975[df - 1] if df <= 30 else 1.960


def mean_ci(values):
    """(mean, half-width of the 95 % CI by Student's t); half-width nan below two values."""
    n = len(values)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(values) / n
    if n < 2:
        return m, float("nan")
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    return m, t975(n - 1) * sd / math.sqrt(n)


def read_games(run):
    """The rows of run/games.csv as dicts with int goal_difference, in game order."""
    path = os.path.join(run, "games.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise DataError(f"{path}: cannot read: {e.strerror}")
    for k, r in enumerate(rows, start=2):
        try:
            r["game"] = int(r["game"])
            r["goal_difference"] = int(r["goal_difference"])
        except (KeyError, TypeError, ValueError):
            raise DataError(f"{path}:{k}: expected the columns game and goal_difference as integers")
    return rows


def finished(run):
    """True when the run folder's status.json says done (a running cell's games.csv is partial)."""
    try:
        with open(os.path.join(run, "status.json")) as f:
            return json.load(f).get("status") == "done"
    except (OSError, ValueError):
        return False


def seeds_of(grid, variant):
    """{seed: run folder} of a variant's finished cells."""
    folder = os.path.join(grid, "cells", variant)
    if not os.path.isdir(folder):
        return {}
    out = {}
    for name in sorted(os.listdir(folder)):
        if name.startswith("seed") and name[4:].isdigit() and finished(os.path.join(folder, name)):
            out[int(name[4:])] = os.path.join(folder, name)
    return out


def series(grid, variant):
    """{seed: [game rows]} of a variant."""
    return {s: read_games(run) for s, run in seeds_of(grid, variant).items()}


def round_robin(per_opponent):
    """Games of a round-robin series assembled from per-opponent series on the same seeds:
    game g from the series against OPPONENTS[g % 2]. per_opponent: {opponent: {seed: rows}}."""
    seeds = set.intersection(*(set(per_opponent[o]) for o in OPPONENTS))
    out = {}
    for s in sorted(seeds):
        n = min(len(per_opponent[o][s]) for o in OPPONENTS)
        out[s] = [per_opponent[OPPONENTS[g % 2]][s][g] for g in range(n)]
    return out


def bins(rows, key):
    """Per bin of BIN games, the mean of key(row) (a last partial bin is dropped)."""
    return [sum(key(r) for r in rows[b:b + BIN]) / BIN for b in range(0, len(rows) - BIN + 1, BIN)]


def difference(r):
    return r["goal_difference"]


def won(r):
    return 1.0 if r["goal_difference"] > 0 else 0.0


def rates(by_seed):
    """(win, draw, loss) fractions over every game of every seed."""
    games = [r for rows in by_seed.values() for r in rows]
    n = max(len(games), 1)
    w = sum(1 for r in games if r["goal_difference"] > 0)
    l = sum(1 for r in games if r["goal_difference"] < 0)
    return w / n, (len(games) - w - l) / n, l / n


def per_game_sd(by_seed):
    """The sd of the goal difference per game, within each seed's series, pooled over the seeds."""
    ss, df = 0.0, 0
    for rows in by_seed.values():
        d = [r["goal_difference"] for r in rows]
        if len(d) > 1:
            m = sum(d) / len(d)
            ss += sum((x - m) ** 2 for x in d)
            df += len(d) - 1
    return math.sqrt(ss / df) if df else float("nan")


def seed_means(by_seed, first=0, last=None):
    """Per seed, the mean goal difference over games [first, last)."""
    out = []
    for rows in by_seed.values():
        part = rows[first:last]
        if part:
            out.append(sum(r["goal_difference"] for r in part) / len(part))
    return out


def curve(by_seed, key):
    """Per bin: (mean over seeds, 95 % CI half-width)."""
    per_seed = [bins(rows, key) for rows in by_seed.values()]
    n = min((len(b) for b in per_seed), default=0)
    return [mean_ci([b[k] for b in per_seed]) for k in range(n)]


class Grid:
    """The grid's learner cells, each with its baselines on the same game seeds."""

    def __init__(self, folder):
        if not os.path.isdir(os.path.join(folder, "cells")):
            raise DataError(f"{folder}: not a sweep folder of the paper grid (no cells/)")
        self.cells = []  # (learner label, size, opponent label, learner series, {baseline: series})
        for size in SIZES:
            base = {t: {o: series(folder, f"{t}_{size}_{o}") for o in OPPONENTS} for t, _ in BASELINES}
            for o in OPPONENTS:
                self.add("Greedy-GQ(λ)", size, o, series(folder, f"greedy_gq_{size}_{o}"),
                         {t: base[t][o] for t, _ in BASELINES})
            rr = {t: round_robin(base[t]) if all(base[t][o] for o in OPPONENTS) else {} for t, _ in BASELINES}
            self.add("Off-PAC", size, "round robin", series(folder, f"off_pac_{size}"), rr)
        if not self.cells:
            raise DataError(f"{folder}: no learner cell has a games.csv yet")

    def add(self, learner, size, opponent, ours, baselines):
        if ours:
            self.cells.append((learner, size, opponent, ours, baselines))


def fmt(m, h, digits=2):
    if math.isnan(m):
        return "—"
    return f"{m:+.{digits}f}" + ("" if math.isnan(h) else f" ± {h:.{digits}f}")


def games_to_reach(ours, hand_tuned):
    """The games after which the learner's bin mean (over seeds) first reaches hand-tuned's
    whole-series mean on the same seeds; None if never."""
    level = mean_ci(seed_means(hand_tuned))[0]
    for k, (m, _) in enumerate(curve(ours, difference)):
        if m >= level:
            return (k + 1) * BIN
    return None


def table_rows(grid):
    """One dict per learner cell, the numbers of the table."""
    out = []
    for learner, size, opponent, ours, base in grid.cells:
        games = min(len(rows) for rows in ours.values())
        final = mean_ci(seed_means(ours, games - BIN, games))
        w, d, l = rates(ours)
        reach = games_to_reach(ours, base["hand_tuned"]) if base["hand_tuned"] else None
        row = {"learner": learner, "size": size, "opponent": opponent, "seeds": len(ours), "games": games,
               "final_bin_mean": final[0], "final_bin_ci": final[1], "series_mean": mean_ci(seed_means(ours))[0],
               "win": w, "draw": d, "loss": l, "per_game_sd": per_game_sd(ours),
               "final_bin_win": mean_ci([b[-1] for b in (bins(r, won) for r in ours.values())])[0],
               "games_to_hand_tuned": reach}
        for t, _ in BASELINES:
            m, h = mean_ci(seed_means(base[t])) if base[t] else (float("nan"), float("nan"))
            row[t + "_mean"], row[t + "_ci"] = m, h
        out.append(row)
    return out


def write_table(rows, out):
    header = ("| learner | size | opponent | seeds × games | final 20 games: goal diff. | W / D / L (all games) | "
              "win % final bin | sd per game | games to hand-tuned level | hand-tuned | SCRAM | static |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    lines = []
    for r in rows:
        reach = "never" if r["games_to_hand_tuned"] is None else str(r["games_to_hand_tuned"])
        lines.append(
            f"| {r['learner']} | {r['size']} | {r['opponent']} | {r['seeds']} × {r['games']} | "
            f"{fmt(r['final_bin_mean'], r['final_bin_ci'])} | {100 * r['win']:.0f} / {100 * r['draw']:.0f} / "
            f"{100 * r['loss']:.0f} % | {100 * r['final_bin_win']:.0f} | {r['per_game_sd']:.2f} | {reach} | "
            f"{fmt(r['hand_tuned_mean'], r['hand_tuned_ci'])} | {fmt(r['scram_mean'], r['scram_ci'])} | "
            f"{fmt(r['static_mean'], r['static_ci'])} |")
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(header + "\n".join(lines) + "\n")
    with open(os.path.join(out, "table.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    return header + "\n".join(lines) + "\n"


def plot_grid(grid, key, ylabel, path, plt):
    """One panel per (size, opponent): the learners' curves with bands and baseline lines."""
    opponents = OPPONENTS + ["round robin"]
    fig, axes = plt.subplots(len(SIZES), len(opponents), figsize=(15, 11), sharex=True, squeeze=False)
    colours = {"hand_tuned": "black", "scram": "tab:green", "static": "tab:gray"}
    for i, size in enumerate(SIZES):
        for j, opponent in enumerate(opponents):
            ax = axes[i][j]
            ax.set_title(f"{size} against {opponent.replace('_', ' ')}", fontsize=10)
            for learner, s, o, ours, base in grid.cells:
                if (s, o) != (size, opponent):
                    continue
                c = curve(ours, key)
                x = [(k + 1) * BIN for k in range(len(c))]
                m = [v[0] for v in c]
                h = [0 if math.isnan(v[1]) else v[1] for v in c]
                ax.plot(x, m, marker="o", color="tab:blue", label=f"{learner} ({len(ours)} seeds)")
                ax.fill_between(x, [a - b for a, b in zip(m, h)], [a + b for a, b in zip(m, h)], color="tab:blue",
                                alpha=0.2)
                for t, label in BASELINES:
                    if base[t]:
                        level = mean_ci([sum(key(r) for r in rows) / len(rows) for rows in base[t].values()])[0]
                        ax.axhline(level, color=colours[t], linestyle="--", linewidth=1, label=label)
            ax.grid(alpha=0.3)
            if i == len(SIZES) - 1:
                ax.set_xlabel("games played (end of each bin of 20)")
            if j == 0:
                ax.set_ylabel(ylabel)
            if ax.lines:
                ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def read_rupee(run):
    """{(agent, family): {step: [rupee of each of its demons]}} from run/metrics.csv, where a
    demon 'agent1.goal_for@0.9|ST' belongs to family 'goal_for@0.9'."""
    path = os.path.join(run, "metrics.csv")
    out = {}
    try:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                if r.get("metric") != "rupee" or "|" not in r["demon"]:
                    continue
                agent, _, name = r["demon"].partition(".")
                family = name.split("|")[0]
                out.setdefault((agent, family), {}).setdefault(int(r["step"]), []).append(float(r["value"]))
    except OSError as e:
        raise DataError(f"{path}: cannot read: {e.strerror}")
    except (KeyError, ValueError):
        raise DataError(f"{path}: expected the columns step, demon, metric, value")
    return out


def plot_rupee(runs, path, plt):
    families = ["ball_dx@0.8", "goal_for@0.9", "goal_against@0.9", "striker@0.8", "crowded@0.5"]
    fig, axes = plt.subplots(1, len(runs), figsize=(7 * len(runs), 4.5), squeeze=False)
    for ax, run in zip(axes[0], runs):
        data = read_rupee(run)
        if not data:
            raise DataError(f"{run}/metrics.csv: no RUPEE of predictive demons (run a horde_* config)")
        for family in families:
            series_ = data.get(("agent1", family))
            if not series_:
                continue
            steps = sorted(series_)
            first = max(max(series_[steps[0]]), 1e-12)
            ax.plot(steps, [sum(series_[s]) / len(series_[s]) / first for s in steps], label=family)
        ax.set_yscale("log")
        ax.set_title(f"{os.path.basename(os.path.dirname(run.rstrip('/')))}/{os.path.basename(run.rstrip('/'))}: "
                     "agent 1, RUPEE / first value (mean over the 12 roles)", fontsize=9)
        ax.set_xlabel("decisions of agent 1")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("grid", help="the sweep folder of configs/experiments/paper_grid.yaml")
    p.add_argument("--predictions", nargs="*", default=[], help="horde_3v3 / horde_5v5 run folders for rupee.png")
    p.add_argument("--out", help="where to write (default GRID/figures)")
    a = p.parse_args(argv)
    out = a.out or os.path.join(a.grid, "figures")
    try:
        grid = Grid(a.grid)
        os.makedirs(out, exist_ok=True)
        print(write_table(table_rows(grid), out), end="")
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        plot_grid(grid, difference, "goal difference per game", os.path.join(out, "goal_difference.png"), plt)
        plot_grid(grid, won, "win rate", os.path.join(out, "win_rate.png"), plt)
        if a.predictions:
            plot_rupee(a.predictions, os.path.join(out, "rupee.png"), plt)
    except DataError as e:
        print(f"experiments.py: error: {e}", file=sys.stderr)
        return 2
    print(f"written: {out}/table.md, table.csv, goal_difference.png, win_rate.png" +
          (", rupee.png" if a.predictions else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
