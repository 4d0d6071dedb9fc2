# Baird's counterexample (Sutton & Barto 2nd ed. §11.2): seven states, eight linear features,
# behaviour dashed 6/7 / solid 1/7, target always solid, γ = 0.99, reward 0, so the true
# values are all 0. Started from w₀ = (1,1,1,1,1,1,10,1), off-policy semi-gradient TD(0)
# diverges while TDC (GTD(0)) stays bounded and drives the projected Bellman error towards 0;
# tests/apps/shipped_configs_test.cpp checks both from this file.
environment: {type: baird}

features:
  baird:  # row s = the book's feature vector of state s (0-based; state 6 is the book's 7)
    type: table
    signal: state
    width: 8
    values: [2, 0, 0, 0, 0, 0, 0, 1,
             0, 2, 0, 0, 0, 0, 0, 1,
             0, 0, 2, 0, 0, 0, 0, 1,
             0, 0, 0, 2, 0, 0, 0, 1,
             0, 0, 0, 0, 2, 0, 0, 1,
             0, 0, 0, 0, 0, 2, 0, 1,
             0, 0, 0, 0, 0, 0, 1, 2]

policies:
  behaviour: {type: fixed, distribution: [0.857142857142857, 0.142857142857143]}  # dashed, solid
  solid: {type: constant_action, action: 1}

templates:
  from_w0:
    learner: {initial_weights: [1, 1, 1, 1, 1, 1, 10, 1]}
    question: {target: solid, gamma: 0.99, r: 0}
    answer: {behaviour: behaviour, features: baird, lambda: 0}

demons:
  - name: semi_gradient_td   # GTD(0) without its correction (α_w = 0) is off-policy semi-gradient TD(0)
    use: from_w0
    learner: {type: gtd, alpha: 0.01, alpha_w: 0}
  - name: tdc                # GTD(0) = TDC, the paper's α and β
    use: from_w0
    learner: {type: gtd, alpha: 0.005, alpha_w: 0.05}

run: {steps: 5000, seed: 1, log: {interval: 500}}
