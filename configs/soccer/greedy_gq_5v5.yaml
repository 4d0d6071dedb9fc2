# Role assignment learned by Greedy-GQ(λ) at 5 vs 5 against the marking team (paper §6.1): each
# of the 4 field players learns its own role demon. 28 state variables (teammates 1-5, 5
# opponents): 448 active tiles + bias.
#   horde run configs/soccer/greedy_gq_5v5.yaml [environment.opponents=scram_team] [run.seed=2]
include: [base/greedy_gq.yaml]
environment: {team_size: 5}
features:
  roles:
    type: tile_coder
    tilings: 16
    resolution: 16
    memory: 83334
    signals: [hb, bo, hbo, a1b, y1a1b, a1bx, a2b, y2a2b, a2bx, a3b, y3a3b, a3bx, a4b, y4a4b, a4bx, a5b,
              y5a5b, a5bx, c1b, c1bx, c2b, c2bx, c3b, c3bx, c4b, c4bx, c5b, c5bx]
