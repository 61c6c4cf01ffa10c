# The unit-free head for noisy sensors at 0.03 of each range, w = 3.0 (two trainings) on the test panel, run once after
# experiments/2026-12-21-head-noise-in-range-units/obstacle_reach_validation_wide_decision_diffuser_range_noise_003.yaml and choosing nothing. Issue 19's rule, per
# row: success within Diffuser's interval (clean 98% [90, 100]; obs_noise 86% [74, 93]) and collisions at most
# Diffuser's (clean 1 episode, obs_noise 12 of 50; experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_4000_hold_id_state_noise.yaml, same seeds).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-head-noise-in-range-units/obstacle_reach_4000_hold_id_range_noise_003.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_range_noise_003_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_range_noise_003_4000 --state_filter_gain=0.5 --guidance_weight=3.0
  dd_range_noise_003_seed1001_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_range_noise_003_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_id_range_noise_003
