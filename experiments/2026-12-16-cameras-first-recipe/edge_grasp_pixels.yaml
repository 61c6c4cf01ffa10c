# EdgeGrasp from the camera (issue: image-conditioned planners next to Diffusion Policy): the
# checkpoints of experiments/2026-12-16-cameras-first-recipe/edge_grasp_pixels_{diffusion,diffuser,decision_diffuser}.json
# (2000 steps, batch 32, one image frame, 76x76 random crop of two 84x84 cameras, agentview and
# robot0_eye_in_hand, plus proprioception; no environment state) on the held-out `test` panel.
# Every learned row runs its policy's defaults (nothing here was tuned on pixels; the defaults were
# chosen on the state-based ObstacleReach validation panel). `diffuser_one_candidate` is the same
# checkpoint planning one candidate instead of ranking 16 by its value head (does the ranking
# default, chosen on ObstacleReach, hold on this task?). The oracle rows (`expert`; `mpc`, n/a on
# this task) are in experiments/2026-12-16-cameras-first-recipe/edge_grasp_baselines.yaml. Decision Diffuser with 8 candidates and the
# collision filter (about 11 s an episode here) runs on the clean row and the platform change only,
# in experiments/2026-12-16-cameras-first-recipe/edge_grasp_pixels_filters.yaml.
# Perturbations: a distractor box only the cameras see, 1 cm noise
# on the proprioception, and the contact change of this task (the platform 3 cm taller).
# Episodes stop at 150 steps (the expert succeeds in about 70).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-16-cameras-first-recipe/edge_grasp_pixels.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  diffusion: outputs/train/edge_grasp_pixels_diffusion
  diffuser: outputs/train/edge_grasp_pixels_diffuser
  diffuser_one_candidate: outputs/train/edge_grasp_pixels_diffuser --num_candidates=1
  decision_diffuser: outputs/train/edge_grasp_pixels_decision_diffuser
seeds: test
max_steps: 150
perturbations:
  - none
  - distractor
  - obs_noise=0.01
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels
