# Decision Diffuser's default sampler, chosen in the closed loop on the `validation` panel
# (2000000-2000049): DDIM steps x sampling temperature with eta = 1 (the temperature scales the
# noise of every step, as the paper's sampler), on the 4000-step checkpoint
# (experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_decision_diffuser_4000.json). The two-mode toy of
# tests/test_sampler.py leaves about a quarter of its samples between the modes at 5 steps and
# temperature 0.5, so the former default (5, 0.5) is measured against more steps and temperature 1.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-15-state-planners-at-4000-steps/obstacle_reach_validation_decision_diffuser_sampler.yaml
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  dd_5_steps_t05: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --sampling_temperature=0.5 --guidance_weight=1.2
  dd_5_steps_t1: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=5 --sampling_temperature=1.0 --guidance_weight=1.2
  dd_10_steps_t05: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=10 --sampling_temperature=0.5 --guidance_weight=1.2
  dd_10_steps_t1: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=10 --sampling_temperature=1.0 --guidance_weight=1.2
  dd_20_steps_t05: outputs/train/obstacle_reach_decision_diffuser_4000 --num_inference_steps=20 --sampling_temperature=0.5 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_sampler
