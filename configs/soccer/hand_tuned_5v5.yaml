# Baseline at 5 vs 5: the paper's hand-tuned assignment (fixed role priorities, nearest free agent), against the marking team on the
# same game seeds as the learners (run.seed = 1). No demons: the strategy plays on its own.
#   horde run configs/soccer/hand_tuned_5v5.yaml [environment.opponents=scram_team]
include: [base/roles.yaml]
environment: {team_size: 5, team: hand_tuned}
run: {compare_with: none}
