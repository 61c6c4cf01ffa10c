# Does this release's camera default hold over trainings on EdgeGrasp? Since this release Decision Diffuser's
# n_action_steps, unset, is 8 when the dataset has cameras (2 without), the setting chosen on both camera tasks'
# validation panels; on EdgeGrasp's test panel one training met issue 19's clean rule at it (edge_grasp_pixels_hold_chunk_8.yaml:
# 98% / 0%, with --n_action_steps=8 given to a checkpoint that recorded 2). Here a second training at the library's
# defaults, nothing set but the training seed (experiments/2026-12-21-actions-per-plan/edge_grasp_pixels_hold_decision_diffuser_seed1001.json:
# the first training's config with seed 1001), run as it comes: no sampling flag, so the row runs what the checkpoint
# recorded (the eval report states n_action_steps), once on the test panel and the four rows of edge_grasp_pixels_hold.yaml.
# Diffuser's rows are that config's: clean 98% [90, 100] / 0%. Rule, written before the run (issue 19's, on the
# clean row): success within Diffuser's interval (at least 45 of 50) and no colliding episode.
#   lerobot-train --config_path=experiments/2026-12-21-actions-per-plan/edge_grasp_pixels_hold_decision_diffuser_seed1001.json
#   lerobot-diffuser-eval --config_path=configs/eval/edge_grasp_pixels_hold_defaults_seed1001.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_seed1001: outputs/train/edge_grasp_pixels_hold_decision_diffuser_seed1001
seeds: test
max_steps: 150
perturbations:
  - none
  - distractor
  - obs_noise=0.01
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_defaults_seed1001
