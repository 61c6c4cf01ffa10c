# The oracle rows of experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels.yaml: the scripted expert and `mpc`, which read the
# scene (the target and the wall) from the simulator, in the same pixels-only env, on the same
# `test` panel, episode limit and perturbations (the noise lands on the proprioception they read).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels_baselines.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  mpc: builtin
  expert: builtin
seeds: test
max_steps: 150
perturbations:
  - none
  - distractor
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_baselines
