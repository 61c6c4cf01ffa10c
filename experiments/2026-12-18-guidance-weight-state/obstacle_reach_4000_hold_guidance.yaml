# Issue 19, state-based, test panel: the headline's Decision Diffuser
# (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json, as in
# obstacle_reach_4000_hold_headline.yaml, whose decision_diffuser row this one repeats) at its default
# classifier-free guidance weight (w = 1.2) and at w = 3.0, the smallest weight that cut clean
# collisions on the validation panel (experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_guidance.yaml:
# 6% -> 2%, success 98% -> 100%; 4.0 the same, 6.0 no better). Clean and under 1 cm of observation noise.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_4000_hold_guidance.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  decision_diffuser_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_guidance
