# The unit-free head for noisy sensors at a smaller noise. At 0.05 of each state dimension's range (1.6, 2.5 and
# 0.8 cm on the end effector's x, y, z) the head cut the collisions over two trainings (48 of 600 episodes against
# the w = 1.2 default's 127) but lost clean success (131 and 136 of 150 against 147 and 136), so missed its rule
# (531 successes against 537). The recipe in metres adds 1 cm to every dimension, 3.4% of the geometric mean of the
# hand's ranges (32, 50, 16 cm). Here 0.03 of each dimension's range (0.96, 1.5 and 0.48 cm on x, y, z; less on the
# quaternion, gripper and scene dimensions), trained twice
# (experiments/2026-12-21-head-noise-in-range-units/obstacle_reach_decision_diffuser_hold_id_range_noise_003{,_seed1001}_4000.json: the 0.05 configs
# with 0.03), sampled at w = 3.0 (this release's state-only default) and gain 0.5, on all 150 validation seeds,
# clean and under 1 cm of observation noise. Rule, written before the run: the head's noise becomes Decision
# Diffuser's default for state-only policies (with cameras none) if over both trainings and both rows it succeeds
# in at least the w = 3.0 default's 546 episodes (283 + 263) and collides in fewer than its 94 (36 + 58). Compared,
# choosing nothing, with 0.05 at w = 3.0 (531 / 48) and the recipe in metres at w = 3.0 (567 / 20).
#   lerobot-train --config_path=experiments/2026-12-21-head-noise-in-range-units/obstacle_reach_decision_diffuser_hold_id_range_noise_003_4000.json
#   lerobot-train --config_path=experiments/2026-12-21-head-noise-in-range-units/obstacle_reach_decision_diffuser_hold_id_range_noise_003_seed1001_4000.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-head-noise-in-range-units/obstacle_reach_validation_wide_decision_diffuser_range_noise_003.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_range_noise_003_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_range_noise_003_4000 --state_filter_gain=0.5 --guidance_weight=3.0
  dd_range_noise_003_seed1001_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_range_noise_003_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_range_noise_003
