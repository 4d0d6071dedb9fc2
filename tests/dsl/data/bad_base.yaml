environment:
  type: random_walk
  statez: 5
demons: []
