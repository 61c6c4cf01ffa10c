# The option measured on `validation` in experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_decision_diffuser_hold_id_state_noise.yaml,
# on the held-out `test` panel (50 seeds), clean and under 1 cm of observation noise: Decision Diffuser
# whose inverse-dynamics head trained on current states perturbed by 1 cm
# (experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_4000.json), beside this release's
# Decision Diffuser (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json) and Diffuser
# (configs/train/obstacle_reach_diffuser_hold_4000.json), every Decision Diffuser row at state_filter_gain 0.5.
# The default was chosen on validation, not here.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_4000_hold_id_state_noise.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser: outputs/train/obstacle_reach_diffuser_hold_4000
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  decision_diffuser_state_noise: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_id_state_noise
