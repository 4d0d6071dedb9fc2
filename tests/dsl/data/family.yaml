# A demon family declared once with a template.
include: base.yaml
templates:
  nexting:
    learner: {type: td, alpha: 0.1}
    question: {target: random, r: x}
    answer: {behaviour: random, features: tiles, lambda: 0.9}
demons:
  - {name: n1, use: nexting, question: {gamma: 0.5}}
  - {name: n2, use: nexting, question: {gamma: 0.9}}
