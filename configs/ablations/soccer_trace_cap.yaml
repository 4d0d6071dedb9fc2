# Ablation: the trace cap of the Greedy-GQ(λ) role demon at 3 vs 3 against the marking team
# (configs/soccer/greedy_gq_3v3.yaml: at most 2000 stored trace entries, as in the paper: the
# `base` variant) against an uncapped trace: a cap of 1 000 000 entries, which never binds
# (entries still fall out below trace_threshold 1e-8: after about 45 decisions at γλρ ≈ 0.67
# on greedy actions, at once when a non-greedy action cuts the trace; at most about 45 × 289 = 13 000
# entries). Five seeds each, 100 games per series instead of 200; no hand-tuned replay
# (run.compare_with: none), no checkpoints. Run it with
#   horde sweep configs/ablations/soccer_trace_cap.yaml --jobs 1
# Report: docs/ABLATIONS.md.
base: ../soccer/greedy_gq_3v3.yaml
overrides: [environment.games=100, run.compare_with=none, run.checkpoint_every=0]
variants:
  base: []
  uncapped: [demons.roles.learner.trace_cap=1000000]
seeds: range(1,6)
metrics:
  series.bins.last.mean_goal_difference: higher
  series.mean_goal_difference: higher
