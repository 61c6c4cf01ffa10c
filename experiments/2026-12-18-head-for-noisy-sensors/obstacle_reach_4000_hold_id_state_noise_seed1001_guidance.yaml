# The combined state-based recipe (the head for noisy sensors at guidance weight 3.0) from its second
# training, experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_seed1001_4000.json
# (training seed 1001; its validation rows: experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_wide_decision_diffuser_state_noise_seed1001_guidance.yaml),
# on the held-out `test` panel (50 seeds), clean and under 1 cm of observation noise, gain 0.5: what a
# user who trains the recipe again should expect, beside the first training's rows
# (obstacle_reach_4000_hold_id_state_noise_guidance.yaml, same seeds and perturbations). It chooses
# nothing; written after the validation rows.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_4000_hold_id_state_noise_seed1001_guidance.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_state_noise_seed1001_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_id_state_noise_seed1001_guidance
