# As experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_estimate_noise.yaml, with the estimates kept in the
# observation history (this release: each step's estimate replaces its raw reading in the 2-frame
# history, so the embedding no longer reads the motion between a filtered frame and a raw, noisy one):
# Decision Diffuser at state_filter_gain 0.25 (the default) and 0.5, clean and under 1 cm of observation
# noise, on the `validation` panel.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_history_025: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.25 --guidance_weight=1.2
  dd_history_05: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_filtered_history_noise
