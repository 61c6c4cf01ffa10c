# Decision Diffuser on the held demonstrations with its inverse-dynamics head trained at 1e-3, its own
# parameter group (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json; chosen on the
# validation panel, experiments/2026-12-17-inverse-dynamics-learning-rate/obstacle_reach_validation_decision_diffuser_hold_id_lr.yaml), on the held-out
# `test` panel (50 seeds), clean and under 1 cm of observation noise, acting on the raw observation
# and on the filtered estimate (--state_filter_gain=0.25, chosen on validation:
# experiments/2026-12-17-inverse-dynamics-learning-rate/obstacle_reach_validation_decision_diffuser_id_lr_noise.yaml): the rows to set beside
# experiments/2026-12-17-held-demonstrations/obstacle_reach_4000_hold.yaml's Diffuser and Decision Diffuser (same panel, same data).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-inverse-dynamics-learning-rate/obstacle_reach_4000_hold_id_lr.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser_id_lr: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=null --guidance_weight=1.2
  decision_diffuser_id_lr_filter_025: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.25 --guidance_weight=1.2
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_id_lr
