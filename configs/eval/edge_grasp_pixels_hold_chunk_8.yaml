# Issue 19 from EdgeGrasp's cameras on the test panel: the camera Decision Diffuser at its defaults but for 8 actions
# per plan (--n_action_steps=8), the setting ObstacleReach's cameras chose and EdgeGrasp's validation panel kept by
# the rule written before that run (experiments/2026-12-21-actions-per-plan/edge_grasp_pixels_hold_validation_decision_diffuser_chunk_8.yaml: 100 successes /
# 3 colliding episodes of 100 at 8 against 93 / 9 at 2, this checkpoint). The checkpoint of that config
# (configs/train/edge_grasp_pixels_hold_decision_diffuser.json, retrained in this checkout), once on the test panel
# and the four rows of edge_grasp_pixels_hold.yaml, choosing nothing. Diffuser's rows are that config's: clean
# 98% [90, 100] / 0%. Rule, written before the run (issue 19's, on the clean row): success within Diffuser's
# interval (at least 45 of 50) and no colliding episode. The single plan needs no scene model, unlike the option
# that met the rule so far (8 candidates at temperature 1.0 and the collision filter, experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_candidates.yaml).
#   lerobot-diffuser-eval --config_path=configs/eval/edge_grasp_pixels_hold_chunk_8.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_chunk_8: outputs/train/edge_grasp_pixels_hold_decision_diffuser --n_action_steps=8
seeds: test
max_steps: 150
perturbations:
  - none
  - distractor
  - obs_noise=0.01
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_chunk_8
