# Ablation: the trace decay λ of the Greedy-GQ(λ) controller `drive` on Mountain Car
# (configs/examples/mountain_car.yaml, whose λ is 0.9: the `base` variant), λ ∈ {0, 0.4, 0.8,
# 0.95}, ten seeds each, 50 episodes per run (the example runs 100). Run it with
#   horde sweep configs/ablations/mountain_car_lambda.yaml --jobs 2
# The report (docs/ABLATIONS.md) compares the mean episode length over the last tenth of the
# episodes (fewer steps to the goal is better) and over all episodes, and the controller's
# mean |TD error|, each variant paired seed by seed with the base.
base: ../examples/mountain_car.yaml
overrides: [run.episodes=50]
variants:
  base: []
parameters:
  demons.drive.answer.lambda: [0, 0.4, 0.8, 0.95]
seeds: range(1,11)
metrics:
  mean_episode_steps_last_tenth: lower
  mean_episode_steps: lower
  demons.drive.mean_abs_td_error: lower
