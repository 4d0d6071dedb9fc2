# Baseline at 5 vs 5: SCRAM (MacAlpine, Price & Stone 2015): minimise the largest distance, then the sum of squares, against the marking team on the
# same game seeds as the learners (run.seed = 1). No demons: the strategy plays on its own.
#   horde run configs/soccer/scram_5v5.yaml [environment.opponents=scram_team]
include: [base/roles.yaml]
environment: {team_size: 5, team: scram}
run: {compare_with: none}
