# The head for noisy sensors (experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_4000.json)
# at guidance weight 3.0 on the 100 more validation seeds (2000050-2000149), clean and under 1 cm of
# observation noise, gain 0.5; with experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_id_state_noise_guidance.yaml
# it covers the 150 validation seeds. Rule, written before the run: success over the 150 seeds and both
# rows first (the default, dd_gain_05 of experiments/2026-12-17-state-estimate/obstacle_reach_validation_wide_decision_diffuser_gain.yaml with
# its 50-seed rows: 282 of 300), then collisions (the default: 46).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_wide_decision_diffuser_state_noise_guidance.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_state_noise_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: "2000050:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_state_noise_guidance
