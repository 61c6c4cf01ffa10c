# Diffuser's warm start at 3 reverse steps instead of 4 (--warm_start_timestep=29: t = 29, 19, 9 of the default
# 10 DDIM steps over 100, against the default 39: t = 39, 29, 19, 9), on the 150 validation seeds
# (2000000-2000149), clean and under 1 cm of observation noise, beside the default on the same checkpoint
# (configs/train/obstacle_reach_diffuser_hold_4000.json). Why: issue 19's speed target, 16 ranked candidates with
# every filter at most 62 ms a plan, is met with 2 threads and missed with 1 (benchmarks/bench_candidates.py,
# 2026-12-21: 61.0 and 66.8 ms; about 13 ms of a plan is each U-Net call on 16 candidates, 4 of them warm).
# Rule, written before the run: 3 steps becomes Diffuser's warm-start default if over both rows (300 episodes) it
# succeeds in at least as many episodes as the default and collides in no more.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-diffuser-warm-start-steps/obstacle_reach_validation_wide_diffuser_warm_start_3_steps.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser: outputs/train/obstacle_reach_diffuser_hold_4000
  diffuser_warm_3_steps: outputs/train/obstacle_reach_diffuser_hold_4000 --warm_start_timestep=29
seeds: "2000000:2000150"
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_wide_diffuser_warm_start_3_steps
