include:
  - base.yaml
  - no_such_base.yaml
