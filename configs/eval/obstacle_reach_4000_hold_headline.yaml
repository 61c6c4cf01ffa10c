# The headline comparison re-run on the held demonstrations (`lerobot-diffuser-collect --hold_steps=4`),
# every learned policy trained on the same data for 4000 steps at batch 64 and U-Net widths (64, 128, 256):
# Diffusion Policy (configs/train/obstacle_reach_diffusion_hold_4000.json, LeRobot's own `diffusion` at the
# settings of experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_diffusion_4000.json), Diffuser (configs/train/obstacle_reach_diffuser_hold_4000.json,
# 16 candidates ranked by its value head, warm start) and Decision Diffuser
# (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json, this release's defaults:
# state_filter_gain 0.5, which the checkpoint predates, hence the flag) and its option for noisy sensors
# (experiments/2026-12-18-head-for-noisy-sensors/obstacle_reach_decision_diffuser_hold_id_state_noise_4000.json, the head trained from
# current states perturbed by 1 cm), next to the built-in baselines,
# on the held-out `test` panel (50 seeds), clean and under 1 cm of observation noise. Every setting was
# chosen on the `validation` panel.
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_4000_hold_headline.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffusion: outputs/train/obstacle_reach_diffusion_hold_4000
  diffuser: outputs/train/obstacle_reach_diffuser_hold_4000
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  decision_diffuser_noisy_sensors: outputs/train/obstacle_reach_decision_diffuser_hold_id_state_noise_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  mpc: builtin
  expert: builtin
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold_headline
