# Issue 19 from ObstacleReach's cameras: the last centimetres. On the test panel the composed Decision Diffuser's
# clean failures were near misses 3.2-3.8 cm from targets at the near end of their range (x 0.063-0.075 m), and over
# the clean episodes its last plans end at about the same x and z whatever the target's (slope of the plan's end on
# the target 0.05 in x, 0.12 in z, 0.95 in y: experiments/2026-12-20-camera-target-reading/plan_target_error.py). In agentview the target's x and z move
# it by a few pixels, about as much as the training's random crop (76 of 84 pixels: up to 8 pixels of shift) moves the
# whole image. Same data, conditions, weights and seed as
# experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions.yaml's composed row (139 / 7 successes /
# colliding episodes of 150), the crop in training centred as at inference
# (experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_decision_diffuser_conditions_center_crop.json: --policy.crop_is_random=false).
# Rule, written before the run: the centred crop goes to the test panel if over the three rows it succeeds in at least
# 136 of 150 (139 minus 3) and collides in at most 10 (7 plus 3); the plan's end on the target is reported either way.
#   lerobot-train --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_decision_diffuser_conditions_center_crop.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_center_crop.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_conditions_center_crop_composed: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_center_crop --condition_weights=[2.0,2.0]
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_center_crop
