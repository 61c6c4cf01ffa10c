# Decision Diffuser's head acting on the state estimate at every step (this release: at a planning step
# the plan's own first action, drawn from the estimate; between plans the estimate feeds the head's
# state *and* its observation embedding, which read the raw observation before), under 1 cm of
# observation noise, on the `validation` panel; the checkpoint of
# configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json at state_filter_gain 0.25 (the
# default) and 0.5. Compare experiments/2026-12-17-inverse-dynamics-learning-rate/obstacle_reach_validation_decision_diffuser_id_lr_noise.yaml (the same rows
# before the change).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_estimate_noise.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_estimate_025: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.25 --guidance_weight=1.2
  dd_estimate_05: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_estimate_noise
