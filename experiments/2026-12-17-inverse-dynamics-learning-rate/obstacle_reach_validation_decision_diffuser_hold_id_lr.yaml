# Decision Diffuser on the held demonstrations with its inverse-dynamics head trained at its own
# learning rate, 1e-3 instead of optimizer_lr's 1e-4 (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json),
# on the `validation` panel, next to experiments/2026-12-17-held-demonstrations/obstacle_reach_validation_decision_diffuser_hold.yaml's default row.
# At 1e-4 the head gives the demonstrations' own state pairs near the goal 0.43 of the action range
# toward the target where the demonstrations act with 0.73.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-inverse-dynamics-learning-rate/obstacle_reach_validation_decision_diffuser_hold_id_lr.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_hold_id_lr: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_hold_id_lr
