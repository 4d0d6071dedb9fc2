# Ablation: the initial weights of the Greedy-GQ(λ) role demon at 3 vs 3 against the marking
# team (configs/soccer/greedy_gq_3v3.yaml): 0, as in the paper (the `base` variant), against a
# pessimistic start, every action value −5 (demons.roles.learner.initial_value=-5); five
# seeds each, 100 games per series instead of 200; no hand-tuned replay
# (run.compare_with: none), no checkpoints. Run it with
#   horde sweep configs/ablations/soccer_start.yaml --jobs 1
# Report: docs/ABLATIONS.md.
base: ../soccer/greedy_gq_3v3.yaml
overrides: [environment.games=100, run.compare_with=none, run.checkpoint_every=0]
variants:
  base: []
  pessimistic_start: [demons.roles.learner.initial_value=-5]
seeds: range(1,6)
metrics:
  series.bins.last.mean_goal_difference: higher
  series.mean_goal_difference: higher
