# Issue 19 (Decision Diffuser's collisions at most Diffuser's), from the camera on EdgeGrasp, on the
# test panel: the checkpoint of configs/train/edge_grasp_pixels_hold_decision_diffuser.json (data and
# training in edge_grasp_pixels_hold.yaml, whose rows at the defaults this compares with) proposing
# 8 candidates at sampling temperature 1.0, of which the first that passes the collision filter runs
# (the filter checks each candidate's end-effector path against a private copy of the live scene; the
# policy sees the platform only in the cameras). Chosen on the validation panel
# (experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_validation_decision_diffuser_candidates.yaml): collisions 4% -> 0% clean and
# 18% -> 8% with the platform raised, against the default's one plan. Same panel, perturbations and
# episode limit as edge_grasp_pixels_hold.yaml.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_candidates.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_filters_t1: outputs/train/edge_grasp_pixels_hold_decision_diffuser --num_candidates=8 --sampling_temperature=1.0 --feasibility.collision=true
seeds: test
max_steps: 150
perturbations:
  - none
  - distractor
  - obs_noise=0.01
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_candidates
