# The combined state-based recipe (the head for noisy sensors sampled at guidance weight 3.0) from a
# second training: experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_seed1001_4000.json
# (the same config as experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_4000.json with training seed 1001), on all 150 validation
# seeds (2000000-2000149), clean and under 1 cm of observation noise, gain 0.5. Question: is the first
# run's result (143 / 1 clean, 134 / 8 noisy: 277 successes and 9 collisions of 300, against the
# default's 282 / 46) the recipe or the run? Rule, written before the run: the recipe's clean deficit is
# the recipe's if this run also succeeds in fewer than the default's 147 clean episodes; its collision
# cut is the recipe's if it also collides in fewer than half the default's 46 episodes over both rows.
# Its w = 1.2 clean row is experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_wide_decision_diffuser_state_noise_seed1001.yaml's (140 / 14).
#   lerobot-train --config_path=experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_seed1001_4000.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_wide_decision_diffuser_state_noise_seed1001_guidance.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_state_noise_seed1001_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_state_noise_seed1001_guidance
