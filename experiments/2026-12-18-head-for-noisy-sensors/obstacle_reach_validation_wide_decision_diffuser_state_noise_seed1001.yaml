# A second training of the perturbed-head recipe (experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_seed1001_4000.json:
# the same config with training seed 1001) on all 150 validation seeds (2000000-2000149), clean, gain 0.5: is
# the first run's clean deficit against the default (139 against 147 clean successes on these seeds) the
# recipe or the run? Clean only: the deficit in question is the clean one.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_wide_decision_diffuser_state_noise_seed1001.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_state_noise_seed1001: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: "2000000:2000150"
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_state_noise_seed1001
