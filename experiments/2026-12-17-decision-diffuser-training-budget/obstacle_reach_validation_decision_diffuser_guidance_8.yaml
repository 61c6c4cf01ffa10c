# Issue 19: Decision Diffuser's guidance weight pushed further (w = 8) on the 8000-step checkpoint, after
# experiments/2026-12-17-decision-diffuser-training-budget/obstacle_reach_validation_decision_diffuser_guidance.yaml (w = 2, 4) moved collisions the right way.
# `validation` panel.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-decision-diffuser-training-budget/obstacle_reach_validation_decision_diffuser_guidance_8.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_8000_w8: outputs/train/obstacle_reach_decision_diffuser_8000/checkpoints/008000/pretrained_model --guidance_weight=8.0
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_guidance_8
