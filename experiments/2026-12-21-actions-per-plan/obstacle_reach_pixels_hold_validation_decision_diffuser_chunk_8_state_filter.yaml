# Under 1 cm of noise on the proprioception the composed camera recipe at 8 actions per plan collides more than
# Diffuser on test (9 against 5 colliding episodes of 50, first training; obstacle_reach_pixels_hold_conditions_chunk_8.yaml),
# all `perception`. Diffuser executes its 8 planned actions open loop, so the noise enters only at planning; the
# Decision Diffuser computes every action between plans from the state estimate g x observed + (1 - g) x the plan's
# forecast (--state_filter_gain g, default 0.5). This runs both trainings of the composed recipe (training seeds 1000
# and 1001, weights (2.0, 2.0), 8 actions per plan) at g = 0.25 (more of the plan, less of the noisy reading) on the
# validation panel, clean and under noise; the g = 0.5 rows are those of
# obstacle_reach_pixels_hold_validation_decision_diffuser_{conditions_chunks,chunk_8_seed1001}.yaml (deterministic
# per seed): clean 50 / 0 and 50 / 0, under noise 46 / 3 and 49 / 1 (successes / colliding episodes).
# Rule, written before the run: g = 0.25 becomes the documented camera setting beside 8 actions per plan if over the
# two trainings the noisy rows collide in fewer than 4 episodes at no fewer than 95 successes, and the clean rows
# keep 100 / 0; otherwise g stays 0.5.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_chunk_8_state_filter.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_composed_chunk_8_gain_025: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[2.0,2.0] --n_action_steps=8 --state_filter_gain=0.25
  dd_conditions_seed1001_composed_chunk_8_gain_025: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001 --condition_weights=[2.0,2.0] --n_action_steps=8 --state_filter_gain=0.25
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_chunk_8_state_filter
