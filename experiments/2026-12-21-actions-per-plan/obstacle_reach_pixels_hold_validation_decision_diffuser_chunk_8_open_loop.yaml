# Under 1 cm of noise on the proprioception the composed camera recipe at 8 actions per plan collides more than
# Diffuser on test (9 against 5 colliding episodes of 50, first training; obstacle_reach_pixels_hold_conditions_chunk_8.yaml),
# all `perception`, and a lower state-filter gain did not help on validation
# (experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_chunk_8_state_filter.yaml). Diffuser executes its planned
# actions open loop between plans, so the noise enters only at planning; the Decision Diffuser computes every action
# between plans from the state estimate. This runs both trainings of the composed recipe (training seeds 1000 and 1001,
# weights (2.0, 2.0), 8 actions per plan) with --open_loop_actions=true (between plans the plan's own actions,
# f(planned s_j, planned s_j+1)) on the validation panel's three rows; the closed-loop rows are those of
# obstacle_reach_pixels_hold_validation_decision_diffuser_{conditions_chunks,chunk_8_seed1001}.yaml (deterministic per
# seed): clean 50 / 0 and 50 / 0, under noise 46 / 3 and 49 / 1, wall moved 50 / 0 and 50 / 0 (successes / colliding
# episodes).
# Rule, written before the run: open-loop actions become the documented camera setting beside 8 actions per plan if
# over the two trainings the noisy rows collide in fewer than 4 episodes at no fewer than 95 successes, and the clean
# and wall-moved rows together keep at least 199 successes with at most 1 colliding episode (of 200); otherwise the
# closed loop stays.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_chunk_8_open_loop.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_composed_chunk_8_open_loop: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[2.0,2.0] --n_action_steps=8 --open_loop_actions=true
  dd_conditions_seed1001_composed_chunk_8_open_loop: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001 --condition_weights=[2.0,2.0] --n_action_steps=8 --open_loop_actions=true
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_chunk_8_open_loop
