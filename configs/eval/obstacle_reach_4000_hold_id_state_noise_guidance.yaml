# The head for noisy sensors (experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_4000.json)
# at guidance weight 3.0, measured on `validation` in
# experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_id_state_noise_guidance.yaml and
# experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_wide_decision_diffuser_state_noise_guidance.yaml, on the held-out `test` panel
# (50 seeds), clean and under 1 cm of observation noise, gain 0.5. The rows it is read against are in
# experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_4000_hold_id_state_noise.yaml (the same head at the default weight, this release's
# Decision Diffuser, Diffuser) and experiments/2026-12-18-guidance-weight-state/obstacle_reach_4000_hold_guidance.yaml (the default head at w = 3.0),
# same seeds and perturbations; the evaluation is deterministic given seed and checkpoint.
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_4000_hold_id_state_noise_guidance.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_state_noise_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_id_state_noise_guidance
