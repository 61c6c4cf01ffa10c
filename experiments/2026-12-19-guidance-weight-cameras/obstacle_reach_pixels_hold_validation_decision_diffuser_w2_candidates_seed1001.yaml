# Do the collision-filtered candidates help once the weight is 2.0? From ObstacleReach's cameras 8 candidates at
# temperature 1.0 with the collision filter did no better than one plan at w = 1.2 (experiments/2026-12-18-collision-filtered-candidates/obstacle_reach_pixels_hold_candidates.yaml:
# where the wall matters all 8 touch it), and w = 2.0, chosen on the validation panel, halved the collisions. Here both
# together on the second camera training (experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_decision_diffuser_seed1001.json),
# on the validation panel's 50 seeds and three rows, read against that training's w = 2.0 rows of
# experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_guidance_seed1001.yaml (the same seeds). Rule, written before
# the run: the candidates are the option to take to the test panel if over the three rows they collide in fewer
# episodes than w = 2.0's one plan and succeed in at least its successes minus 3; otherwise the README says the filter
# does not help from these cameras at either weight. (Test rows would need the first training's checkpoint.)
#   lerobot-train --config_path=experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_decision_diffuser_seed1001.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_w2_candidates_seed1001.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_seed1001_w2_filters_t1: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_seed1001 --guidance_weight=2.0 --num_candidates=8 --sampling_temperature=1.0 --feasibility.collision=true
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_w2_candidates_seed1001
