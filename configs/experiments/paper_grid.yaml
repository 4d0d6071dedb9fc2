# The paper's experiments (Abeyruwan, Seekircher & Visser, §6) on our simulator: Greedy-GQ(λ)
# against each of the two strongest scripted opponents, Off-PAC against both in round robin
# (game by game, as the paper's §6.2), at 3v3, 5v5 and 7v7, five seeds, 200 games each, and the
# three fixed assignments (hand-tuned, SCRAM, static) on the same game seeds. A game's seeds
# depend on (run.seed, game index) only, so the round-robin baselines are the per-opponent
# baseline cells' games of the matching opponent (scripts/experiments.py assembles them).
#   horde sweep configs/experiments/paper_grid.yaml --out experiments/paper_grid   # --jobs N, default: all cores
#   horde sweep --resume experiments/paper_grid                                    # after a stop
#   /usr/bin/python3 scripts/experiments.py experiments/paper_grid                 # table and plots
# Report: docs/EXPERIMENTS.md.
overrides: [run.compare_with=none]   # the baselines are cells of their own
variants:
  greedy_gq_3v3_marker: {config: ../soccer/greedy_gq_3v3.yaml, overrides: [environment.opponents=marker]}
  greedy_gq_3v3_scram_team: {config: ../soccer/greedy_gq_3v3.yaml, overrides: [environment.opponents=scram_team]}
  off_pac_3v3: {config: ../soccer/off_pac_3v3.yaml}
  greedy_gq_5v5_marker: {config: ../soccer/greedy_gq_5v5.yaml, overrides: [environment.opponents=marker]}
  greedy_gq_5v5_scram_team: {config: ../soccer/greedy_gq_5v5.yaml, overrides: [environment.opponents=scram_team]}
  off_pac_5v5: {config: ../soccer/off_pac_5v5.yaml}
  greedy_gq_7v7_marker: {config: ../soccer/greedy_gq_7v7.yaml, overrides: [environment.opponents=marker]}
  greedy_gq_7v7_scram_team: {config: ../soccer/greedy_gq_7v7.yaml, overrides: [environment.opponents=scram_team]}
  off_pac_7v7: {config: ../soccer/off_pac_7v7.yaml}
  hand_tuned_3v3_marker: {config: ../soccer/hand_tuned_3v3.yaml, overrides: [environment.opponents=marker]}
  hand_tuned_3v3_scram_team: {config: ../soccer/hand_tuned_3v3.yaml, overrides: [environment.opponents=scram_team]}
  scram_3v3_marker: {config: ../soccer/scram_3v3.yaml, overrides: [environment.opponents=marker]}
  scram_3v3_scram_team: {config: ../soccer/scram_3v3.yaml, overrides: [environment.opponents=scram_team]}
  static_3v3_marker: {config: ../soccer/static_3v3.yaml, overrides: [environment.opponents=marker]}
  static_3v3_scram_team: {config: ../soccer/static_3v3.yaml, overrides: [environment.opponents=scram_team]}
  hand_tuned_5v5_marker: {config: ../soccer/hand_tuned_5v5.yaml, overrides: [environment.opponents=marker]}
  hand_tuned_5v5_scram_team: {config: ../soccer/hand_tuned_5v5.yaml, overrides: [environment.opponents=scram_team]}
  scram_5v5_marker: {config: ../soccer/scram_5v5.yaml, overrides: [environment.opponents=marker]}
  scram_5v5_scram_team: {config: ../soccer/scram_5v5.yaml, overrides: [environment.opponents=scram_team]}
  static_5v5_marker: {config: ../soccer/static_5v5.yaml, overrides: [environment.opponents=marker]}
  static_5v5_scram_team: {config: ../soccer/static_5v5.yaml, overrides: [environment.opponents=scram_team]}
  hand_tuned_7v7_marker: {config: ../soccer/hand_tuned_7v7.yaml, overrides: [environment.opponents=marker]}
  hand_tuned_7v7_scram_team: {config: ../soccer/hand_tuned_7v7.yaml, overrides: [environment.opponents=scram_team]}
  scram_7v7_marker: {config: ../soccer/scram_7v7.yaml, overrides: [environment.opponents=marker]}
  scram_7v7_scram_team: {config: ../soccer/scram_7v7.yaml, overrides: [environment.opponents=scram_team]}
  static_7v7_marker: {config: ../soccer/static_7v7.yaml, overrides: [environment.opponents=marker]}
  static_7v7_scram_team: {config: ../soccer/static_7v7.yaml, overrides: [environment.opponents=scram_team]}
seeds: range(1,6)
metrics:
  series.mean_goal_difference: higher
  series.bins.last.mean_goal_difference: higher
baseline: hand_tuned_5v5_marker
