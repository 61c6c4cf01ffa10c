# Issue 19, state-based, validation panel: experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_guidance.yaml
# continued to stronger classifier-free guidance, w = 4.0 and 6.0, on the same checkpoint
# (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json), seeds and perturbations; the
# default (w = 1.2) row is that artifact's (the evaluation is deterministic given seed and checkpoint).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_guidance_strong.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser_w4: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=4.0
  decision_diffuser_w6: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=6.0
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_hold_guidance_strong
