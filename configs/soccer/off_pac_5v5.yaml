# Role assignment learned by Off-PAC at 5 vs 5 (paper §6.2): the opponents alternate game by
# game between the two strongest scripted teams (round robin by game index). 28 state
# variables tiled for the critic and, hashed with the action, for the Gibbs actor.
#   horde run configs/soccer/off_pac_5v5.yaml [run.seed=2]
include: [base/off_pac.yaml]
environment: {team_size: 5}
features:
  roles:
    type: tile_coder
    tilings: 16
    resolution: 16
    memory: 83334
    signals: [hb, bo, hbo, a1b, y1a1b, a1bx, a2b, y2a2b, a2bx, a3b, y3a3b, a3bx, a4b, y4a4b, a4bx, a5b,
              y5a5b, a5bx, c1b, c1bx, c2b, c2bx, c3b, c3bx, c4b, c4bx, c5b, c5bx]
