# Issue 19 from the cameras on EdgeGrasp, validation panel: Decision Diffuser
# (configs/train/edge_grasp_pixels_hold_decision_diffuser.json) at guidance weights between the default
# 1.2 and the 3.0 that cut clean collisions state-based but cost 18 points of success here
# (experiments/2026-12-18-guidance-weight-state/edge_grasp_pixels_hold_validation_decision_diffuser_guidance.yaml): w = 1.5 and 2.0. The default's
# rows are those of experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_validation_decision_diffuser_candidates.yaml (same checkpoint,
# seeds, perturbations and episode limit; the evaluation is deterministic given seed and checkpoint).
# Rule, written before the run: a weight replaces the default from the cameras only if, over both rows,
# it succeeds at least as often as the default (87 of 100) with fewer collisions (11 of 100).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-guidance-weight-state/edge_grasp_pixels_hold_validation_decision_diffuser_guidance_mild.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_w15: outputs/train/edge_grasp_pixels_hold_decision_diffuser --guidance_weight=1.5
  decision_diffuser_w2: outputs/train/edge_grasp_pixels_hold_decision_diffuser --guidance_weight=2.0
seeds: validation
max_steps: 150
perturbations:
  - none
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_validation_decision_diffuser_guidance_mild
