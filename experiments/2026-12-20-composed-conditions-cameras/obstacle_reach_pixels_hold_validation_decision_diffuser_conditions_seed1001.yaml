# Does the composition's gain from ObstacleReach's cameras hold over trainings? A second training of the
# two-condition camera Decision Diffuser (experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001.json:
# experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_decision_diffuser_conditions.json with training seed 1001; same data), at the weights
# the first training's validation run chose, (2.0, 2.0), and asked for the return alone, (2.0, 0), on the
# validation panel's 50 seeds and three rows, as experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions.yaml
# did for the first training (139 / 7 and 131 / 18 successes / colliding episodes of 150). Rule, written before
# the run: the gain holds if on this training too the composed row collides in fewer episodes than both the
# return alone and the single return condition's second training at w = 2.0 (130 / 20,
# experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_guidance_seed1001.yaml), and succeeds in at least
# 127 of 150 (that row's 130 minus 3). The test panel is not run for it.
#   lerobot-train --config_path=experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_seed1001.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_conditions_seed1001_composed: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001 --condition_weights=[2.0,2.0]
  dd_conditions_seed1001_return_only: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001 --condition_weights=[2.0,0.0]
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_seed1001
