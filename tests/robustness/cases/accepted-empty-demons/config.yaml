environment: {type: random_walk}
demons: []
