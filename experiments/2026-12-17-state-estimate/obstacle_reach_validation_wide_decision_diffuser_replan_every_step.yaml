# Decision Diffuser replanning at every control step (--n_action_steps=1, the reference's cadence; every
# action is then a new plan's own first one, drawn from the state estimate) against its default 2, at this
# release's state filter (gain 0.5), clean and under 1 cm of observation noise, on the 150 validation seeds
# (2000000-2000149; the default's rows: experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml
# and experiments/2026-12-17-state-estimate/obstacle_reach_validation_wide_decision_diffuser_gain.yaml). The checkpoint of
# configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-state-estimate/obstacle_reach_validation_wide_decision_diffuser_replan_every_step.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_replan_every_step: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --n_action_steps=1 --guidance_weight=1.2
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_replan_every_step
