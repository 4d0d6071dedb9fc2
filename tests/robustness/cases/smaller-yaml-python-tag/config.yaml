environment: !!python/object {type: random_walk}
