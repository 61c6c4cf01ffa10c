# A second training of this release's default Decision Diffuser recipe with another seed
# (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000.json: seed 1001, otherwise
# ..._hold_id_lr_4000.json) on all 150 validation seeds (2000000-2000149), clean and under 1 cm of
# observation noise, gain 0.5: how much of the default's lead over the heads trained from perturbed states
# (282 successes in 300 episodes against 275 and 277) one training's luck can be. Compare with the first
# training's rows (obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml and
# obstacle_reach_validation_wide_decision_diffuser_gain.yaml, gain 0.5) and with the perturbed recipe's
# second training (obstacle_reach_validation_wide_decision_diffuser_state_noise_seed1001.yaml, clean only).
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_validation_wide_decision_diffuser_default_seed1001.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_default_seed1001: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000 --state_filter_gain=0.5
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_default_seed1001
