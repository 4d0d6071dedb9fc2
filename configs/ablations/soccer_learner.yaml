# Ablation: the learner of the role demon at 3 vs 3 against the marking team: Greedy-GQ(λ)
# (configs/soccer/greedy_gq_3v3.yaml: the `base` variant) against Off-PAC with the paper's
# settings (configs/soccer/base/off_pac.yaml: perturbed Gibbs behaviour, γ = 0.9, λ = 0.3).
# The off_pac variant resolves to exactly configs/soccer/off_pac_3v3.yaml with
# environment.opponents=marker (`horde diff` shows no difference); the shipped Off-PAC config
# alternates marker and scram_team, here both learners face the marking team only. Five seeds
# each, 100 games per series instead of 200; no hand-tuned replay (run.compare_with: none), no
# checkpoints. Run it with
#   horde sweep configs/ablations/soccer_learner.yaml --jobs 1
# Report: docs/ABLATIONS.md.
base: ../soccer/greedy_gq_3v3.yaml
overrides: [environment.games=100, run.compare_with=none, run.checkpoint_every=0]
variants:
  base: []
  off_pac:
    - "policies={behaviour: {type: perturbed_gibbs, demon: roles, probability: 0.01, beta: 0.5}}"
    - "demons.roles.learner={type: off_pac, alpha: 0.01, alpha_w: 0.000001, alpha_u: 0.001, per_feature: true, trace_cap: 2000}"
    - "demons.roles.question={target: behaviour, gamma: 0.9, r: paper_reward, z: goal_outcome}"
    - demons.roles.answer.lambda=0.3
seeds: range(1,6)
metrics:
  series.bins.last.mean_goal_difference: higher
  series.mean_goal_difference: higher
