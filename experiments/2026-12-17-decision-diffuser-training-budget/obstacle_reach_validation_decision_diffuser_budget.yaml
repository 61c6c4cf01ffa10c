# Issue 19 part 3: the training budget at which Decision Diffuser stops improving, and the weight
# average's time constant. Two 8000-step runs of the 4000-step recipe, checkpoints every 2000 steps:
# experiments/2026-12-17-decision-diffuser-training-budget/obstacle_reach_decision_diffuser_8000.json (ema_decay 0.995 per step, ~200 steps, ours)
# and experiments/2026-12-17-decision-diffuser-training-budget/obstacle_reach_decision_diffuser_8000_ema_9995.json (0.9995 per step, ~2000 steps: the references' 0.995 every 10 steps).
# Both average from step 2000, so their step-2000 checkpoints are the same weights (one row).
# At the planner's defaults (5 DDIM steps, replanning every 2), on the `validation` panel.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-decision-diffuser-training-budget/obstacle_reach_validation_decision_diffuser_budget.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_2000: outputs/train/obstacle_reach_decision_diffuser_8000/checkpoints/002000/pretrained_model --guidance_weight=1.2
  dd_4000: outputs/train/obstacle_reach_decision_diffuser_8000/checkpoints/004000/pretrained_model --guidance_weight=1.2
  dd_6000: outputs/train/obstacle_reach_decision_diffuser_8000/checkpoints/006000/pretrained_model --guidance_weight=1.2
  dd_8000: outputs/train/obstacle_reach_decision_diffuser_8000/checkpoints/008000/pretrained_model --guidance_weight=1.2
  dd_ema_9995_4000: outputs/train/obstacle_reach_decision_diffuser_8000_ema_9995/checkpoints/004000/pretrained_model --guidance_weight=1.2
  dd_ema_9995_6000: outputs/train/obstacle_reach_decision_diffuser_8000_ema_9995/checkpoints/006000/pretrained_model --guidance_weight=1.2
  dd_ema_9995_8000: outputs/train/obstacle_reach_decision_diffuser_8000_ema_9995/checkpoints/008000/pretrained_model --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_budget
