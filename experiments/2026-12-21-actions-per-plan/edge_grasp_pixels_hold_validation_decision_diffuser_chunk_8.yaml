# Does the camera setting from ObstacleReach, 8 actions per plan, carry to EdgeGrasp (the source document's
# reach-and-grasp)? On ObstacleReach's cameras it let the actions follow the plans and won on validation and test
# in every training (experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_chunks.yaml,
# ..._chunk_8_seed1001.yaml); it was chosen there, not here. The EdgeGrasp camera checkpoint of
# edge_grasp_pixels_hold.yaml (configs/train/edge_grasp_pixels_hold_decision_diffuser.json, its data's commands in
# that config's comment), retrained in this checkout, at its default (one plan, 2 actions per plan) and at 8 actions
# per plan, on the validation panel, clean and with the platform raised 3 cm (the rows of
# experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_validation_decision_diffuser_candidates.yaml; its default rows: 86% / 4% and 88% / 18%).
# Rule, written before the run: 8 is the documented camera setting for EdgeGrasp too if at 8 the two rows together
# succeed at least as often as at 2 and collide in no more episodes; otherwise the setting is reported as
# ObstacleReach's only.
#   lerobot-train --config_path=configs/train/edge_grasp_pixels_hold_decision_diffuser.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-actions-per-plan/edge_grasp_pixels_hold_validation_decision_diffuser_chunk_8.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser: outputs/train/edge_grasp_pixels_hold_decision_diffuser
  decision_diffuser_chunk_8: outputs/train/edge_grasp_pixels_hold_decision_diffuser --n_action_steps=8
seeds: validation
max_steps: 150
perturbations:
  - none
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_validation_decision_diffuser_chunk_8
