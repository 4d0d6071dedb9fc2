environment:
  type: random_walk
	states: 7
