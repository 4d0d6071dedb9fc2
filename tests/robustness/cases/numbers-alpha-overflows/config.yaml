include: base.yaml
demons:
  - name: v
    learner: {type: td, alpha: 1e400}
