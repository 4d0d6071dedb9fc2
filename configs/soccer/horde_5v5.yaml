# The flagship Horde at 5 vs 5: the paper's Greedy-GQ(λ) role demon (greedy_gq_5v5.yaml) and,
# beside it in every learning agent, 300 predictive demons (base/predictions.lua): each of the
# 12 roles as target policy × 5 cumulants (ball Δx, goal for, goal against, becoming striker,
# crowding) × 5 timescales (γ 0.5-0.95), off-policy GTD(λ) from the role demon's behaviour.
# RUPEE is logged for every demon; summary.json says which predictions have been learned.
#   horde run configs/soccer/horde_5v5.yaml [environment.games=50]
include: [greedy_gq_5v5.yaml, base/predictions.lua]
