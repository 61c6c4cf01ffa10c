# Decision Diffuser conditioned on two labels composed with classifier-free guidance (Ajay et al. sec. 3.3):
# the episode's return and the absence of contact (observation.episode_no_contact), each with its own
# embedding and independent dropout (experiments/2026-12-18-composed-conditions-state/obstacle_reach_decision_diffuser_hold_conditions_4000.json,
# the held data, this release's other defaults), on the `validation` panel, clean and under 1 cm of
# observation noise: both conditions at the default weight, "no contact" at twice the weight, and "no
# contact" at weight 0 (the same checkpoint guided by the return alone). Compare with the single return
# condition (experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml, gain 0.5, same seeds).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-composed-conditions-state/obstacle_reach_validation_decision_diffuser_hold_conditions.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_conditions: outputs/train/obstacle_reach_decision_diffuser_hold_conditions_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  dd_conditions_no_contact_x2: outputs/train/obstacle_reach_decision_diffuser_hold_conditions_4000 --state_filter_gain=0.5 --condition_weights=[1.2,2.4]
  dd_conditions_return_only: outputs/train/obstacle_reach_decision_diffuser_hold_conditions_4000 --state_filter_gain=0.5 --condition_weights=[1.2,0.0]
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_hold_conditions
