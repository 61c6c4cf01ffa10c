# The README's 4000-step comparison (experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_4000.yaml: the checkpoints of
# experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_{diffusion,diffuser,decision_diffuser}_4000.json) under every
# perturbation the source document names, on the held-out `test` panel, every row including
# Diffusion Policy, `mpc` and `expert`: observation noise of 0.5, 1 and 2 cm on the robot and
# environment state, a 1-step action delay, the obstacle moved 3 cm or made 1.5x larger (contact
# changes). The `_filters` row checks its 16 candidates against a private copy of the live scene
# (the collision filter), so under obstacle_shift / obstacle_scale it sees the obstacle where it
# is. Planners run with the state guard of this release (constant-in-data state dims keep their
# training value; far out-of-range states are clamped), which fixes what the 1000-step
# perturbation table measured.
# Not in this table, for the 2-core machine's time: a 2-step action delay, n_action_steps=4, and
# Decision Diffuser with 16 candidates and the collision filter (at 2 actions per plan it costs 3x
# the single-candidate row); add them back here for a full run (about 3 hours on 2 cores).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_4000_perturbed.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffusion: outputs/train/obstacle_reach_diffusion_4000
  diffuser: outputs/train/obstacle_reach_diffuser_4000
  diffuser_filters: outputs/train/obstacle_reach_diffuser_4000 --feasibility.collision=true
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --n_action_steps=2 --guidance_weight=1.2
  mpc: builtin
  expert: builtin
seeds: test
perturbations:
  - none
  - obs_noise=0.005
  - obs_noise=0.01
  - obs_noise=0.02
  - action_delay=1
  - obstacle_shift=0.03
  - obstacle_scale=1.5
output_dir: outputs/eval/obstacle_reach_4000_perturbed
