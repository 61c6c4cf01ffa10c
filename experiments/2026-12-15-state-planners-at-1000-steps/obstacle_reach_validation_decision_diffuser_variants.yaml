# Decision Diffuser against what the reference does differently, on the `validation` panel
# (2000000-2000049), the 4000-step budget of experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_decision_diffuser_4000.json:
# - replanning every 8 (the default), 4, 2 and 1 steps (the reference replans every step);
# - conditions composed from the episode return and the absence of contact
#   (experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_decision_diffuser_conditions_4000.json, --policy.conditions);
# - inverse dynamics from the planned pair alone, trained on next states perturbed at the planner's
#   own roughness (experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_decision_diffuser_pair_id_4000.json).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_decision_diffuser_variants.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_replan_8: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --guidance_weight=1.2
  dd_replan_4: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --n_action_steps=4 --guidance_weight=1.2
  dd_replan_2: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --n_action_steps=2 --guidance_weight=1.2
  dd_replan_1: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --n_action_steps=1 --guidance_weight=1.2
  dd_conditions: outputs/train/obstacle_reach_decision_diffuser_conditions_4000 --guidance_weight=1.2
  dd_pair_id: outputs/train/obstacle_reach_decision_diffuser_pair_id_4000 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_variants
