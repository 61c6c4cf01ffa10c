# ObstacleReach from the camera (issue: image-conditioned planners next to Diffusion Policy): the
# checkpoints of configs/train/obstacle_reach_pixels_diffusion.json, experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels_diffuser.json, experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels_decision_diffuser.json
# (2000 steps, batch 32, one image frame, 76x76 random crop of two 84x84 cameras, agentview and
# robot0_eye_in_hand, plus proprioception; no environment state: the target and the wall are seen,
# never read) on the held-out `test` panel. Every learned row runs its policy's defaults (nothing
# here was tuned on pixels; the defaults were chosen on the state-based ObstacleReach validation
# panel). `decision_diffuser_filters` is Decision Diffuser ranking 8 candidates with the collision
# filter on a private copy of the live scene (the robot's world model, not the policy's input); it
# runs on the clean row and the contact change only, in experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels_filters.yaml, for the
# 2-core machine's time. Oracle rows (`mpc`, `expert`): experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels_baselines.yaml.
# Perturbations: a distractor box only the cameras see, 1 cm noise on the proprioception, and the
# contact change of this task (the wall moved 3 cm along +y after the reset).
# Episodes stop at 150 steps (the expert reaches in about 50).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  diffusion: outputs/train/obstacle_reach_pixels_diffusion
  diffuser: outputs/train/obstacle_reach_pixels_diffuser
  diffuser_one_candidate: outputs/train/obstacle_reach_pixels_diffuser --num_candidates=1
  decision_diffuser: outputs/train/obstacle_reach_pixels_decision_diffuser
seeds: test
max_steps: 150
perturbations:
  - none
  - distractor
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels
