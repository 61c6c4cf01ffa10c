# Sampler and candidate ablations on the held-out `test` panel, unperturbed: DDPM with 100 steps
# against the default DDIM, one candidate against 16, for both planners.
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_samplers.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser_ddim10: outputs/train/obstacle_reach_diffuser
  diffuser_ddpm100: outputs/train/obstacle_reach_diffuser --noise_scheduler_type=DDPM --num_inference_steps=100
  diffuser_16_candidates: outputs/train/obstacle_reach_diffuser --num_candidates=16
  decision_diffuser_16_candidates: outputs/train/obstacle_reach_decision_diffuser --num_candidates=16
seeds: test
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_samplers
