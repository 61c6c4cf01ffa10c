# Decision Diffuser on the held demonstrations with its inverse dynamics trained on next states perturbed
# by noise of std 0.05 in normalised units (about 1 cm, the planner's own error;
# experiments/2026-12-17-held-demonstrations/obstacle_reach_decision_diffuser_hold_id_noise_4000.json), the observation embedding
# kept: on the `validation` panel, next to experiments/2026-12-17-held-demonstrations/obstacle_reach_validation_decision_diffuser_hold.yaml's
# default row. Its near misses push toward the target at half the demonstrations' action; an inverse
# dynamics that can trust the planned step less leans more on the observation.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-held-demonstrations/obstacle_reach_validation_decision_diffuser_hold_id_noise.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_hold_id_noise: outputs/train/obstacle_reach_decision_diffuser_hold_id_noise_4000 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_hold_id_noise
