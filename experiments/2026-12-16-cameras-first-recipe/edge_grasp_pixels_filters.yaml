# EdgeGrasp from the camera, the filtered row of experiments/2026-12-16-cameras-first-recipe/edge_grasp_pixels.yaml (same checkpoint, same
# `test` panel and episode limit): Decision Diffuser at its defaults, but proposing 8 candidates and
# executing the best one that passes the collision filter, which checks each candidate against a
# private copy of the live scene (the robot's world model; the policy itself sees the platform only
# in the cameras). Clean, and under the contact change (the platform 3 cm taller), where a filter
# on the live scene sees the platform where it is. About 11 s an episode here.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-16-cameras-first-recipe/edge_grasp_pixels_filters.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_filters: outputs/train/edge_grasp_pixels_decision_diffuser --num_candidates=8 --feasibility.collision=true
seeds: test
max_steps: 150
perturbations:
  - none
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_filters
