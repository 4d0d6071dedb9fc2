# Baseline at 3 vs 3: the paper's hand-tuned assignment (fixed role priorities, nearest free agent), against the marking team on the
# same game seeds as the learners (run.seed = 1). No demons: the strategy plays on its own.
#   horde run configs/soccer/hand_tuned_3v3.yaml [environment.opponents=scram_team]
include: [base/roles.yaml]
environment: {team_size: 3, team: hand_tuned}
run: {compare_with: none}
