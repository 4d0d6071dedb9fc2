# Greedy-GQ(λ) learns to drive the car up the hill (Sutton & Barto §10.1) while predictive
# demons learn beside it, off-policy, from the same stream: how soon the episode ends under
# the controller's own greedy policy (GQ), and the position and velocity a few steps ahead
# under the behaviour (nexting-style TD with timescales).
environment: {type: mountain_car, step_limit: 2000}

features:
  tiles:  # 8 joint tilings of 9x9 over (position, velocity), plus a bias
    type: tile_coder
    joint: true
    tilings: 8
    memory: 4096
    variables:
      - {signal: position, min: -1.2, max: 0.5, resolution: 9}
      - {signal: velocity, min: -0.07, max: 0.07, resolution: 9}

policies:
  greedy: {type: greedy, demon: drive}
  explore: {type: epsilon_greedy, demon: drive, epsilon: 0.0}

demons:
  - name: drive   # the controller: α_θ = 0.1 / active features, optimistic with zero weights
    learner: {type: greedy_gq, alpha: 0.1, alpha_w: 0.0, per_feature: true, trace_kind: replacing}
    question: {target: greedy, gamma: 1, r: reward}
    answer: {behaviour: explore, features: tiles, lambda: 0.9}

  - name: steps_to_go   # expected steps to the end of the episode under the greedy policy
    learner: {type: gq, alpha: 0.05, alpha_w: 0.0005, per_feature: true}
    question: {target: greedy, gamma: 1, r: 1}
    answer: {behaviour: explore, features: tiles, lambda: 0.8}

  - name: position_soon   # position about 10 steps ahead, under the behaviour
    learner: {type: td, alpha: 0.1, per_feature: true}
    question: {target: explore, gamma: {type: timescale, steps: 10}, r: {type: scaled, signal: position, scale: 0.1}}
    answer: {behaviour: explore, features: tiles, lambda: 0.7}

  - name: speed_soon   # |velocity| about 10 steps ahead, written in Lua
    learner: {type: td, alpha: 0.1, per_feature: true}
    question:
      target: explore
      gamma: {type: timescale, steps: 10}
      r: {lua: "function(s) return 0.1 * math.abs(s.velocity) / 0.07 end"}
    answer: {behaviour: explore, features: tiles, lambda: 0.7}

run: {episodes: 100, steps: 0, seed: 1, log: {interval: 1000}}
