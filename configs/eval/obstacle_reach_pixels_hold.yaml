# ObstacleReach from the camera at this release's planner defaults (issue 19: Decision Diffuser at
# Diffuser's level, "the same rule on the pixel rows"): the checkpoints of
# configs/train/obstacle_reach_pixels_hold_{diffuser,decision_diffuser}.json, trained on 200 camera
# demonstrations recorded for 4 more frames after success (--hold_steps=4, as the state-based
# headline's data), with the camera recipe of experiments/2026-12-16-cameras-first-recipe/obstacle_reach_pixels.yaml (2000 steps, batch 32, one
# image frame, 76x76 random crop of agentview and robot0_eye_in_hand, proprioception; no
# environment state). Nothing here was tuned on pixels: every row runs its policy's defaults,
# chosen on the state-based validation panel (Decision Diffuser: replanning every 2 steps, the
# inverse dynamics' own learning rate, the filtered state estimate). Oracle rows beside them.
# The data:
#   lerobot-diffuser-collect --env.type=robosuite --env.task=ObstacleReach --episodes=200 \
#       --env.obs_type=pixels_agent_pos --env.privileged_state=false \
#       --env.camera_name=agentview,robot0_eye_in_hand --hold_steps=4 \
#       --repo_id=local/obstacle_reach_pixels_hold --root=outputs/data/obstacle_reach_pixels_hold
#   lerobot-diffuser-label-returns --repo_id=local/obstacle_reach_pixels_hold \
#       --root=outputs/data/obstacle_reach_pixels_hold \
#       --output_repo_id=local/obstacle_reach_pixels_hold_rtg \
#       --output_root=outputs/data/obstacle_reach_pixels_hold_rtg \
#       --reward.type=composite --reward.success_bonus=1.0 --reward.time_penalty=0.01 \
#       --reward.collision_penalty=0.5 --discount=0.99
#   for p in decision_diffuser diffuser; do
#       lerobot-train --config_path=configs/train/obstacle_reach_pixels_hold_$p.json; done
#   lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_pixels_hold.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  diffuser: outputs/train/obstacle_reach_pixels_hold_diffuser
  decision_diffuser: outputs/train/obstacle_reach_pixels_hold_decision_diffuser
  mpc: builtin
  expert: builtin
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold
