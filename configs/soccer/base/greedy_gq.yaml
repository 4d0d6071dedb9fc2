# The paper's Greedy-GQ(λ) role demon (§5.1, Algorithm 1): γ = 0.8, λ = 0.8, ε-greedy 0.05,
# α_θ = 0.01 / active features, α_w = 0.001 α_θ, traces capped at 2000 entries. The features
# are each state variable tiled on its own, 16 tilings, plus a bias; the paper hashes the
# state-action features into 10^6 + 1 weights, so the state features here use 83 334 (× 12
# actions = 1 000 008 weights of θ).
include: [roles.yaml]

policies:
  greedy: {type: greedy, demon: roles}
  behaviour: {type: epsilon_greedy, demon: roles, epsilon: 0.05}

demons:
  - name: roles
    learner: {type: greedy_gq, alpha: 0.01, alpha_w: 0.00001, per_feature: true, trace_cap: 2000}
    question: {target: greedy, gamma: 0.8, r: paper_reward, z: goal_outcome}
    answer: {behaviour: behaviour, features: roles, lambda: 0.8}
