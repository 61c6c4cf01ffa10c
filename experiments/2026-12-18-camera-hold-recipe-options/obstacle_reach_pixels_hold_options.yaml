# ObstacleReach from the camera: two options of Decision Diffuser beside its defaults (whose rows
# are obstacle_reach_pixels_hold.yaml's), on that config's data, recipe, panel and perturbations
# (its comments give the data's commands):
# - decision_diffuser_noise_head: the inverse dynamics trained from perturbed current states
#   (--policy.inverse_dynamics_state_noise=0.01, the state-based headline's "head for noisy
#   sensors"), experiments/2026-12-18-camera-hold-recipe-options/obstacle_reach_pixels_hold_decision_diffuser_id_state_noise.json;
#   1 cm of noise on the proprioception is what it is for, the clean row what it may cost.
# - decision_diffuser_filters: the default checkpoint proposing 8 candidates and executing the
#   best one that passes the collision filter, which checks each candidate against a private copy
#   of the live scene (the robot's world model; the policy still sees the wall only in the
#   cameras), as experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels_filters.yaml did for the former checkpoint.
#   lerobot-train --config_path=experiments/2026-12-18-camera-hold-recipe-options/obstacle_reach_pixels_hold_decision_diffuser_id_state_noise.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-camera-hold-recipe-options/obstacle_reach_pixels_hold_options.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_noise_head: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_id_state_noise
  decision_diffuser_filters: outputs/train/obstacle_reach_pixels_hold_decision_diffuser --num_candidates=8 --feasibility.collision=true
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_options
