# Diffuser's warm start at 3 reverse steps (--warm_start_timestep=29) beside its default of 4 on the test panel, run
# once after experiments/2026-12-21-diffuser-warm-start-steps/obstacle_reach_validation_wide_diffuser_warm_start_3_steps.yaml and choosing nothing. The default row
# repeats the headline's diffuser rows (obstacle_reach_4000_hold_headline.yaml: 98% / 2% clean, 86% / 24% noisy).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-diffuser-warm-start-steps/obstacle_reach_4000_hold_diffuser_warm_start_3_steps.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser: outputs/train/obstacle_reach_diffuser_hold_4000
  diffuser_warm_3_steps: outputs/train/obstacle_reach_diffuser_hold_4000 --warm_start_timestep=29
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_diffuser_warm_start_3_steps
