# Decision Diffuser with a value head that ranks its candidates
# (experiments/2026-12-17-decision-diffuser-value-ranking/obstacle_reach_decision_diffuser_value_4000.json: the 4000-step recipe with
# --policy.train_value=true, 16 candidates), on the `validation` panel (2000000-2000049): the 16
# plans ranked by the value head, and the same with the collision filter first. Compare with the
# unranked Decision Diffuser of experiments/2026-12-17-padding-mask/obstacle_reach_validation_padding_mask.yaml (same panel, same data).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-decision-diffuser-value-ranking/obstacle_reach_validation_decision_diffuser_ranked.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser_ranked_16: outputs/train/obstacle_reach_decision_diffuser_value_4000 --guidance_weight=1.2
  decision_diffuser_ranked_16_filters: outputs/train/obstacle_reach_decision_diffuser_value_4000 --feasibility.collision=true --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_ranked
