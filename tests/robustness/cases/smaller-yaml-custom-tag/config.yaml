include: base.yaml
features:
  tabular: !point {type: one_hot, signal: state, size: 9}
