# Issue 19 (Decision Diffuser's collisions at most Diffuser's), from the camera on ObstacleReach, on
# the test panel: the default checkpoint of configs/train/obstacle_reach_pixels_hold_decision_diffuser.json
# (data and training in obstacle_reach_pixels_hold.yaml) sampled at guidance weight 3.0, the weight
# that cut the state-based clean collisions on the validation panel (6% -> 2%;
# experiments/2026-12-18-guidance-weight-state/obstacle_reach_validation_decision_diffuser_hold_guidance.yaml) and cost EdgeGrasp 18 points of
# validation success from the cameras. Nothing here is tuned on ObstacleReach's pixels, and no default
# changes with the result; the default row at w = 1.2 is experiments/2026-12-18-collision-filtered-candidates/obstacle_reach_pixels_hold_candidates.yaml's
# (the same checkpoint, seeds and perturbations). Rule, written before the run (issue 19's, on the
# clean row): success within Diffuser's interval (100% [93, 100]: at least 47 of 50) and collisions at
# most Diffuser's (none of 50).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_guidance.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_w3: outputs/train/obstacle_reach_pixels_hold_decision_diffuser --guidance_weight=3.0
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_guidance
