# Diffuser's value-guidance scale on the `validation` panel (2000000-2000049), after
# experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_diffuser.yaml found the paper's 0.1 indistinguishable from
# unguided on this checkpoint: one candidate, larger steps along the value gradient.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_guidance.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser_guided_1: outputs/train/obstacle_reach_diffuser --guide_scale=1.0 --num_candidates=1 --warm_start=false
  diffuser_guided_10: outputs/train/obstacle_reach_diffuser --guide_scale=10.0 --num_candidates=1 --warm_start=false
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_guidance
