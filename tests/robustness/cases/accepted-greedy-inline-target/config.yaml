environment: {type: mountain_car}
features: {tiles: {type: tile_coder, tilings: 4, variables: [{signal: position, min: -1.2, max: 0.6}]}}
policies:
  explore: {type: epsilon_greedy, demon: drive, epsilon: 0.1}
demons:
  - name: drive
    learner: {type: greedy_gq, alpha: 0.1, alpha_w: 0.0}
    question: {target: {type: greedy, demon: drive}, gamma: 0.99, r: reward}
    answer: {behaviour: explore, features: tiles, lambda: 0.8}
run: {steps: 100}
