# ObstacleReach from the camera, the filtered row of experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels.yaml (same checkpoints,
# same `test` panel and episode limit): Decision Diffuser at its defaults, but proposing 8
# candidates and executing the best one that passes the collision filter, which checks each
# candidate against a private copy of the live scene (the robot's world model; the policy itself
# still sees the wall only in the cameras). Clean, and under the contact change (the wall moved
# 3 cm along +y after the reset), where a filter on the live scene should see the wall where it is.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels_filters.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_filters: outputs/train/obstacle_reach_pixels_decision_diffuser --num_candidates=8 --feasibility.collision=true
seeds: test
max_steps: 150
perturbations:
  - none
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_filters
