include: [middle.yaml]
demons:
  - name: b
    answer: {lambda: 0.3}
  - name: c
    learner: {type: td, alpha: 0.3}
    question: {target: random, gamma: 0.0, r: goal}
    answer: {behaviour: random, features: tiles}
run:
  seed: 3
