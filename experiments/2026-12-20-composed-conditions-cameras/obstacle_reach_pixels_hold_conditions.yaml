# Issue 19 from ObstacleReach's cameras on the test panel: Decision Diffuser trained with two composed
# conditions, the return and observation.episode_no_contact
# (experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_decision_diffuser_conditions.json), at the weights the
# validation panel chose by the rule written before that run
# (experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions.yaml: both at 2.0, 139 / 7
# successes / colliding episodes of 150 against 135 / 8 at (1.2, 2.4), 131 / 18 for the return alone and
# 141 / 21 and 130 / 20 for the single return condition at w = 2.0). Run once, choosing nothing; the same
# checkpoint asked for the return alone (2.0, 0) beside it. Rule, written before the run (issue 19's, on the
# clean row): at least 47 of 50 successes (Diffuser's interval, 100% [93, 100]) and no colliding episode
# (Diffuser's none).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_conditions.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_conditions_composed: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[2.0,2.0]
  dd_conditions_return_only: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[2.0,0.0]
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_conditions
