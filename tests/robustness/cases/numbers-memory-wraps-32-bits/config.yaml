environment: {type: mountain_car}
features:
  tiles: {type: tile_coder, tilings: 4, variables: [{signal: position, min: -1.2, max: 0.6}], memory: 4294967296}
