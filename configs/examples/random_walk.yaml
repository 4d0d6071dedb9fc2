# Off-policy prediction on the 7-state random walk (Sutton & Barto example 6.2): the behaviour
# steps left or right with probability 0.5; the target policy goes left with probability 0.3.
# GTD(λ) learns v_π and GQ(λ) learns q_π from the behaviour's data, with tabular features;
# the closed-form λ-solution they approach (for tabular features, the true values) is checked
# by tests/apps/shipped_configs_test.cpp. Small step sizes: off-policy GQ(λ) converges slowly.
environment: {type: random_walk, states: 7}

features:
  tabular: {type: one_hot, signal: state, size: 9}

policies:
  behaviour: {type: fixed, distribution: [0.5, 0.5]}
  target: {type: fixed, distribution: [0.3, 0.7]}

templates:
  off_policy:
    question: {target: target, gamma: 1, r: reward, z: 0}
    answer: {behaviour: behaviour, features: tabular, lambda: 0.5}

demons:
  - name: v_target
    use: off_policy
    learner: {type: gtd, alpha: 0.005, alpha_w: 0.005}
  - name: q_target
    use: off_policy
    learner: {type: gq, alpha: 0.005, alpha_w: 0.005}
  - name: v_behaviour
    learner: {type: td, alpha: 0.005}
    question: {target: behaviour, gamma: 1, r: reward}
    answer: {behaviour: behaviour, features: tabular, lambda: 0.5}

run: {steps: 320000, seed: 1, log: {interval: 10000}}  # about 20 000 episodes
