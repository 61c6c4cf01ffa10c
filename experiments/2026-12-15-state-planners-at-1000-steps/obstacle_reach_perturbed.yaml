# The comparison of experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach.yaml under perturbations, on the same held-out
# `test` panel: 2 cm of observation noise and a 2-step action delay, applied identically to every row
# (the expert under both is in experiments/2026-12-15-state-planners-at-1000-steps/baselines.yaml).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_perturbed.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffusion: outputs/train/obstacle_reach_diffusion
  diffuser: outputs/train/obstacle_reach_diffuser --num_candidates=1 --warm_start=false
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser --guidance_weight=1.2
  mpc: builtin
seeds: test
perturbations:
  - obs_noise=0.02
  - action_delay=2
output_dir: outputs/eval/obstacle_reach_perturbed
