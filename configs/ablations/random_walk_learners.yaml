# Ablation: the learner of the off-policy demon `v_target` of configs/examples/random_walk.yaml
# (the 7-state random walk; behaviour 0.5/0.5, target 0.3/0.7): GTD(λ) in the base, against
# emphatic TD(λ) and off-policy TD(λ) (GTD(λ) without its gradient correction, alpha_w = 0:
# importance-sampled TD), all with step size 0.005 and λ = 0.5; ten seeds, 100 000 steps.
# (A plain `td` learner is refused here: it is on-policy and v_target's target is not the
# behaviour.)
# Compared by the error to the closed-form answer (value_error: RMS over the 7 states of the
# prediction minus v_π, apps/horde/value_error.h), RUPEE (White 2015, switched on for every
# demon) and the mean |TD error|. Run it with
#   horde sweep configs/ablations/random_walk_learners.yaml --jobs 2
# Report: docs/ABLATIONS.md.
base: ../examples/random_walk.yaml
overrides: [run.steps=100000, "run.log.metrics=[prediction, td_error, rupee]"]
variants:
  base: []
  emphatic_td: ["demons.v_target.learner={type: emphatic_td, alpha: 0.005}"]
  off_policy_td: [demons.v_target.learner.alpha_w=0]
seeds: range(1,11)
metrics:
  demons.v_target.value_error: lower
  demons.v_target.rupee: lower
  demons.v_target.mean_abs_td_error: lower
