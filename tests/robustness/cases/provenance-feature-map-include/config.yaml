include: base.yaml
features:
  tiles: {tilings: 3}
