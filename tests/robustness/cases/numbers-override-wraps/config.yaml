# A small valid config the cases break: TD(λ) on the 7-state random walk.
environment: {type: random_walk, states: 7}
features:
  tabular: {type: one_hot, signal: state, size: 9}
policies:
  behaviour: {type: fixed, distribution: [0.5, 0.5]}
demons:
  - name: v
    learner: {type: td, alpha: 0.01}
    question: {target: behaviour, gamma: 0.9, r: reward}
    answer: {behaviour: behaviour, features: tabular, lambda: 0.5}
run: {steps: 200, seed: 1, log: {interval: 100}}
