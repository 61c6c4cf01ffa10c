# This release's Decision Diffuser (the inverse-dynamics head trained at 1e-3,
# configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json; it acts on the state estimate at
# every step and keeps the estimates in its observation history, state_filter_gain 0.5, the default,
# passed because the checkpoint predates it; and at 0.25, the former default) beside Diffuser
# (configs/train/obstacle_reach_diffuser_hold_4000.json) on the held-out `test` panel (50 seeds), clean
# and under 1 cm of observation noise. The gain was chosen on the validation panel:
# experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-state-estimate/obstacle_reach_4000_hold_filtered_history.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser: outputs/train/obstacle_reach_diffuser_hold_4000
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  decision_diffuser_gain_025: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.25 --guidance_weight=1.2
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_filtered_history
