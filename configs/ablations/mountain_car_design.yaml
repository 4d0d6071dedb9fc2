# Ablation: two design choices of configs/examples/mountain_car.yaml's controller `drive`
# (Greedy-GQ(λ), λ = 0.9): the trace kind (replacing in the base, accumulating here) and the
# number of tilings of the shared tile coder (8 in the base; 4 and 16 here; the step size
# stays 0.1 / active features). Ten seeds each, 50 episodes per run. Run it with
#   horde sweep configs/ablations/mountain_car_design.yaml --jobs 2
# Report: docs/ABLATIONS.md.
base: ../examples/mountain_car.yaml
overrides: [run.episodes=50]
variants:
  base: []
  accumulating_trace: [demons.drive.learner.trace_kind=accumulating]
parameters:
  features.tiles.tilings: [4, 16]
seeds: range(1,11)
metrics:
  mean_episode_steps_last_tenth: lower
  mean_episode_steps: lower
