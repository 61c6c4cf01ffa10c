# Diffuser (configs/train/obstacle_reach_diffuser_hold_4000.json, its defaults) on the 150 validation seeds
# (2000000-2000149), clean and under 1 cm of observation noise: the row to set beside Decision Diffuser's
# on the same seeds (experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml and
# experiments/2026-12-17-state-estimate/obstacle_reach_validation_wide_decision_diffuser_gain.yaml), to see whether the test panel's gap under
# noise holds on more seeds.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-state-estimate/obstacle_reach_validation_wide_diffuser.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser: outputs/train/obstacle_reach_diffuser_hold_4000
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_diffuser
