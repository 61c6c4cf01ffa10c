# The README's headline planners retrained with no loss on the states LeRobot pads past an
# episode's end (experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_{diffuser,decision_diffuser}_4000.json, unchanged
# recipes, this release's `do_mask_loss_for_padding`), at their defaults, on the held-out `test`
# panel (50 seeds, disjoint from collection and from the `validation` panel of
# experiments/2026-12-17-padding-mask/obstacle_reach_validation_padding_mask.yaml), clean and under 1 cm of observation noise. The
# built-in baselines on this panel: experiments/2026-12-15-state-planners-at-1000-steps/baselines.yaml (mpc and expert do not depend on training).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-padding-mask/obstacle_reach_4000_padding_mask.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser: outputs/train/obstacle_reach_diffuser_4000
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_4000 --guidance_weight=1.2
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_padding_mask
