# Issue 19 (Decision Diffuser's collisions at most Diffuser's), from the camera on ObstacleReach, on
# the test panel: the checkpoint of configs/train/obstacle_reach_pixels_hold_decision_diffuser.json
# (data and training in obstacle_reach_pixels_hold.yaml, whose Diffuser rows this compares with)
# proposing 8 candidates at sampling temperature 1.0, of which the first that passes the collision
# filter runs (the filter checks each candidate's end-effector path against a private copy of the live
# scene; the policy sees the wall only in the cameras). The option is EdgeGrasp's from the cameras,
# chosen on that task's validation panel (experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_candidates.yaml); nothing here is
# tuned on ObstacleReach, and no default changes with the result. The default row runs again beside it
# as a check that the retrained checkpoint is the one obstacle_reach_pixels_hold.yaml measured (seeded
# CPU training repeats itself here). Rule, written before the run (issue 19's, on the clean row):
# success within Diffuser's interval (100% [93, 100]: at least 47 of 50) and collisions at most
# Diffuser's (none of 50).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-collision-filtered-candidates/obstacle_reach_pixels_hold_candidates.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser: outputs/train/obstacle_reach_pixels_hold_decision_diffuser
  decision_diffuser_filters_t1: outputs/train/obstacle_reach_pixels_hold_decision_diffuser --num_candidates=8 --sampling_temperature=1.0 --feasibility.collision=true
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_candidates
