# EdgeGrasp from the camera at this release's planner defaults (issue 19: Decision Diffuser at
# Diffuser's level, "the same rule on the pixel rows"): the checkpoints of
# configs/train/edge_grasp_pixels_hold_{diffuser,decision_diffuser}.json, trained on 200 camera
# demonstrations recorded for 4 more frames after success (--hold_steps=4, the expert lifting on),
# with the camera recipe of experiments/2026-12-16-cameras-first-recipe/edge_grasp_pixels.yaml (2000 steps, batch 32, one image frame, 76x76
# random crop of agentview and robot0_eye_in_hand, proprioception; no environment state). Nothing
# here was tuned on pixels or on this task: every row runs its policy's defaults, chosen on the
# state-based ObstacleReach validation panel (Decision Diffuser: replanning every 2 steps, the
# inverse dynamics' own learning rate, the filtered state estimate). The oracle rows do not depend
# on the data and are in experiments/2026-12-16-cameras-first-recipe/edge_grasp_baselines.yaml (same panel, env and perturbations).
# Perturbations: a distractor box only the cameras see, 1 cm noise on the proprioception, and the
# contact change of this task (the platform 3 cm taller). Episodes stop at 150 steps.
# The data (7 minutes here, 36 frames/s; 14,794 frames, 100% success, 20% of episodes touch):
#   lerobot-diffuser-collect --env.type=robosuite --env.task=EdgeGrasp --episodes=200 \
#       --env.privileged_state=false --env.camera_name=agentview,robot0_eye_in_hand \
#       --hold_steps=4 --repo_id=local/edge_grasp_hold --root=outputs/data/edge_grasp_hold
#   lerobot-diffuser-label-returns --repo_id=local/edge_grasp_hold --root=outputs/data/edge_grasp_hold \
#       --output_repo_id=local/edge_grasp_hold_rtg --output_root=outputs/data/edge_grasp_hold_rtg \
#       --reward.type=composite --reward.success_bonus=1.0 --reward.time_penalty=0.01 \
#       --reward.collision_penalty=0.5 --discount=0.99
#   for p in decision_diffuser diffuser; do
#       lerobot-train --config_path=configs/train/edge_grasp_pixels_hold_$p.json; done
#   lerobot-diffuser-eval --config_path=configs/eval/edge_grasp_pixels_hold.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  diffuser: outputs/train/edge_grasp_pixels_hold_diffuser
  decision_diffuser: outputs/train/edge_grasp_pixels_hold_decision_diffuser
seeds: test
max_steps: 150
perturbations:
  - none
  - distractor
  - obs_noise=0.01
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold
