# A second training of this release's state-based Decision Diffuser
# (experiments/2026-12-18-guidance-weight-state/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000.json: the default's config,
# obstacle_reach_decision_diffuser_hold_id_lr_4000.json, with training seed 1001) at its defaults (gain
# 0.5, w = 1.2) on all 150 validation seeds (2000000-2000149), clean and under 1 cm of observation
# noise: the default's own spread over trainings, against which the combined recipe's two trainings
# (the head for noisy sensors at w = 3.0: 277 / 9 and 290 / 11 successes / collisions of 300;
# ..._state_noise_guidance.yaml and ..._state_noise_seed1001_guidance.yaml) are read. The first
# training's rows: 147 / 9 clean, 135 / 37 noisy (282 / 46). Rule, written before the run: if this
# training's total also falls below the recipe's mean (283.5), the recipe is at least the default's
# equal on success over trainings and a candidate default for state-only policies (a decision for a
# later release, with its own test); if not, the default stays on the evidence.
#   lerobot-train --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_wide_decision_diffuser_seed1001.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_default_seed1001: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_seed1001
