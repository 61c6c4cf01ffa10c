# Issue 19 from ObstacleReach's cameras on the test panel: the default checkpoint of
# configs/train/obstacle_reach_pixels_hold_decision_diffuser.json (data and training in
# obstacle_reach_pixels_hold.yaml's comments) at guidance weight 2.0, the weight the validation panel
# chose for these pixels (experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_guidance.yaml: 141 / 21
# successes / colliding episodes of 150 against 132 / 39 at 1.2 and 128 / 20 at 3.0). Run once, after
# that choice; the w = 1.2 and 3.0 rows on these seeds are experiments/2026-12-18-collision-filtered-candidates/obstacle_reach_pixels_hold_candidates.yaml's and
# experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_guidance.yaml's. Rule, written before the run (issue 19's, on the clean row):
# success within Diffuser's interval (100% [93, 100]: at least 47 of 50) and no colliding episode
# (Diffuser's none). The library default stays 1.2 whatever this says (EdgeGrasp's cameras: 83 / 9 of 100
# at 2.0 against 87 / 11 at 1.2 on its validation panel).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_guidance_w2.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_w2: outputs/train/obstacle_reach_pixels_hold_decision_diffuser --guidance_weight=2.0
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_guidance_w2
