# Which interface broke for Decision Diffuser from pixels on EdgeGrasp (RESULTS "From the camera"):
# its inverse dynamics as shipped (reads the planned states and the observation embedding) against
# the same config trained with the reference's inverse dynamics, the planned (s_t, s_t+1) only
# (experiments/2026-12-16-cameras-first-recipe/edge_grasp_pixels_decision_diffuser_id_states_only.json), on the `validation` panel.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-16-cameras-first-recipe/edge_grasp_pixels_validation_inverse_dynamics.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser: outputs/train/edge_grasp_pixels_decision_diffuser
  decision_diffuser_id_states_only: outputs/train/edge_grasp_pixels_decision_diffuser_id_states_only
seeds: validation
max_steps: 150
perturbations:
  - none
output_dir: outputs/eval/edge_grasp_pixels_validation_inverse_dynamics
