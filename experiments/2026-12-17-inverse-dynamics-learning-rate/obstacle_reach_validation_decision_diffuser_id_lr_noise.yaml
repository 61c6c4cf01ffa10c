# Decision Diffuser with its inverse-dynamics head trained at 1e-3
# (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json) under 1 cm of observation noise,
# on the `validation` panel: at its default the head acts on the noisy observed state at every step;
# with --state_filter_gain=g the planner and the head both use g x observed + (1 - g) x the plan's
# forecast of the state. Chosen here, then run on the test panel (experiments/2026-12-17-inverse-dynamics-learning-rate/obstacle_reach_4000_hold_id_lr.yaml).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-inverse-dynamics-learning-rate/obstacle_reach_validation_decision_diffuser_id_lr_noise.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_id_lr: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --guidance_weight=1.2
  dd_id_lr_filter_05: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  dd_id_lr_filter_025: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.25 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_id_lr_noise
