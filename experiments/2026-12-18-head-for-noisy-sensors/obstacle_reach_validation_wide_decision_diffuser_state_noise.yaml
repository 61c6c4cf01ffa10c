# The head trained from current states perturbed by 1 cm
# (experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_4000.json) on 100 more validation
# seeds (2000050-2000149), clean and under 1 cm of observation noise, gain 0.5, to decide between it and
# the head trained on the data's states, whose rows on the same seeds are dd_gain_05 of
# experiments/2026-12-17-state-estimate/obstacle_reach_validation_wide_decision_diffuser_gain.yaml. Rule, as for the filter's gain: success over
# the 150 validation seeds and both rows first, then collisions.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_wide_decision_diffuser_state_noise.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_state_noise: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: "2000050:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_state_noise
