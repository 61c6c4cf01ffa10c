# This release's Decision Diffuser (the inverse-dynamics head trained at 1e-3,
# configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json, acting on the state estimate at
# every step with state_filter_gain 0.25, the default; the checkpoint predates that default, so it is
# passed) beside Diffuser (configs/train/obstacle_reach_diffuser_hold_4000.json) on the held-out `test`
# panel (50 seeds), clean and under 1 cm of observation noise. Chosen on the validation panel:
# experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_estimate_noise.yaml.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-state-estimate/obstacle_reach_4000_hold_estimate.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser: outputs/train/obstacle_reach_diffuser_hold_4000
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.25 --guidance_weight=1.2
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_estimate
