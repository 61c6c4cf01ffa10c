# Both planners retrained on demonstrations that go on for 4 frames after success, the expert
# holding at the target (`lerobot-diffuser-collect --hold_steps=4`, configs/README.md;
# configs/train/obstacle_reach_diffuser_hold_4000.json, experiments/2026-12-17-held-demonstrations/obstacle_reach_decision_diffuser_hold_4000.json, the 4000-step recipes
# otherwise unchanged), at their defaults, on the held-out `test` panel (50 seeds, disjoint
# from collection and from the `validation` panel), clean and under 1 cm of observation noise.
# Without held frames no recorded state is inside the 3 cm success radius (an episode ends with the
# observation before its successful action): experiments/2026-12-17-padding-mask/obstacle_reach_4000_padding_mask.yaml is that run.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-17-held-demonstrations/obstacle_reach_4000_hold.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  diffuser: outputs/train/obstacle_reach_diffuser_hold_4000
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_hold_4000 --guidance_weight=1.2
seeds: test
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_4000_hold
