# The head trained with 1 cm of current-state noise on half of its training windows, the data's own
# states on the others (experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_half_4000.json),
# on all 150 validation seeds (2000000-2000149), clean and under 1 cm of observation noise, gain 0.5.
# Compare with the default head (282 successes / 46 collisions over these 300 episodes) and the head
# perturbed on every window (275 / 22): experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml
# and experiments/2026-12-17-state-estimate/obstacle_reach_validation_wide_decision_diffuser_gain.yaml (default), ..._hold_id_state_noise.yaml and
# experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_wide_decision_diffuser_state_noise.yaml (every window). Rule, fixed before this run: it replaces the
# default recipe if its successes are at least the default's 282 and its collisions fewer than 46.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_wide_decision_diffuser_state_noise_half.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_state_noise_half: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_half_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_state_noise_half
