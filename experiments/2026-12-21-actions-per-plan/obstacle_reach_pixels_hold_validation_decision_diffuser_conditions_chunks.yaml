# How often should the camera Decision Diffuser replan? (issue 19, item 1, from the cameras)
# Replanning every 2 steps was chosen on the state-based validation panel; from the cameras it was never
# measured. Diffuser, which succeeds in every clean validation episode from these cameras, executes 8
# jointly planned actions between plans; the Decision Diffuser's clean failures are near misses that drift
# past the data's x range while it replans every 2 steps from plans that end off the target. This runs the
# composed recipe (the checkpoint of experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions.yaml,
# weights (2.0, 2.0)) executing 4 and 8 actions per plan on the validation panel's 50 seeds and three rows.
# The 2-step rows are that config's (stop 37; evaluation is deterministic per seed): 48 / 1 clean,
# 41 / 5 under 1 cm noise, 50 / 1 with the wall moved 3 cm: 139 successes / 7 colliding episodes of 150.
# Rule, written before the run: a chunk length goes to the test panel (the composed row of
# experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_conditions.yaml with that --n_action_steps, once, choosing nothing) if over
# the three rows it succeeds in at least 139 of 150 and collides in at most 6, with no clean collision;
# if both do, the one with fewer colliding episodes, then the longer chunk (fewer plans). Otherwise
# replanning every 2 steps stays the camera default and the chunk length is reported as not the gap.
# On test, issue 19's rule on the clean row: at least 47 of 50 successes and no colliding episode.
#   lerobot-train --config_path=experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_decision_diffuser_conditions.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_chunks.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_composed_chunk_4: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[2.0,2.0] --n_action_steps=4
  dd_composed_chunk_8: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[2.0,2.0] --n_action_steps=8
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_chunks
