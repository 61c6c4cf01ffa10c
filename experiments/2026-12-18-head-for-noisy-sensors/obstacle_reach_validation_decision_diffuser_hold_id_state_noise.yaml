# Decision Diffuser whose inverse-dynamics head trained on current states perturbed by 1 cm of noise
# (std 0.01 in the state's own units, on s_t and on the states of its observation embedding;
# experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_4000.json, the held data, this
# release's other defaults), on the `validation` panel, clean and under 1 cm of observation noise: with
# the state filter at its default gain 0.5, and with the observation alone (gain 1); then, run after
# those, a head trained at 0.5 cm (experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_0005_4000.json). Compare with the
# head trained on the data's own states (experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml,
# gain 0.5, same seeds).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_decision_diffuser_hold_id_state_noise.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_state_noise: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  dd_state_noise_raw: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --state_filter_gain=1.0 --guidance_weight=1.2
  dd_state_noise_0005: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_0005_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_hold_id_state_noise
