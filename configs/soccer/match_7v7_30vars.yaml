# 7 vs 7 with the 30 state variables the paper's text states (its tile count, 608 = 16 x 38,
# matches match_7v7.yaml instead): teammates 3..7 (the goalie and uniform 2 left out) and the
# 6 opponents nearest the ball: 3 + 3 x 5 + 2 x 6 = 30.
sim: configs/soccer/sim.yaml
left: hand_tuned
right: marker
team_size: 7
games: 200
seed: 1
state_variables:
  n_start: 3
  n_end: 7
  m_max: 6
