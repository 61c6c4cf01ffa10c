# Issue 19, a diagnostic of the camera rows' last centimetres: is it the training budget? The camera Decision
# Diffuser's plans end at about the same x and z whatever the target's, on the validation panel and on its own
# training seeds (obstacle_reach_pixels_hold_training_seeds_*.yaml), though trained on agentview + sideview its
# embedding holds x and z (experiments/2026-12-20-camera-target-reading/encoder_target_probe.py). The camera recipe trains 2000 steps at batch 32 (64k
# samples); the state-based reference whose plans follow the target (slopes 0.78 / 0.91 / 0.81,
# experiments/2026-12-20-camera-target-reading/obstacle_reach_validation_decision_diffuser_plan_target_reference.yaml) 4000 steps at batch 64 (256k). This is the
# reference retrained at the camera budget
# (experiments/2026-12-20-camera-target-reading/obstacle_reach_decision_diffuser_hold_id_lr_camera_budget.json: 2000 steps, batch 32, the weight
# average from step 1000 as the camera recipe's; everything else the reference's), on the same clean row.
# Expectation, written before the run: if its slopes in x and z fall below 0.5 (the camera rows' 0.04-0.48 and about
# 0), the budget, not the cameras, is what keeps the camera plans from following the target; if they stay at
# 0.7 or more, the budget is not the explanation.
#   lerobot-train --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_decision_diffuser_hold_id_lr_camera_budget.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_validation_decision_diffuser_plan_target_camera_budget.yaml --workers=2
#   python experiments/2026-12-20-camera-target-reading/plan_target_error.py --artifact outputs/eval/obstacle_reach_validation_decision_diffuser_plan_target_camera_budget
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser_camera_budget: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_camera_budget --state_filter_gain=0.5 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_plan_target_camera_budget
