# 7 vs 7: our hand-tuned role assignment against the marking team (one of the two
# strongest scripted opponents, see soccer/README.md). Run: horde-soccer-match configs/soccer/match_7v7.yaml games=100 seed=1
sim: configs/soccer/sim.yaml
left: hand_tuned
right: marker
team_size: 7
games: 200
seed: 1
# Paper's state variables: teammates by uniform number n_start..n_end, m_max nearest opponents.
# 3 + 3 (n_end - n_start + 1) + 2 m_max variables = 38 (active tiles at 16 tilings: 608 + bias).
state_variables:
  n_start: 1
  n_end: 7
  m_max: 7
