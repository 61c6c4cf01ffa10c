# Decision Diffuser trained 4x longer (experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_decision_diffuser_4000.json:
# 4000 steps, the weight average from step 2000, as the paper's code) on the `validation` panel
# (2000000-2000049), disjoint from the `test` panel of the README's tables, at its former default of
# 20 DDIM steps and at 10 and 5: how many denoising steps it needs, and whether the longer budget
# fixes what the 1000-step model lacked. Its `num_inference_steps` default was chosen from this artifact.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_validation_decision_diffuser_4000.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd4000_20_steps: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=20 --guidance_weight=1.2
  dd4000_10_steps: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=10 --guidance_weight=1.2
  dd4000_5_steps: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_4000
