# Issue 19 from ObstacleReach's cameras: the last centimetres. Over the clean episodes the composed camera Decision
# Diffuser's last plans end at about the same x and z whatever the target's (slope of the plan's end on the target
# 0.04-0.48 in x, about 0 in z, about 1 in y over every camera checkpoint: experiments/2026-12-20-camera-target-reading/plan_target_error.py; the
# state-based planner that reads the target: 0.78 / 0.91 / 0.81). In agentview's 84x84 image the target is 3-4 pixels
# and its x and z both move it along the image's vertical; the eye-in-hand camera sees it large when the gripper is
# near, where the near misses happen. Both cameras share one ResNet today. Same data, conditions, weights and seed as
# experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions.yaml's composed row (139 / 7 successes /
# colliding episodes of 150), with one encoder per camera
# (experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_decision_diffuser_conditions_separate_encoders.json:
# --policy.use_separate_rgb_encoder_per_camera=true).
# Rule, written before the run: separate encoders go to the test panel if over the three rows they succeed in at least
# 136 of 150 (139 minus 3) and collide in at most 10 (7 plus 3); the plan's end on the target (clean row) is reported
# either way, expected to reach at least 0.5 in x and in z if the eye-in-hand view is what was missing.
#   lerobot-train --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_decision_diffuser_conditions_separate_encoders.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_separate_encoders.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_conditions_separate_encoders_composed: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_separate_encoders --condition_weights=[2.0,2.0]
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_separate_encoders
