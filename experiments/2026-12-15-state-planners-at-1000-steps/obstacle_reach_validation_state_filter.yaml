# Planning from a filtered state estimate (--policy.state_filter_gain: gain x observed + (1 - gain) x
# the previous plan's prediction of the current state) against the raw observation, on the
# `validation` panel (2000000-2000049), clean and under 1 cm of observation noise, for both
# planners' 4000-step checkpoints at their defaults. It becomes a default only if it wins on the
# clean and the noisy rows alike.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_state_filter.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser: outputs/train/obstacle_reach_diffuser_4000
  diffuser_filtered_05: outputs/train/obstacle_reach_diffuser_4000 --state_filter_gain=0.5
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --n_action_steps=2 --guidance_weight=1.2
  decision_diffuser_filtered_05: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --n_action_steps=2 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_state_filter
