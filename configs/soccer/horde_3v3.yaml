# The flagship Horde at 3 vs 3: the paper's Greedy-GQ(λ) role demon (greedy_gq_3v3.yaml) and,
# beside it in every learning agent, 300 predictive demons (base/predictions.lua): each of the
# 12 roles as target policy × 5 cumulants (ball Δx, goal for, goal against, becoming striker,
# crowding) × 5 timescales (γ 0.5-0.95), off-policy GTD(λ) from the role demon's behaviour.
# RUPEE is logged for every demon; summary.json says which predictions have been learned.
#   horde run configs/soccer/horde_3v3.yaml [environment.games=50]
include: [greedy_gq_3v3.yaml, base/predictions.lua]
# One departure from the paper's role demon: values start at -5 = -1/(1-γ) (the return of
# the cycle penalty alone) instead of zero. Zero weights are optimistic here (every return is
# negative), so the greedy policy keeps trying the least-tried role. With seed 1 this start
# ends the 200 games level with hand-tuned (-0.45 against -0.43 goals per game; from zero
# -0.91); over 5 seeds of 100 games the gain is within the noise (docs/ABLATIONS.md).
demons:
  - name: roles
    learner: {initial_value: -5}
