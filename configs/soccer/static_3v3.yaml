# Baseline at 3 vs 3: the static assignment by uniform number, against the marking team on the
# same game seeds as the learners (run.seed = 1). No demons: the strategy plays on its own.
#   horde run configs/soccer/static_3v3.yaml [environment.opponents=scram_team]
include: [base/roles.yaml]
environment: {team_size: 3, team: static}
run: {compare_with: none}
