# Decision Diffuser with its inverse-dynamics head trained at 1e-3
# (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json) on the `validation` panel with a
# filter that trusts the observation less than the default's 0.25 (--state_filter_gain=0.1), clean and under
# 1 cm of observation noise: the row to set beside experiments/2026-12-17-inverse-dynamics-learning-rate/obstacle_reach_validation_decision_diffuser_id_lr_noise.yaml's.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-inverse-dynamics-learning-rate/obstacle_reach_validation_decision_diffuser_id_lr_gain01.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_id_lr_filter_01: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.1 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_id_lr_gain01
