# Role assignment learned by Off-PAC at 7 vs 7 (paper §6.2): the opponents alternate game by
# game between the two strongest scripted teams (round robin by game index). 38 state
# variables tiled for the critic and, hashed with the action, for the Gibbs actor.
# The paper says 30 variables at 7v7 but its own formula gives 38 = 3 + 3·7 + 2·7; this config
# uses all 38 (environment.state_variables.n_start=3 and m_max=6 give the 30 of match_7v7_30vars.yaml).
#   horde run configs/soccer/off_pac_7v7.yaml [run.seed=2]
include: [base/off_pac.yaml]
environment: {team_size: 7}
features:
  roles:
    type: tile_coder
    tilings: 16
    resolution: 16
    memory: 83334
    signals: [hb, bo, hbo, a1b, y1a1b, a1bx, a2b, y2a2b, a2bx, a3b, y3a3b, a3bx, a4b, y4a4b, a4bx, a5b,
              y5a5b, a5bx, a6b, y6a6b, a6bx, a7b, y7a7b, a7bx, c1b, c1bx, c2b, c2bx, c3b, c3bx, c4b,
              c4bx, c5b, c5bx, c6b, c6bx, c7b, c7bx]
