# Decision Diffuser replanning every 2 control steps (10 Hz at the env's 20 Hz), the default chosen
# on the validation panel (experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_decision_diffuser_variants.yaml: 8 -> 2 steps
# cut collisions 26% -> 10% at 70% -> 64% success), on the held-out `test` panel, clean and under
# two perturbations. The checkpoint is experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_decision_diffuser_4000.json,
# trained when 8 was the default (hence the flags; n_action_steps changes no training sample).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_4000_decision_diffuser_replanning.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser_replan_2: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --n_action_steps=2 --guidance_weight=1.2
seeds: test
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_4000_decision_diffuser_replanning
