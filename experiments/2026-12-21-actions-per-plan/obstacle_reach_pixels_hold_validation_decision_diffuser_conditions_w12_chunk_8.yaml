# Which weights would a composed camera default use? On EdgeGrasp's cameras the two-condition checkpoint at 8 actions
# per plan kept its validation rows at the library's guidance weight for each condition, (1.2, 1.2): 98 / 0 successes /
# colliding episodes of 100, where ObstacleReach's choice (2.0, 2.0) gave 95 / 1
# (experiments/2026-12-21-actions-per-plan/edge_grasp_pixels_hold_validation_decision_diffuser_conditions.yaml). On ObstacleReach's cameras (1.2, 1.2) was never
# run. This runs both composed trainings (training seeds 1000 and 1001) at (1.2, 1.2) and 8 actions per plan on the
# validation panel's three rows; the (2.0, 2.0) rows are those of
# obstacle_reach_pixels_hold_validation_decision_diffuser_{conditions_chunks,chunk_8_seed1001}.yaml (deterministic per
# seed): 146 / 3 and 149 / 1, 295 / 4 of 300.
# Rule, written before the run: (1.2, 1.2), the library's weight for each condition, is the weight a composed camera
# default would use if over the two trainings it succeeds in at least 293 of 300 and collides in at most 4 episodes;
# otherwise a composed default would need weights of its own per task (and so stays an option).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_w12_chunk_8.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_composed_w12_chunk_8: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[1.2,1.2] --n_action_steps=8
  dd_conditions_seed1001_composed_w12_chunk_8: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_seed1001 --condition_weights=[1.2,1.2] --n_action_steps=8
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_w12_chunk_8
