# The default head at w = 3.0, two trainings, on the test panel, run once after
# experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_wide_decision_diffuser_guidance_two_trainings.yaml and choosing nothing; the second
# training at w = 1.2 beside them checks that the retrained checkpoint repeats experiments/2026-12-18-guidance-weight-state/obstacle_reach_4000_hold_id_lr_seed1001.yaml
# (96% / 8% clean, 78% / 28% noisy). Issue 19's rule, per row: success within Diffuser's interval (clean 98% [90, 100];
# obs_noise 86% [74, 93]) and collisions at most Diffuser's (clean 1 episode of 50, obs_noise 12).
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_4000_hold_guidance_two_trainings.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_default_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=3.0
  dd_default_seed1001_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=3.0
  dd_default_seed1001: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_guidance_two_trainings
