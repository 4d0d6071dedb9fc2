environment: {type: mountain_car}
features:
  tiles: {type: tile_coder, tilings: 8, variables: [{signal: position, min: -1.2, max: 0.5}], memory: 2000000000}
policies: {explore: {type: uniform}}
demons:
  - {name: q, learner: {type: gq, alpha: 0.01, alpha_w: 0.001}, question: {target: explore, gamma: 0.9, r: reward}, answer: {behaviour: explore, features: tiles}}
