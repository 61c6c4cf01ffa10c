# Tuning Decision Diffuser on the first 20 seeds of the `validation` panel (2000000-2000019; time
# allowed no more this session), disjoint from the `test`
# panel of the README's tables: which return label it conditions on (episode return or return-to-go),
# what its U-Net predicts (clean states or noise, at the same 1000-step budget), 4 denoising steps
# against its default 20, and replanning every step against every 8 (at 4 steps, to keep it
# affordable). Decision Diffuser's defaults were chosen from this artifact.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_decision_diffuser.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_episode_return: outputs/train/obstacle_reach_decision_diffuser --guidance_weight=1.2
  dd_return_to_go: outputs/train/obstacle_reach_decision_diffuser_rtg --guidance_weight=1.2
  dd_episode_return_epsilon: outputs/train/obstacle_reach_decision_diffuser_epsilon --guidance_weight=1.2
  dd_4_steps: outputs/train/obstacle_reach_decision_diffuser --num_inference_steps=4 --guidance_weight=1.2
  dd_4_steps_replan_every_step: outputs/train/obstacle_reach_decision_diffuser --num_inference_steps=4 --n_action_steps=1 --guidance_weight=1.2
seeds: 2000000:2000020
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser
