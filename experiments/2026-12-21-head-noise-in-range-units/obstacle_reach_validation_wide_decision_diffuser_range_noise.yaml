# A unit-free head for noisy sensors. The state-based recipe (head trained from states + 1 cm of noise,
# sampled at w = 3.0) beat the default over two trainings each (283.5 / 10 of 300 against 282, 255 successes
# and 46, 81 colliding episodes on these seeds) but stayed out of the defaults because its noise is in the
# state's own units (metres). Here the noise is a fraction of each state dimension's range in the training data
# (--policy.inverse_dynamics_state_noise_units=range, 0.05: 1.6, 2.5 and 0.8 cm on the end effector's x, y, z,
# whose ranges are 32, 50 and 16 cm; less than 1 cm on the quaternion, gripper and scene dimensions), trained
# twice (experiments/2026-12-21-head-noise-in-range-units/obstacle_reach_decision_diffuser_hold_id_range_noise{,_seed1001}_4000.json: the recipe's
# configs with that noise), sampled at w = 3.0 and gain 0.5, on all 150 validation seeds, clean and under 1 cm of
# observation noise. Rule, written before the run: the pair becomes Decision Diffuser's default for state-only
# policies if over both trainings and both rows it succeeds in at least the default's 537 episodes (282 + 255)
# and collides in fewer than its 127 (46 + 81); with cameras nothing changes. Compared, choosing nothing, with
# the recipe in metres (277 / 9 and 290 / 11) and Diffuser (278 / 50).
#   lerobot-train --config_path=experiments/2026-12-21-head-noise-in-range-units/obstacle_reach_decision_diffuser_hold_id_range_noise_4000.json
#   lerobot-train --config_path=experiments/2026-12-21-head-noise-in-range-units/obstacle_reach_decision_diffuser_hold_id_range_noise_seed1001_4000.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-head-noise-in-range-units/obstacle_reach_validation_wide_decision_diffuser_range_noise.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_range_noise_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_range_noise_4000 --state_filter_gain=0.5 --guidance_weight=3.0
  dd_range_noise_seed1001_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_range_noise_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_range_noise
