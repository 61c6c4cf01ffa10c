# Few-step sampling on the `validation` panel (2000000-2000049), disjoint from the `test` panel of
# the README's tables: closed-loop success against the number of denoising steps for Diffuser
# (one candidate, so that only the sampler differs): DDIM 2, 4, 10 (the default), 20 and the
# reference's DDPM 100, all with trailing timestep spacing (the first step starts from pure noise).
# The default `num_inference_steps` is the fewest steps whose success is within the interval of the best.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_steps.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser_ddim2: outputs/train/obstacle_reach_diffuser --num_candidates=1 --num_inference_steps=2 --warm_start=false
  diffuser_ddim4: outputs/train/obstacle_reach_diffuser --num_candidates=1 --num_inference_steps=4 --warm_start=false
  diffuser_ddim10: outputs/train/obstacle_reach_diffuser --num_candidates=1 --num_inference_steps=10 --warm_start=false
  diffuser_ddim20: outputs/train/obstacle_reach_diffuser --num_candidates=1 --num_inference_steps=20 --warm_start=false
  diffuser_ddpm100: outputs/train/obstacle_reach_diffuser --num_candidates=1 --noise_scheduler_type=DDPM --num_inference_steps=100 --warm_start=false
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_steps
