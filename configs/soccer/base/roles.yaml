# What every role-assignment config shares (paper §4-5): the environment, the paper's reward and
# terminal outcome written from the environment's per-agent signals, and the run settings.
# The configs beside this folder include it and add the team size, the features and the demons.
include: [../sim.yaml]     # every simulator parameter, with its source (paths are relative to this file)
environment:
  type: soccer_roles
  opponents: marker        # one of the two strongest scripted teams (soccer/README.md)
  games: 200
  parameter_sharing: false # each agent its own weights, as in the paper; true: one set for the team

signals:
  # r per decision interval: ball Δx − 0.01 per cycle − 5 if a teammate is within 1.5 m.
  paper_reward: {type: sum, signals: [ball_dx, cycles, crowded], weights: [1, -0.01, -5]}
  # z on a goal: +100 scored, −100 conceded (paid where the interval terminates).
  goal_outcome: {type: sum, signals: [goal_for, goal_against], weights: [100, -100]}

run:
  seed: 1
  compare_with: hand_tuned   # hand-tuned roles on the same game seeds, reported beside ours
  bin_games: 20
  log: {interval: 10}        # metrics.csv rows every 10 games
  checkpoint_every: 100      # games; the last one keeps the learned weights for `horde evaluate`
