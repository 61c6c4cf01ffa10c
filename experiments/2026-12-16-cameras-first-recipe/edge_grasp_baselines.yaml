# EdgeGrasp's oracle rows for the camera table (experiments/2026-12-16-cameras-first-recipe/edge_grasp_pixels.yaml), on the same `test` panel,
# env and perturbations: the scripted expert reads the cube and the platform from the simulator
# (it never looks at the cameras, so `distractor` is n/a for it), and `mpc` is n/a on this task
# (no kinematic model of the grasp), with the reason in the artifact. Needs no training.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-16-cameras-first-recipe/edge_grasp_baselines.yaml
env:
  type: robosuite
  task: EdgeGrasp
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
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_baselines
