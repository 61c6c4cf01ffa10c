# Separates the two changes of experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_validation_decision_diffuser_candidates.yaml's
# best row (8 candidates at sampling temperature 1.0 behind the collision filter): the same checkpoint
# (configs/train/edge_grasp_pixels_hold_decision_diffuser.json) planning one candidate at temperature
# 1.0, no filter. Same validation panel, perturbations and episode limit.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_validation_decision_diffuser_temperature.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_t1: outputs/train/edge_grasp_pixels_hold_decision_diffuser --sampling_temperature=1.0
seeds: validation
max_steps: 150
perturbations:
  - none
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_validation_decision_diffuser_temperature
