# The project's comparison at 4x the budget of experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach.yaml: the checkpoints of
# experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_{diffusion,diffuser,decision_diffuser}_4000.json (4000 steps,
# batch 64, down_dims (64, 128, 256), the planners' weight average from step 2000) next to the
# built-in baselines, on the held-out `test` panel (50 seeds, disjoint from collection). Each
# planner runs at this release's defaults, chosen on the `validation` panel
# (experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_steps.yaml, experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_warm_start.yaml, experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_validation_decision_diffuser_4000.yaml):
# Diffuser 16 candidates ranked by its value head with warm-started replanning, Decision Diffuser
# 5 DDIM steps (the checkpoint was trained when 20 was the default, hence the flag). The filtered
# row draws 16 candidates and runs the least-violating one when none is collision-free.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_4000.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffusion: outputs/train/obstacle_reach_diffusion_4000
  diffuser: outputs/train/obstacle_reach_diffuser_4000
  diffuser_1_candidate: outputs/train/obstacle_reach_diffuser_4000 --num_candidates=1 --warm_start=false
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --guidance_weight=1.2
  decision_diffuser_filters: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --num_candidates=16 --feasibility.collision=true --guidance_weight=1.2
  mpc: builtin
  expert: builtin
seeds: test
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_4000
