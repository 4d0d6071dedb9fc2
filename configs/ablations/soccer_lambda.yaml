# Ablation: the trace decay λ of the Greedy-GQ(λ) role demon `roles` at 3 vs 3 against the
# marking team (configs/soccer/greedy_gq_3v3.yaml, whose λ is 0.8: the `base` variant),
# λ ∈ {0, 0.4}, five seeds each, 100 games per series instead of 200 (to fit a 2-core machine);
# no hand-tuned replay beside each cell (run.compare_with: none), no checkpoints. Run it with
#   horde sweep configs/ablations/soccer_lambda.yaml --jobs 1
# Report: docs/ABLATIONS.md (mean goal difference over the series and over its last 20 games).
base: ../soccer/greedy_gq_3v3.yaml
overrides: [environment.games=100, run.compare_with=none, run.checkpoint_every=0]
variants:
  base: []
parameters:
  demons.roles.answer.lambda: [0, 0.4]
seeds: range(1,6)
metrics:
  series.bins.last.mean_goal_difference: higher
  series.mean_goal_difference: higher
