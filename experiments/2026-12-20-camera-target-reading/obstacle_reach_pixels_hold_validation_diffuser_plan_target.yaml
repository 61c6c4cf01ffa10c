# Issue 19, a diagnostic of the camera rows' last centimetres: does Diffuser's plan follow the target from the same
# cameras? Every camera Decision Diffuser's plans end at about the same x and z whatever the target's
# (experiments/2026-12-20-camera-target-reading/plan_target_error.py: slopes 0.04-0.48 in x, about 0 in z), on validation and on its own training seeds,
# while the camera Diffuser, same data, cameras, encoder, budget and seed
# (configs/train/obstacle_reach_pixels_hold_diffuser.json), succeeds in 100% of the clean test episodes without a
# collision (configs/eval/obstacle_reach_pixels_hold.yaml). The state-based planners carry the target in the planned
# state itself (inpainted at step 0); from the cameras both planners have it only in the observation embedding.
# The Diffuser retrained from its config, on the clean validation row.
# Expectation, written before the run: if its slopes in x and z reach 0.5, the Decision Diffuser's training (its
# return conditions and their dropout, its state-only plan) is what loses the target, not the cameras or the budget;
# if they stay below 0.3 as the Decision Diffuser's, Diffuser reaches the target some other way (its actions, planned
# jointly, and 8-step chunks) and the plan's end is no guide to it.
#   lerobot-train --config_path=configs/train/obstacle_reach_pixels_hold_diffuser.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_validation_diffuser_plan_target.yaml --workers=2
#   python experiments/2026-12-20-camera-target-reading/plan_target_error.py --artifact outputs/eval/obstacle_reach_pixels_hold_validation_diffuser_plan_target
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  diffuser: outputs/train/obstacle_reach_pixels_hold_diffuser
seeds: validation
max_steps: 150
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_diffuser_plan_target
