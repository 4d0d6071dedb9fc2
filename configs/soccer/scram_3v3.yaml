# Baseline at 3 vs 3: SCRAM (MacAlpine, Price & Stone 2015): minimise the largest distance, then the sum of squares, against the marking team on the
# same game seeds as the learners (run.seed = 1). No demons: the strategy plays on its own.
#   horde run configs/soccer/scram_3v3.yaml [environment.opponents=scram_team]
include: [base/roles.yaml]
environment: {team_size: 3, team: scram}
run: {compare_with: none}
