environment: {type: mountain_car}
features:
  tiles:
    type: tile_coder
    tilings: 4
    variables: [{signal: position, min: -1.2, max: 0.5}]
policies: {explore: {type: uniform}}
demons:
  - {name: pos, learner: {type: td, alpha: 0.1}, question: {target: explore, gamma: 0.9, r: position}, answer: {behaviour: explore, features: tiles}}
