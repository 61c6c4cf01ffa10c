# Issue 19 (Decision Diffuser's collisions at most Diffuser's), from the camera on EdgeGrasp, on the
# validation panel: is one plan the reason Decision Diffuser touches the platform where Diffuser,
# ranking 16 candidates, does not? The checkpoint of configs/train/edge_grasp_pixels_hold_decision_diffuser.json
# (see edge_grasp_pixels_hold.yaml for the data and the training), at its defaults and proposing 8
# candidates of which the first that passes the collision filter runs (the filter checks each
# candidate's end-effector path against a private copy of the live scene; the policy sees the
# platform only in the cameras), at the default sampling temperature (0.5) and at 1.0 (candidates
# further apart). Clean and with the platform 3 cm taller, where the default touched it in 12% of the
# test episodes. Episodes stop at 150 steps.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_validation_decision_diffuser_candidates.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser: outputs/train/edge_grasp_pixels_hold_decision_diffuser
  decision_diffuser_filters: outputs/train/edge_grasp_pixels_hold_decision_diffuser --num_candidates=8 --feasibility.collision=true
  decision_diffuser_filters_t1: outputs/train/edge_grasp_pixels_hold_decision_diffuser --num_candidates=8 --sampling_temperature=1.0 --feasibility.collision=true
seeds: validation
max_steps: 150
perturbations:
  - none
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_validation_decision_diffuser_candidates
