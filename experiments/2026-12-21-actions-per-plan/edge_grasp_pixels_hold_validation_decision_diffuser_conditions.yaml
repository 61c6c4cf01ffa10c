# Could the paper's composition be Decision Diffuser's default from cameras? On ObstacleReach's cameras conditioning on
# the episode's return and on `observation.episode_no_contact` together, at weights (2.0, 2.0) and 8 actions per plan,
# met issue 19's clean rule on test in both trainings where the single return condition touched the wall
# (obstacle_reach_pixels_hold_conditions_chunk_8.yaml, ..._chunk_8_seed1001.yaml); state-based it was not a win
# (experiments/2026-12-18-composed-conditions-state/obstacle_reach_validation_decision_diffuser_hold_conditions.yaml). EdgeGrasp's cameras meet the rule with the single
# condition at this release's defaults, so a camera default must not cost them. This trains EdgeGrasp's camera
# checkpoint with the two conditions (experiments/2026-12-21-actions-per-plan/edge_grasp_pixels_hold_decision_diffuser_conditions.json: the
# single condition's config and seed plus --policy.conditions; the labeller wrote both columns) and runs it at 8
# actions per plan on the validation panel's two rows of experiments/2026-12-21-actions-per-plan/edge_grasp_pixels_hold_validation_decision_diffuser_chunk_8.yaml,
# composed at (2.0, 2.0) (ObstacleReach's choice) and at (1.2, 1.2) (the library's guidance weight for each). The
# single condition's rows at 8 are that config's decision_diffuser_chunk_8 (deterministic per seed): 50 / 0 clean and
# 50 / 3 with the platform raised, 100 / 3 successes / colliding episodes of 100.
# Rule, written before the run: a composed camera default stays a candidate if a composed row collides in no more
# episodes than 3 and succeeds in at least 98 of 100; otherwise the composition stays an option and the single
# condition the default.
#   lerobot-train --config_path=experiments/2026-12-21-actions-per-plan/edge_grasp_pixels_hold_decision_diffuser_conditions.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-actions-per-plan/edge_grasp_pixels_hold_validation_decision_diffuser_conditions.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_conditions_composed_chunk_8: outputs/train/edge_grasp_pixels_hold_decision_diffuser_conditions --condition_weights=[2.0,2.0] --n_action_steps=8
  dd_conditions_composed_w12_chunk_8: outputs/train/edge_grasp_pixels_hold_decision_diffuser_conditions --condition_weights=[1.2,1.2] --n_action_steps=8
seeds: validation
max_steps: 150
perturbations:
  - none
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_validation_decision_diffuser_conditions
