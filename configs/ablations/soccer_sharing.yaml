# Ablation: parameter sharing of the role demon at 3 vs 3 against the marking team: the paper's
# independent learners (configs/soccer/greedy_gq_3v3.yaml, each of the 2 field players with its
# own weights: the `base` variant) against one set of weights that both agents update, each
# with its own trace, in turns (environment.parameter_sharing: true; soccer/role_series.h).
# Five seeds each, 100 games per series instead of 200; no hand-tuned replay
# (run.compare_with: none), no checkpoints. Run it with
#   horde sweep configs/ablations/soccer_sharing.yaml --jobs 1
# Report: docs/ABLATIONS.md.
base: ../soccer/greedy_gq_3v3.yaml
overrides: [environment.games=100, run.compare_with=none, run.checkpoint_every=0]
variants:
  base: []
  shared: [environment.parameter_sharing=true]
seeds: range(1,6)
metrics:
  series.bins.last.mean_goal_difference: higher
  series.mean_goal_difference: higher
