# Decision Diffuser on the held demonstrations with its inverse dynamics reading the planned state
# 4 steps ahead, a_t = f(s_t, s_t+4) (experiments/2026-12-17-held-demonstrations/obstacle_reach_decision_diffuser_hold_lookahead4_4000.json),
# on the `validation` panel, next to experiments/2026-12-17-held-demonstrations/obstacle_reach_validation_decision_diffuser_hold.yaml's default row.
# Its near misses close in on the target by millimetres a step: one planned step says little next to
# the plan's roughness and the hand's velocity, four steps say four times more.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-held-demonstrations/obstacle_reach_validation_decision_diffuser_hold_lookahead.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_hold_lookahead4: outputs/train/obstacle_reach_decision_diffuser_hold_lookahead4_4000 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_hold_lookahead
