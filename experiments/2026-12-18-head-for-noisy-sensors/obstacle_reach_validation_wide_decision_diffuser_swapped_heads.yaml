# Which half of a Decision Diffuser checkpoint makes the clean deficit of the head trained from
# perturbed states, the head or the planner? Two trainings differ in their U-Net too (another random
# stream), and state-only the observation encoder has no weights, so the head can be swapped:
#   python experiments/2026-12-18-head-for-noisy-sensors/swap_inverse_dynamics.py --planner outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --head outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --output outputs/ablation/dd_default_planner_state_noise_head
#   python experiments/2026-12-18-head-for-noisy-sensors/swap_inverse_dynamics.py --planner outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --head outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --output outputs/ablation/dd_state_noise_planner_default_head
# then, on all 150 validation seeds, clean and under 1 cm of observation noise, gain 0.5 (the unswapped
# checkpoints' rows on these seeds: experiments/2026-12-17-state-estimate/obstacle_reach_validation_decision_diffuser_filtered_history_noise.yaml,
# experiments/2026-12-17-state-estimate/obstacle_reach_validation_wide_decision_diffuser_gain.yaml, experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_decision_diffuser_hold_id_state_noise.yaml,
# experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_wide_decision_diffuser_state_noise.yaml):
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_validation_wide_decision_diffuser_swapped_heads.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  default_planner_state_noise_head: outputs/ablation/dd_default_planner_state_noise_head --state_filter_gain=0.5 --guidance_weight=1.2
  state_noise_planner_default_head: outputs/ablation/dd_state_noise_planner_default_head --state_filter_gain=0.5 --guidance_weight=1.2
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_decision_diffuser_swapped_heads
