# Decision Diffuser's state filter with a lower gain for the scene (observation.environment_state: the
# target and the obstacle, which stand still in ObstacleReach) than for the robot: the default
# state_filter_gain 0.5 for both, against --state_filter_environment_gain=0.1 (the scene averaged over
# about ten steps), clean and under 1 cm of observation noise on the 150 validation seeds
# (2000000-2000149). The checkpoint of configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_environment_gain.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_environment_gain_01: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --state_filter_environment_gain=0.1 --guidance_weight=1.2
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_environment_gain
