environment: {type: random_walk}
features:
  tiles: {type: tile_coder}
policies:
  random: {type: uniform}
signals:
  progress: {file: rewards.lua, function: progress}
demons:
  - name: goal
    learner: {type: td, alpha: 0.1}
    question: {target: random, gamma: 0.9, r: {file: rewards.lua, function: goal_bonus}}
    answer: {behaviour: random, features: tiles}
