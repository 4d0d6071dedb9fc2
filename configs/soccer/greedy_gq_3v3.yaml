# Role assignment learned by Greedy-GQ(λ) at 3 vs 3 against the marking team (paper §6.1): each
# of the 2 field players learns its own role demon. 18 state variables (teammates 1-3, 3
# opponents): 288 active tiles + bias.
#   horde run configs/soccer/greedy_gq_3v3.yaml [environment.opponents=scram_team] [run.seed=2]
include: [base/greedy_gq.yaml]
environment: {team_size: 3}
features:
  roles:
    type: tile_coder
    tilings: 16
    resolution: 16
    memory: 83334
    signals: [hb, bo, hbo, a1b, y1a1b, a1bx, a2b, y2a2b, a2bx, a3b, y3a3b, a3bx, c1b, c1bx, c2b, c2bx,
              c3b, c3bx]
