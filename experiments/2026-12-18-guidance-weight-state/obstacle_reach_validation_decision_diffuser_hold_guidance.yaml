# Issue 19 (Decision Diffuser's collisions at most Diffuser's), state-based, validation panel: the
# classifier-free guidance weight w (eps = eps_u + w (eps_c - eps_u)) of the headline's Decision
# Diffuser (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json, as in
# obstacle_reach_4000_hold_headline.yaml). The return it is conditioned on penalises contact (the
# composite reward, collision_penalty 0.5), so a stronger pull toward the best return in the data
# might keep plans off the wall. w = 1.2 is the default (the reference's), 1.0 the conditional model
# alone (one U-Net pass a step), 2.0 and 3.0 stronger guidance
# (experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_guidance_strong.yaml goes on to 4.0 and 6.0). Clean and under 1 cm of observation noise.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_guidance.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  decision_diffuser_w1: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.0
  decision_diffuser_w2: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=2.0
  decision_diffuser_w3: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_hold_guidance
