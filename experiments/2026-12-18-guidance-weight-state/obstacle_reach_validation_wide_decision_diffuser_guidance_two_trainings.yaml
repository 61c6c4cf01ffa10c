# Guidance weight 3.0 for the default head, over two trainings. On the 50 validation seeds w = 3.0 was the smallest
# weight with the fewest clean collisions for the default checkpoint (100% / 2% against 98% / 6% at 1.2), and on
# the test panel it met issue 19's clean rule (98% / 2%, as Diffuser), but it was never run on the 150 validation
# seeds nor on a second training. Here the default's two trainings
# (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json, experiments/2026-12-18-guidance-weight-state/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000.json, retrained) at w = 3.0, gain 0.5,
# on all 150 validation seeds, clean and under 1 cm of observation noise. Their w = 1.2 rows on these seeds
# (docs/RESULTS.md, "The default from a second training"): seed 1000 147 / 9 clean, 135 / 37 noisy; seed 1001
# 136 / 24 and 119 / 57 (experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_wide_decision_diffuser_seed1001.yaml).
# Rule, written before the run: w = 3.0 becomes the default for state-only policies (cameras keep 1.2, which
# EdgeGrasp's validation chose) if over both trainings and both rows it succeeds in at least w = 1.2's 537
# episodes and collides in fewer than its 127.
#   lerobot-train --config_path=configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json
#   lerobot-train --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_wide_decision_diffuser_guidance_two_trainings.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_default_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=3.0
  dd_default_seed1001_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_seed1001_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_guidance_two_trainings
