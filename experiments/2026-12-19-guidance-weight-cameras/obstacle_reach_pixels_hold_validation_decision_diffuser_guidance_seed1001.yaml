# Does w = 2.0's choice from ObstacleReach's cameras hold over trainings? A second training of the camera
# Decision Diffuser (experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_decision_diffuser_seed1001.json: the default's
# config, obstacle_reach_pixels_hold_decision_diffuser.json, with training seed 1001; same data) at w = 1.2
# and 2.0 on the validation panel's 50 seeds and three rows, as
# experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_guidance.yaml did for the first training (132 / 39
# and 141 / 21 successes / colliding episodes of 150). Rule, written before the run: the choice holds if on
# this training too w = 2.0 succeeds in at least 1.2's successes minus 3 and collides in fewer episodes; if
# not, w = 2.0 is one training's gain and the README says so. The test panel is not run for it.
#   lerobot-train --config_path=experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_decision_diffuser_seed1001.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-19-guidance-weight-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_guidance_seed1001.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_seed1001: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_seed1001
  decision_diffuser_seed1001_w2: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_seed1001 --guidance_weight=2.0
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_guidance_seed1001
