# Decision Diffuser's value-ranked 16 candidates (experiments/2026-12-17-decision-diffuser-value-ranking/obstacle_reach_decision_diffuser_value_4000.json)
# sampled at temperature 1 instead of the default 0.5, on the `validation` panel: whether candidates
# that differ more (at 0.5 their paths are 0.7 mm apart) give the ranking something to choose from.
# Compare with experiments/2026-12-17-decision-diffuser-value-ranking/obstacle_reach_validation_decision_diffuser_ranked.yaml (same checkpoint and seeds).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-decision-diffuser-value-ranking/obstacle_reach_validation_decision_diffuser_ranked_t1.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser_ranked_16_t1: outputs/train/obstacle_reach_decision_diffuser_value_4000 --sampling_temperature=1.0 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_ranked_t1
