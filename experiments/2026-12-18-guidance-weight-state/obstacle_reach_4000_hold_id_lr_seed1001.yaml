# This release's state-based Decision Diffuser from its second training,
# experiments/2026-12-18-guidance-weight-state/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000.json (the default's config with
# training seed 1001; its validation rows, 255 successes and 81 colliding episodes of 300 against the
# first training's 282 / 46: experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_wide_decision_diffuser_seed1001.yaml), at its
# defaults (gain 0.5, w = 1.2) on the held-out `test` panel (50 seeds), clean and under 1 cm of
# observation noise: what a user who trains the default again should expect, beside the first training's
# rows (98% / 4% and 74% / 44%) and the combined recipe's two trainings
# (obstacle_reach_4000_hold_id_state_noise{,_seed1001}_guidance.yaml). It chooses nothing; written after
# the validation rows.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_4000_hold_id_lr_seed1001.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_default_seed1001: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_id_lr_seed1001
