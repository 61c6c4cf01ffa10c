# ObstacleReach from the camera: Decision Diffuser with the inverse dynamics trained from perturbed
# current states (--policy.inverse_dynamics_state_noise=0.01, the state-based headline's "head for
# noisy sensors"), configs/train/obstacle_reach_pixels_hold_decision_diffuser_id_state_noise.json,
# on the data, recipe, panel and perturbations of obstacle_reach_pixels_hold.yaml (whose comments
# give the data's commands). 1 cm of noise on the proprioception is the perturbation it is for;
# the clean row and the wall moved 3 cm are what it may cost.
#   lerobot-train --config_path=configs/train/obstacle_reach_pixels_hold_decision_diffuser_id_state_noise.json
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_pixels_hold_noise_head.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_noise_head: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_id_state_noise
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_noise_head
