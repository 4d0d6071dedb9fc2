# A small complete config: the fixture most tests start from.
environment:
  type: random_walk
signals:
  progress: {lua: "function(s) return s.ball_dx - 0.01 end"}
features:
  tiles: {type: tile_coder, tilings: 4, signals: [x]}
policies:
  random: {type: uniform}
demons:
  - name: pred
    learner: {type: td, alpha: 0.1}
    question: {target: random, gamma: 0.9, r: progress}
    answer: {behaviour: random, features: tiles, lambda: 0.8}
  - name: role
    learner: {type: gtd, alpha: 0.01, alpha_w: 0.0001}
    question: {target: random, gamma: {type: terminate_when, signal: goal}, r: reward, z: 100}
    answer: {behaviour: random, features: tiles}
run:
  steps: 1000
  seed: 7
