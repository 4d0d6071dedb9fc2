# Ablation: the terms of the paper's reward r = ball Δx − 0.01 per cycle − 5 if crowded
# (signals.paper_reward, configs/soccer/base/roles.yaml) for the Greedy-GQ(λ) role demon at
# 3 vs 3 against the marking team (configs/soccer/greedy_gq_3v3.yaml: the `base` variant):
# without the crowding penalty, and without the per-cycle penalty; five seeds each, 100 games
# per series instead of 200; no hand-tuned replay (run.compare_with: none), no checkpoints.
#   horde sweep configs/ablations/soccer_reward.yaml --jobs 1
# Report: docs/ABLATIONS.md.
base: ../soccer/greedy_gq_3v3.yaml
overrides: [environment.games=100, run.compare_with=none, run.checkpoint_every=0]
variants:
  base: []
  no_crowding_penalty: ["signals.paper_reward.weights=[1, -0.01, 0]"]
  no_cycle_penalty: ["signals.paper_reward.weights=[1, 0, -5]"]
seeds: range(1,6)
metrics:
  series.bins.last.mean_goal_difference: higher
  series.mean_goal_difference: higher
