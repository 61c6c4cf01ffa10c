# Decision Diffuser trained on the demonstrations held at the target for 4 frames after success
# (experiments/2026-12-17-held-demonstrations/obstacle_reach_decision_diffuser_hold_4000.json) on the `validation` panel: its
# default, then the sampling knobs that move how fast a plan closes in on the target (guidance weight,
# replanning every step, sampling temperature). The test-panel rows: experiments/2026-12-17-held-demonstrations/obstacle_reach_4000_hold.yaml.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-held-demonstrations/obstacle_reach_validation_decision_diffuser_hold.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_hold: outputs/train/obstacle_reach_decision_diffuser_hold_4000 --guidance_weight=1.2
  dd_hold_w4: outputs/train/obstacle_reach_decision_diffuser_hold_4000 --guidance_weight=4.0
  dd_hold_replan_1: outputs/train/obstacle_reach_decision_diffuser_hold_4000 --n_action_steps=1 --guidance_weight=1.2
  dd_hold_t1: outputs/train/obstacle_reach_decision_diffuser_hold_4000 --sampling_temperature=1.0 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_hold
