# Tuning Diffuser on the `validation` panel (2000000-2000049), disjoint from the `test` panel of the
# README's tables: candidates ranked by the value head, value guidance, warm-started replanning.
# The Diffuser rows of experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach.yaml were chosen from this artifact.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_diffuser.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser: outputs/train/obstacle_reach_diffuser --num_candidates=1 --warm_start=false
  diffuser_16_ranked: outputs/train/obstacle_reach_diffuser --num_candidates=16 --warm_start=false
  diffuser_guided_0.1: outputs/train/obstacle_reach_diffuser --guide_scale=0.1 --num_candidates=1 --warm_start=false
  diffuser_guided_0.1_16_ranked: outputs/train/obstacle_reach_diffuser --guide_scale=0.1 --num_candidates=16 --warm_start=false
  diffuser_warm_start: outputs/train/obstacle_reach_diffuser --warm_start=true --num_candidates=1
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_diffuser
