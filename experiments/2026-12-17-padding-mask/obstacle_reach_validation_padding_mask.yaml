# The two planners retrained with no loss on the states LeRobot pads past an episode's end
# (experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_{diffuser,decision_diffuser}_4000.json, unchanged recipes; the padding
# mask is this release's `do_mask_loss_for_padding`), on the `validation` panel (2000000-2000049), at
# each planner's defaults. Before the mask, the 4000-step Decision Diffuser of the same recipe
# succeeded in 62% here (experiments/2026-12-17-decision-diffuser-training-budget/obstacle_reach_validation_decision_diffuser_budget.yaml, row dd_4000), with 9
# of its 19 failures ending 3.1-5.4 cm from the target, where the demonstrations' last recorded
# frames are (3.0-4.2 cm, outside the 3 cm success radius). The w = 4 row repeats the guidance
# direction of ..._guidance.yaml on the new checkpoint.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-padding-mask/obstacle_reach_validation_padding_mask.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_4000 --guidance_weight=1.2
  decision_diffuser_w4: outputs/train/obstacle_reach_decision_diffuser_4000 --guidance_weight=4
  diffuser: outputs/train/obstacle_reach_diffuser_4000
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_padding_mask
