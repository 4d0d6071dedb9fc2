# The paper's Off-PAC role demon (§5.2, Algorithm 2): γ = 0.9, λ = 0.3 for critic and actor,
# α_v = 0.01 / active, α_w = 0.0001 α_v, α_u = 0.001 / active; the behaviour is the learned
# Gibbs policy perturbed with probability 0.01 by β = 0.5. The opponents alternate game by game
# between the two strongest scripted teams, as in the paper.
include: [roles.yaml]
environment: {opponents: [marker, scram_team]}

policies:
  behaviour: {type: perturbed_gibbs, demon: roles, probability: 0.01, beta: 0.5}

demons:
  - name: roles
    learner: {type: off_pac, alpha: 0.01, alpha_w: 0.000001, alpha_u: 0.001, per_feature: true, trace_cap: 2000}
    question: {target: behaviour, gamma: 0.9, r: paper_reward, z: goal_outcome}
    answer: {behaviour: behaviour, features: roles, lambda: 0.3}
