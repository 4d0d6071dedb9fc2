# Baseline at 7 vs 7: the static assignment by uniform number, against the marking team on the
# same game seeds as the learners (run.seed = 1). No demons: the strategy plays on its own.
#   horde run configs/soccer/static_7v7.yaml [environment.opponents=scram_team]
include: [base/roles.yaml]
environment: {team_size: 7, team: static}
run: {compare_with: none}
