# Ablation: the state variables the Greedy-GQ(λ) role demon tiles (features.roles.signals) at
# 3 vs 3 against the marking team (configs/soccer/greedy_gq_3v3.yaml: the `base` variant, all
# 18 variables, 288 active tiles + bias): without the 6 opponent variables (c1b c1bx c2b c2bx
# c3b c3bx: 12 variables, 192 + bias) and without the 9 teammate variables (a1b y1a1b a1bx ...
# a3bx: 9 variables, 144 + bias); the step size stays 0.01 / active features. Five seeds each,
# 100 games per series instead of 200; no hand-tuned replay (run.compare_with: none), no
# checkpoints. Run it with
#   horde sweep configs/ablations/soccer_state.yaml --jobs 1
# Report: docs/ABLATIONS.md.
base: ../soccer/greedy_gq_3v3.yaml
overrides: [environment.games=100, run.compare_with=none, run.checkpoint_every=0]
variants:
  base: []
  no_opponents: ["features.roles.signals=[hb, bo, hbo, a1b, y1a1b, a1bx, a2b, y2a2b, a2bx, a3b, y3a3b, a3bx]"]
  no_teammates: ["features.roles.signals=[hb, bo, hbo, c1b, c1bx, c2b, c2bx, c3b, c3bx]"]
seeds: range(1,6)
metrics:
  series.bins.last.mean_goal_difference: higher
  series.mean_goal_difference: higher
