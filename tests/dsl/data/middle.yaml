include: base.yaml
environment:
  states: 9
run:
  seed: 2
