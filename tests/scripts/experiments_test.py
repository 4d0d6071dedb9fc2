"""scripts/experiments.py on a small hand-made grid folder: the table's numbers computed by hand
(final-bin mean and Student's t interval over seeds, rates, games to the hand-tuned level), the
round-robin baselines assembled game by game, the plots written, and bad input refused with
exit status 2 and a message naming the file."""
import csv
import json
import math
import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "experiments.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
import experiments  # noqa: E402


def write_cell(grid, variant, seed, differences, opponent="marker", status="done"):
    run = os.path.join(grid, "cells", variant, f"seed{seed}")
    os.makedirs(run)
    with open(os.path.join(run, "games.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["game", "opponent", "goals_for", "goals_against", "goal_difference", "result"])
        for g, d in enumerate(differences):
            w.writerow([g, opponent, max(d, 0), max(-d, 0), d, "win" if d > 0 else "loss" if d < 0 else "draw"])
    with open(os.path.join(run, "status.json"), "w") as f:
        json.dump({"status": status}, f)


@pytest.fixture
def grid(tmp_path):
    g = str(tmp_path / "grid")
    # 3v3 against the marking team, 40 games = 2 bins: the learner's first bin loses 1 goal a
    # game, its last bin wins (seed 1: +1, seed 2: +2); hand-tuned draws everything.
    write_cell(g, "greedy_gq_3v3_marker", 1, [-1] * 20 + [1] * 20)
    write_cell(g, "greedy_gq_3v3_marker", 2, [-1] * 20 + [2] * 20)
    write_cell(g, "greedy_gq_3v3_marker", 3, [5] * 40, status="running")  # not done: left out
    for seed in (1, 2):
        write_cell(g, "hand_tuned_3v3_marker", seed, [0] * 40)
        write_cell(g, "scram_3v3_marker", seed, [1, -1] * 20)
        write_cell(g, "static_3v3_marker", seed, [-1] * 40)
        # Round robin: even games from the marker cells, odd ones from scram_team's.
        for t in ("hand_tuned", "scram", "static"):
            write_cell(g, f"{t}_3v3_scram_team", seed, [3] * 40, opponent="scram_team")
    write_cell(g, "off_pac_3v3", 1, [0] * 40)
    write_cell(g, "off_pac_3v3", 2, [2] * 40)
    return g


def test_table_numbers_by_hand(grid):
    rows = {(r["learner"], r["opponent"]): r for r in experiments.table_rows(experiments.Grid(grid))}
    gq = rows[("Greedy-GQ(λ)", "marker")]
    assert gq["seeds"] == 2 and gq["games"] == 40
    # Final bin: seed means +1 and +2 -> mean 1.5, sd 0.7071, half-width t(0.975, 1) * sd / sqrt(2) = 6.353.
    assert gq["final_bin_mean"] == pytest.approx(1.5)
    assert gq["final_bin_ci"] == pytest.approx(12.706 * math.sqrt(0.5) / math.sqrt(2))
    assert (gq["win"], gq["draw"], gq["loss"]) == pytest.approx((0.5, 0.0, 0.5))
    assert gq["final_bin_win"] == pytest.approx(1.0)
    assert gq["games_to_hand_tuned"] == 40  # bin 1 at -1 < 0, bin 2 at +1.5 >= 0
    assert gq["hand_tuned_mean"] == pytest.approx(0.0)
    assert gq["scram_mean"] == pytest.approx(0.0)
    assert gq["static_mean"] == pytest.approx(-1.0)
    # Per-game sd: each seed's series has 20 games at -1 and 20 at +1 (or +2).
    ss = 40 * 1.0 + (20 * 1.5 ** 2 + 20 * 1.5 ** 2)
    assert gq["per_game_sd"] == pytest.approx(math.sqrt(ss / 78))


def test_round_robin_baselines_take_each_game_from_its_opponent(grid):
    rows = {(r["learner"], r["opponent"]): r for r in experiments.table_rows(experiments.Grid(grid))}
    op = rows[("Off-PAC", "round robin")]
    # hand-tuned: even games 0 (marker), odd games +3 (scram_team) -> mean 1.5 on both seeds.
    assert op["hand_tuned_mean"] == pytest.approx(1.5)
    # static: -1 and +3 -> 1.0; Off-PAC's own final bin: seed means 0 and 2 -> 1.0.
    assert op["static_mean"] == pytest.approx(1.0)
    assert op["final_bin_mean"] == pytest.approx(1.0)
    assert op["games_to_hand_tuned"] is None  # 1.0 never reaches 1.5
    games = experiments.round_robin({"marker": {1: experiments.read_games(os.path.join(grid, "cells/hand_tuned_3v3_marker/seed1"))},
                                     "scram_team": {1: experiments.read_games(os.path.join(grid, "cells/hand_tuned_3v3_scram_team/seed1"))}})
    assert [r["opponent"] for r in games[1][:4]] == ["marker", "scram_team", "marker", "scram_team"]


def test_command_writes_the_table_and_the_plots(grid, tmp_path):
    out = str(tmp_path / "figures")
    r = subprocess.run([sys.executable, SCRIPT, grid, "--out", out], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "| Greedy-GQ(λ) | 3v3 | marker | 2 × 40 | +1.50 ± 6.35 | 50 / 0 / 50 % | 100 |" in r.stdout
    for name in ("table.md", "table.csv", "goal_difference.png", "win_rate.png"):
        assert os.path.getsize(os.path.join(out, name)) > 0, name
    with open(os.path.join(out, "goal_difference.png"), "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"


def test_bad_input_exits_two_naming_the_file(grid, tmp_path):
    r = subprocess.run([sys.executable, SCRIPT, str(tmp_path / "nowhere")], capture_output=True, text=True)
    assert r.returncode == 2
    assert "nowhere: not a sweep folder of the paper grid (no cells/)" in r.stderr
    r = subprocess.run([sys.executable, SCRIPT, grid, "--predictions", str(tmp_path), "--out", str(tmp_path / "o")],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert f"{tmp_path}/metrics.csv: cannot read: No such file or directory" in r.stderr
    bad = os.path.join(grid, "cells", "greedy_gq_3v3_marker", "seed1", "games.csv")
    with open(bad, "a") as f:
        f.write("40,marker,1,0,one,win\n")
    r = subprocess.run([sys.executable, SCRIPT, grid, "--out", str(tmp_path / "o")], capture_output=True, text=True)
    assert r.returncode == 2
    assert f"{bad}:42: expected the columns game and goal_difference as integers" in r.stderr
