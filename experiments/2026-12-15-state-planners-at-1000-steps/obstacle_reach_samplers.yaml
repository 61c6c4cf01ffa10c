# Sampler ablation on the held-out `test` panel, unperturbed: Diffuser with the reference's DDPM
# (100 steps) against the default DDIM (10 steps), on the same checkpoint.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_samplers.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser_ddim10: outputs/train/obstacle_reach_diffuser --num_candidates=1 --warm_start=false
  diffuser_ddpm100: outputs/train/obstacle_reach_diffuser --noise_scheduler_type=DDPM --num_inference_steps=100 --num_candidates=1 --warm_start=false
seeds: test
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_samplers
