# Base of the composition tests.
environment:
  type: random_walk
  states: 5
features:
  tiles: {type: tile_coder}
policies:
  random: {type: uniform}
demons:
  - name: a
    learner: {type: td, alpha: 0.1}
    question: {target: random, gamma: 0.9, r: x}
    answer: {behaviour: random, features: tiles, lambda: 0.5}
  - name: b
    learner: {type: td, alpha: 0.2}
    question: {target: random, gamma: 0.5, r: reward}
    answer: {behaviour: random, features: tiles}
run:
  steps: 100
  seed: 1
