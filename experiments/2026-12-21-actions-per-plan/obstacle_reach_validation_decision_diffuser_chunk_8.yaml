# Does the camera recipe's chunk length carry to the state-based default? From the cameras, executing 8 actions
# per plan won on the validation panel (146 / 3 of 150 against 139 / 7 at 2; experiments/2026-12-21-actions-per-plan/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_chunks.yaml).
# The library default, 2, was chosen state-based on the former data and defaults. This runs the state-based
# checkpoint at this release's defaults (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json, the
# filtered state estimate at gain 0.5, as obstacle_reach_4000_hold_headline.yaml) at 2 and 8 actions per plan on
# the validation panel, clean and under 1 cm of noise. Rule, written before the run: the library default
# (--policy.n_action_steps) becomes 8 if at 8 the two rows together succeed at least as often and collide in no
# more episodes than at 2; otherwise it stays 2 and 8 is the camera recipe's own setting, written into its training
# config (a checkpoint carries its n_action_steps, so lerobot-eval uses it as well).
#   lerobot-train --config_path=configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-actions-per-plan/obstacle_reach_validation_decision_diffuser_chunk_8.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser_chunk_2: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --n_action_steps=2 --guidance_weight=1.2
  decision_diffuser_chunk_8: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --n_action_steps=8 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_chunk_8
