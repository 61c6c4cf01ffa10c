# The project's comparison on ObstacleReach (state-based): the checkpoints of experiments/2026-12-15-state-planners-at-1000-steps/*.json
# next to the built-in baselines, on the held-out `test` panel (50 seeds, disjoint from collection).
# Settings were chosen on the `validation` panel (experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_*.yaml):
# guide_scale=10 was the best value-guidance scale measured there (0.1, 1, 10). Decision Diffuser's
# filtered row draws 4 candidates and runs the least-violating one when none is collision-free
# (16 with resampling cost more than this session's time on 2 cores).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffusion: outputs/train/obstacle_reach_diffusion
  diffuser: outputs/train/obstacle_reach_diffuser --num_candidates=1 --warm_start=false
  diffuser_16_ranked: outputs/train/obstacle_reach_diffuser --num_candidates=16 --warm_start=false
  diffuser_guided_16_ranked: outputs/train/obstacle_reach_diffuser --guide_scale=10 --num_candidates=16 --warm_start=false
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser --guidance_weight=1.2
  decision_diffuser_filters: outputs/train/obstacle_reach_decision_diffuser --num_candidates=4 --feasibility.collision=true --guidance_weight=1.2
  mpc: builtin
  expert: builtin
seeds: test
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach
