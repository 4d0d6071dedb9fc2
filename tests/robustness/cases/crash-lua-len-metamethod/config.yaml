include: base.yaml
policies:
  lp: {file: policy.lua, function: policy}
demons:
  - name: v
    learner: {type: gtd, alpha: 0.01, alpha_w: 0.001}
    question: {target: lp}
