# Issue 19 from ObstacleReach's cameras on the test panel, second trainings (training seed 1001), at 8 actions per
# plan: the setting the validation panel chose for the composed recipe's first training (146 / 3 successes /
# colliding episodes of 150 against 139 / 7 at 2; it met issue 19's clean rule on test, 50 / 0:
# obstacle_reach_pixels_hold_conditions_chunk_8.yaml) and that held for every second training on validation
# (experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_chunk_8_seed1001.yaml: composed 149 / 1 against 136 / 19
# at 2; the single return condition at the library's weight 1.2, 141 / 11 against 121 / 30). Run once, choosing
# nothing: the composed recipe (experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001.json,
# weights (2.0, 2.0)) and the single return condition at its defaults
# (experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_decision_diffuser_seed1001.json), both with --n_action_steps=8.
# Rule, written before the run, for each row (issue 19's, on the clean row): at least 47 of 50 successes and no
# colliding episode (Diffuser's 100% / 0% on these seeds).
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_pixels_hold_chunk_8_seed1001.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_conditions_seed1001_composed_chunk_8: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001 --condition_weights=[2.0,2.0] --n_action_steps=8
  decision_diffuser_seed1001_chunk_8: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_seed1001 --n_action_steps=8
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_chunk_8_seed1001
