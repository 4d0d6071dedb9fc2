# A lever of docs/EXPERIMENTS.md ("Then beat it"): Greedy-GQ(λ) at 5 vs 5 learning off-policy
# from the hand-tuned assignment. The behaviour takes the role the hand-tuned assignment gives
# the agent (the environment's hand_tuned_role signal) with probability 0.8, a uniformly random
# role otherwise; the target stays the greedy policy of the learned action values, and the
# values start pessimistic (-10) so that roles never tried are not preferred. Evaluate the
# greedy policy, not the behaviour:
#   horde run configs/experiments/demonstration_5v5.yaml environment.games=300 --out runs/demo
#   horde evaluate runs/demo --policy greedy --games 300
include: [../soccer/base/roles.yaml]
environment: {team_size: 5}
features:
  roles:
    type: tile_coder
    tilings: 16
    resolution: 16
    memory: 83334
    signals: [hb, bo, hbo, a1b, y1a1b, a1bx, a2b, y2a2b, a2bx, a3b, y3a3b, a3bx, a4b, y4a4b, a4bx, a5b,
              y5a5b, a5bx, c1b, c1bx, c2b, c2bx, c3b, c3bx, c4b, c4bx, c5b, c5bx]
policies:
  greedy: {type: greedy, demon: roles}
  behaviour:
    lua: |
      function(s)
        local p = {}
        for a = 1, 12 do p[a] = 0.2 / 12 end
        local advised = math.floor(s.hand_tuned_role + 0.5) + 1   -- action 0..11 -> index 1..12
        p[advised] = p[advised] + 0.8
        return p
      end
demons:
  - name: roles
    learner: {type: greedy_gq, alpha: 0.01, alpha_w: 0.00001, per_feature: true, trace_cap: 2000, initial_value: -10}
    question: {target: greedy, gamma: 0.8, r: paper_reward, z: goal_outcome}
    answer: {behaviour: behaviour, features: roles, lambda: 0.8}
run: {compare_with: none}
