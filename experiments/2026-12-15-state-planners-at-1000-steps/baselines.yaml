# The built-in baselines alone on the held-out `test` panel, unperturbed and under every perturbation
# that applies to them: what known dynamics (mpc) and privileged geometry (expert) buy on ObstacleReach.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/baselines.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  mpc: builtin
  expert: builtin
seeds: test
perturbations:
  - none
  - obs_noise=0.02
  - action_delay=2
  - n_action_steps=4
  - obstacle_shift=0.03
  - obstacle_scale=1.5
output_dir: outputs/eval/baselines
