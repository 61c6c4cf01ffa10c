# Issue 19 from ObstacleReach's cameras, on the validation panel (seeds 2000000-2000049): the default
# checkpoint of configs/train/obstacle_reach_pixels_hold_decision_diffuser.json (data and training in
# obstacle_reach_pixels_hold.yaml's comments) sampled at classifier-free guidance weight 1.2 (the
# default), 2.0 and 3.0. On the test panel w = 3.0 (experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_guidance.yaml) cut
# collisions in every row and missed issue 19's clean rule by one episode each way; it was never chosen
# on these pixels, and this panel is where a weight for them is chosen. Rule, written before the run:
# over the three rows (150 episodes per weight) the chosen weight is the one with the fewest colliding
# episodes among the weights whose successes are within 3 of the most successful weight's; a tie goes
# to the lower weight. The chosen weight's test rows are the result (w = 3.0's exist; w = 2.0 would get
# its own test config). The library default stays 1.2 whatever this says: one weight for every task,
# and w = 3.0 cost EdgeGrasp's cameras 13 of 100 validation successes.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_guidance.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser: outputs/train/obstacle_reach_pixels_hold_decision_diffuser
  decision_diffuser_w2: outputs/train/obstacle_reach_pixels_hold_decision_diffuser --guidance_weight=2.0
  decision_diffuser_w3: outputs/train/obstacle_reach_pixels_hold_decision_diffuser --guidance_weight=3.0
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_guidance
