# Issue 19 from ObstacleReach's cameras on the test panel: the composed recipe (two conditions, the return and
# observation.episode_no_contact, both at weight 2.0; experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_decision_diffuser_conditions.json)
# executing 8 actions per plan instead of 2 (--n_action_steps=8, a sampling option: no retraining), the chunk
# length the validation panel chose by the rule written before that run
# (experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_chunks.yaml: 146 successes / 3 colliding
# episodes of 150 at 8, 141 / 9 at 4, 139 / 7 at 2). Run once, choosing nothing. The camera Diffuser beside it,
# retrained in this checkout from configs/train/obstacle_reach_pixels_hold_diffuser.json (same config and seed as
# the test-panel row of obstacle_reach_pixels_hold.yaml), for the same hour's plan times. The composed recipe at
# 2 actions per plan on these seeds is experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_conditions.yaml's row: 46 / 2 clean, 132 / 16
# of 150. Rule, written before the run (issue 19's, on the clean row): at least 47 of 50 successes (Diffuser's
# interval, 100% [93, 100]) and no colliding episode (Diffuser's none).
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_pixels_hold_conditions_chunk_8.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_conditions_composed_chunk_8: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[2.0,2.0] --n_action_steps=8
  diffuser: outputs/train/obstacle_reach_pixels_hold_diffuser
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_conditions_chunk_8
