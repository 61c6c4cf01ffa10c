# Issue 19: Decision Diffuser's classifier-free guidance weight (default 1.2, the paper's), on the
# 8000-step checkpoint of the budget curve (experiments/2026-12-17-decision-diffuser-training-budget/obstacle_reach_validation_decision_diffuser_budget.yaml,
# whose dd_8000 row is w = 1.2): whether asking harder for the best return steers the plans away from
# the 25% of demonstrations that touch the wall, which longer training reproduces. `validation` panel.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-decision-diffuser-training-budget/obstacle_reach_validation_decision_diffuser_guidance.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_8000_w2: outputs/train/obstacle_reach_decision_diffuser_8000/checkpoints/008000/pretrained_model --guidance_weight=2.0
  dd_8000_w4: outputs/train/obstacle_reach_decision_diffuser_8000/checkpoints/008000/pretrained_model --guidance_weight=4.0
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_guidance
