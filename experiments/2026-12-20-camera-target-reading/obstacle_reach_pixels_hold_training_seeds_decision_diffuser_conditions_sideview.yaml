# Issue 19 from ObstacleReach's cameras, a diagnostic: do the plans follow the target on the episodes the planner was
# trained on? On the validation panel the composed camera Decision Diffuser's plans end at about the same x and z
# whatever the target's (experiments/2026-12-20-camera-target-reading/plan_target_error.py), even trained on agentview + sideview, whose embedding holds
# the target's x and z (experiments/2026-12-20-camera-target-reading/encoder_target_probe.py). This runs the composed checkpoint at (2.0, 2.0) on the
# first 50 seeds of its own training data (outputs/data/obstacle_reach_pixels_sideview_hold, seeds 0-199), clean only.
# Expectation, written before the run: if the plans' end follows the target here (slope at least 0.5 in x and z) but
# not on the validation panel, the planner fits its 200 demonstrations without generalising from them (more data or
# augmentation next); if it does not follow here either, the diffusion training does not fit the target's x and z at
# this budget (a longer training or a loss that weighs the plan's end next).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_training_seeds_decision_diffuser_conditions_sideview.yaml --workers=2
#   python experiments/2026-12-20-camera-target-reading/plan_target_error.py --artifact outputs/eval/obstacle_reach_pixels_hold_training_seeds_decision_diffuser_conditions_sideview
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,sideview
policies:
  dd_conditions_sideview_composed: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_sideview --condition_weights=[2.0,2.0]
seeds: "0:50"
allow_training_seeds: true
max_steps: 150
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_pixels_hold_training_seeds_decision_diffuser_conditions_sideview
