# Tuning runs on the `validation` panel (2000000-2000049), disjoint from the `test` panel of the
# README's tables: which return condition Decision Diffuser uses, whether it replans every step, how
# many denoising steps it needs, and Diffuser's candidates and value-guidance scale. Every setting
# in configs/eval/obstacle_reach.yaml was chosen from this artifact.
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_validation.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_episode_return: outputs/train/obstacle_reach_decision_diffuser
  dd_return_to_go: outputs/train/obstacle_reach_decision_diffuser_rtg
  dd_episode_return_replan_every_step: outputs/train/obstacle_reach_decision_diffuser --n_action_steps=1
  dd_episode_return_10_steps: outputs/train/obstacle_reach_decision_diffuser --num_inference_steps=10
  dd_episode_return_4_steps: outputs/train/obstacle_reach_decision_diffuser --num_inference_steps=4
  diffuser: outputs/train/obstacle_reach_diffuser
  diffuser_16_ranked: outputs/train/obstacle_reach_diffuser --num_candidates=16
  diffuser_guided_0.1: outputs/train/obstacle_reach_diffuser --guide_scale=0.1
  diffuser_guided_0.1_16_ranked: outputs/train/obstacle_reach_diffuser --guide_scale=0.1 --num_candidates=16
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation
