# Composed conditions from ObstacleReach's cameras (issue 19, part 5): Decision Diffuser trained on the
# camera data with two conditions, the episode's return and observation.episode_no_contact, each with
# its own embedding and independent dropout
# (experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_decision_diffuser_conditions.json: the camera default's config
# with --policy.conditions, training seed 1000, same data), sampled as
# eps_u + w_return (eps_return - eps_u) + w_no_contact (eps_no_contact - eps_u) on the validation panel's
# 50 seeds and three rows: the return alone (2.0, 0; the weight chosen for these pixels), both at 2.0,
# and "no contact" at twice the return's default weight (1.2, 2.4; the best state-based row).
# Compare with the single return condition at w = 2.0 on the same seeds: 141 / 21 (training seed 1000)
# and 130 / 20 (seed 1001) successes / colliding episodes of 150.
# Rule, written before the run: of the two composed rows, take the one with fewer colliding episodes
# among those with at least 133 successes of 150 (the single condition's mean 135.5 minus 3); it goes
# to the test panel (experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_conditions.yaml, once, choosing nothing) if it collides
# in at most 15 of 150 episodes (a quarter fewer than the single condition's best, 20). Otherwise the
# composition from the cameras is reported as not a gain and the test panel is not run for it. On test,
# issue 19's rule on the clean row: at least 47 of 50 successes and no colliding episode (Diffuser's).
#   lerobot-train --config_path=experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_decision_diffuser_conditions.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  dd_conditions_return_only: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[2.0,0.0]
  dd_conditions_composed: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[2.0,2.0]
  dd_conditions_no_contact_x2: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions --condition_weights=[1.2,2.4]
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions
