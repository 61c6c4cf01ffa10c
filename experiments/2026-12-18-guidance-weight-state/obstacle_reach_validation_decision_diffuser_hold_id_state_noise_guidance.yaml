# Issue 19, state-based, validation panel: the head for noisy sensors
# (experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_4000.json, inverse dynamics trained
# from current states perturbed by 1 cm) at the guidance weight that met the clean test rule with the
# default head (w = 3.0, experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_guidance.yaml). That head's clean
# deficit (90% / 12% against the default's 98% / 6%) was plans that touch the wall; a stronger pull toward
# the best return in the data kept the default head's plans off it. dd_state_noise repeats its row of
# experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_decision_diffuser_hold_id_state_noise.yaml (the retrained checkpoint's check).
# experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_wide_decision_diffuser_state_noise_guidance.yaml runs w = 3.0 on the 100 more
# validation seeds. Rule, written before the run, as for the filter's gain and the head: success over the
# 150 validation seeds and both rows first (the default: 282 of 300), then collisions (the default: 46).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_id_state_noise_guidance.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_state_noise: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  dd_state_noise_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_hold_id_state_noise_guidance
