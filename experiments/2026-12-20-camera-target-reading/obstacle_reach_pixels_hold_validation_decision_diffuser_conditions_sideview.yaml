# Issue 19 from ObstacleReach's cameras: the last centimetres, from a camera that shows the target's height. The
# encoder probe (experiments/2026-12-20-camera-target-reading/encoder_target_probe.py, docs/RESULTS.md) found that the recipe's cameras,
# agentview + robot0_eye_in_hand, hold the target's sideways position but not its height (R^2 z -0.22 for the
# recipe's encoder trained for the target alone), and that agentview + sideview hold all three axes
# (0.97 / 0.98 / 0.86). Same conditions, weights, steps and seed as
# experiments/2026-12-20-composed-conditions-cameras/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions.yaml's composed row (139 / 7 successes /
# colliding episodes of 150), trained on the same 200 demonstrations (same seeds, expert and --hold_steps=4)
# recorded from agentview + sideview
# (experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_decision_diffuser_conditions_sideview.json).
# Rule, written before the run: the sideview pair goes to the test panel if over the three rows it succeeds in at
# least 136 of 150 (139 minus 3) and collides in at most 10 (7 plus 3); the plan's end on the target (clean row,
# experiments/2026-12-20-camera-target-reading/plan_target_error.py) is reported either way, expected to reach at least 0.5 in x and in z if the
# target's height was what the cameras were missing.
# The data:
#   lerobot-diffuser-collect --env.type=robosuite --env.task=ObstacleReach --episodes=200 \
#       --env.obs_type=pixels_agent_pos --env.privileged_state=false \
#       --env.camera_name=agentview,sideview --hold_steps=4 \
#       --repo_id=local/obstacle_reach_pixels_sideview_hold --root=outputs/data/obstacle_reach_pixels_sideview_hold
#   lerobot-diffuser-label-returns --repo_id=local/obstacle_reach_pixels_sideview_hold \
#       --root=outputs/data/obstacle_reach_pixels_sideview_hold \
#       --output_repo_id=local/obstacle_reach_pixels_sideview_hold_rtg \
#       --output_root=outputs/data/obstacle_reach_pixels_sideview_hold_rtg \
#       --reward.type=composite --reward.success_bonus=1.0 --reward.time_penalty=0.01 \
#       --reward.collision_penalty=0.5 --discount=0.99
#   lerobot-train --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_decision_diffuser_conditions_sideview.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_sideview.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,sideview
policies:
  dd_conditions_sideview_composed: outputs/train/obstacle_reach_pixels_hold_decision_diffuser_conditions_sideview --condition_weights=[2.0,2.0]
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
  - obstacle_shift=0.03
output_dir: outputs/eval/obstacle_reach_pixels_hold_validation_decision_diffuser_conditions_sideview
