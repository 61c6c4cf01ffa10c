# Issue 19 from the cameras on EdgeGrasp, validation panel: Decision Diffuser
# (configs/train/edge_grasp_pixels_hold_decision_diffuser.json) at classifier-free guidance weight
# w = 3.0 and 4.0 instead of the default 1.2, the weights that cut clean collisions state-based on
# ObstacleReach (experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_guidance.yaml). The default's rows
# are those of experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_validation_decision_diffuser_candidates.yaml (same checkpoint,
# seeds, perturbations and episode limit; the evaluation is deterministic given seed and checkpoint).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/edge_grasp_pixels_hold_validation_decision_diffuser_guidance.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_w3: outputs/train/edge_grasp_pixels_hold_decision_diffuser --guidance_weight=3.0
  decision_diffuser_w4: outputs/train/edge_grasp_pixels_hold_decision_diffuser --guidance_weight=4.0
seeds: validation
max_steps: 150
perturbations:
  - none
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_validation_decision_diffuser_guidance
