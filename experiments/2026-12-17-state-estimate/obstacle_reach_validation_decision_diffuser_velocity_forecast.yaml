# Decision Diffuser's state filter forecasting the current state from the estimate's own velocity (an
# alpha-beta filter, --state_filter_velocity_gain=h) instead of from the previous plan, on the
# `validation` panel, clean and under 1 cm of observation noise; the checkpoint of
# configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json (it predates the filter's
# defaults, so every row passes its gains). Compare with the plan's forecast at gain 0.5 on the same
# seeds: experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_velocity_forecast.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_velocity_05_01: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --state_filter_velocity_gain=0.1 --guidance_weight=1.2
  dd_velocity_05_02: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --state_filter_velocity_gain=0.2 --guidance_weight=1.2
  dd_velocity_04_01: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.4 --state_filter_velocity_gain=0.1 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_velocity_forecast
