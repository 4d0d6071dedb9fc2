# A lever of docs/EXPERIMENTS.md ("Then beat it"): Greedy-GQ(λ) over the hand-tuned advice. The
# role demon's only feature is a one-hot of the role the hand-tuned assignment gives the agent
# now (the environment's hand_tuned_role signal), so it learns a 12 × 12 table "advised role →
# role to take" whose diagonal is the hand-tuned assignment itself. The agents share
# one table (4× the data), explore with ε = 0.3, learn slowly (α = 0.001) over 3 000 games with
# γ = 0.95, and take a role at once when they stop being the striker, as the baselines do.
# The best learned policy of docs/EXPERIMENTS.md: level with hand-tuned at 5v5, below it at 7v7.
# Evaluate the greedy table, or the advice itself played through the learner's interface (a
# check that the interface costs nothing):
#   horde run configs/experiments/advice_table_5v5.yaml --out runs/advice
#   horde evaluate runs/advice --policy greedy --games 1000
#   horde evaluate runs/advice --policy advice --games 1000
include: [../soccer/base/roles.yaml]
environment: {team_size: 5, games: 3000, parameter_sharing: true, decide_on_striker_exit: true}
features:
  roles: {type: one_hot, signal: hand_tuned_role, size: 12}
policies:
  greedy: {type: greedy, demon: roles}
  behaviour: {type: epsilon_greedy, demon: roles, epsilon: 0.3}
  advice:
    lua: |
      function(s)
        local p = {}
        for a = 1, 12 do p[a] = 0 end
        p[math.floor(s.hand_tuned_role + 0.5) + 1] = 1   -- action 0..11 -> index 1..12
        return p
      end
demons:
  - name: roles
    learner: {type: greedy_gq, alpha: 0.001, alpha_w: 0, per_feature: true, trace_cap: 2000}
    question: {target: greedy, gamma: 0.95, r: paper_reward, z: goal_outcome}
    answer: {behaviour: behaviour, features: roles, lambda: 0.8}
run: {compare_with: none}
