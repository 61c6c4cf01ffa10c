# Issue 19, a diagnostic of the camera rows' last centimetres: does the guidance wash out the target? The composed
# camera Decision Diffuser trained on agentview + sideview holds the target's x and z in its embedding
# (experiments/2026-12-20-camera-target-reading/encoder_target_probe.py: R^2 0.76 / 0.55) but its plans at (2.0, 2.0) do not follow them
# (experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_sideview.yaml: slope 0.08 / 1.00 / -0.03). The
# observation embedding conditions both branches of classifier-free guidance, so the weights should not remove what
# the plans take from it; this checks it without guidance: weights (1.0, 0.0) make the composition
# eps_u + 1.0 (eps_return - eps_u) = eps_return, the return-conditioned prediction alone, on the same clean row.
# Expectation, written before the run: slopes in x and z within 0.2 of (2.0, 2.0)'s; if they reach 0.5, the
# guidance weight, not the training, is what keeps the plans from the target.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_sideview_unguided.yaml --workers=2
#   python experiments/2026-12-20-camera-target-reading/plan_target_error.py --artifact outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_sideview_unguided
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,sideview
policies:
  dd_conditions_sideview_conditional: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_sideview --condition_weights=[1.0,0.0]
seeds: validation
max_steps: 150
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_sideview_unguided
