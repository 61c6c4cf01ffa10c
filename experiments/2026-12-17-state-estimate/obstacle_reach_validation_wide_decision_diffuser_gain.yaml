# Decision Diffuser's state_filter_gain on 100 more validation seeds (2000050-2000149, disjoint from the
# `test` panel and from the 50 `validation` seeds): on those 50, gains 0.25 and 0.5 tied on success, clean
# and under 1 cm of observation noise (experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml),
# too few seeds to choose between them. The checkpoint of
# configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json, the estimate kept in the history.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-state-estimate/obstacle_reach_validation_wide_decision_diffuser_gain.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_gain_025: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.25 --guidance_weight=1.2
  dd_gain_035: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.35 --guidance_weight=1.2
  dd_gain_05: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: "2000050:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_gain
