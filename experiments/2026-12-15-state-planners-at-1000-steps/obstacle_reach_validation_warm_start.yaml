# Warm-started replanning for Diffuser's default (16 candidates ranked by the value head) on the
# `validation` panel (2000000-2000049), disjoint from the `test` panel of the README's tables. The
# cold 16-ranked row is `diffuser_16_ranked` of experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_diffuser.yaml (same
# checkpoint, same seeds). `warm_start` was chosen from this artifact.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_warm_start.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser_16_ranked_warm_start: outputs/train/obstacle_reach_diffuser --num_candidates=16 --warm_start=true
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_warm_start
