# The project's comparison on ObstacleReach (state-based): the checkpoints of configs/train/*.json
# next to the built-in baselines, on the held-out `test` panel (50 seeds, disjoint from collection).
# Tune on `--seeds=validation` (2000000-2000049), never on this panel.
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser
  diffuser: outputs/train/obstacle_reach_diffuser
  diffusion: outputs/train/obstacle_reach_diffusion
  mpc: builtin
  expert: builtin
seeds: test
perturbations:
  - none
  - obs_noise=0.02
  - action_delay=2
  - n_action_steps=4
  - denoising_steps=4
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach
