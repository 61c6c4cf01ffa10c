# Does executing 8 actions per plan hold over trainings, and for the single return condition? The composed camera
# recipe's first training went from 139 / 7 successes / colliding episodes of 150 at 2 actions per plan to 146 / 3 at
# 8 on these seeds (experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_chunks.yaml) and met issue 19's
# clean rule on test at 8 (50 / 0; obstacle_reach_pixels_hold_conditions_chunk_8.yaml). Here the second trainings
# (training seed 1001), at 8 actions per plan, on the validation panel's 50 seeds and three rows:
# the composed recipe (experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001.json, weights
# (2.0, 2.0); at 2: 136 / 19) and the single return condition
# (experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_decision_diffuser_seed1001.json) at the library's weight 1.2 (at 2:
# 121 / 30) and at 2.0 (at 2: 130 / 20); the 2-step rows are those of
# obstacle_reach_pixels_hold_validation_decision_diffuser_{conditions,guidance}_seed1001.yaml (deterministic per seed).
# Rule, written before the run: the gain holds over trainings if the composed row at 8 succeeds in at least 136 of
# 150 and collides in fewer than 19 episodes; it holds for the single condition if both of its rows at 8 succeed at
# least as often and collide in fewer episodes than at 2. If all three hold, --policy.n_action_steps=8 is the
# documented setting for Decision Diffuser from cameras (the library default is decided state-based:
# experiments/2026-12-21-actions-per-plan/obstacle_reach_validation_decision_diffuser_chunk_8.yaml); otherwise only the composed recipe carries it.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_chunk_8_seed1001.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_conditions_seed1001_composed_chunk_8: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001 --condition_weights=[2.0,2.0] --n_action_steps=8
  decision_diffuser_seed1001_chunk_8: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_seed1001 --n_action_steps=8
  decision_diffuser_seed1001_w2_chunk_8: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_seed1001 --guidance_weight=2.0 --n_action_steps=8
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_chunk_8_seed1001
