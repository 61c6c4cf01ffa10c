# A reference for experiments/2026-12-20-camera-target-reading/plan_target_error.py: the state-based Decision Diffuser at this release's defaults
# (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json, the filtered state estimate at gain 0.5, as
# experiments/2026-12-17-state-estimate/obstacle_reach_4000_hold_filtered_history.yaml's test row) reads the target exactly from
# observation.environment_state, so its plans on the approach should follow it along every axis. Expectation,
# written before the run: slopes of at least 0.8 in x, y and z on the clean validation row; if not, the diagnostic's
# reading of the camera rows (x and z hardly followed) is in doubt and is reported so. Clean row only.
#   lerobot-diffuser-collect --env.type=robosuite --env.task=ObstacleReach --env.obs_type=state --episodes=200 \
#       --hold_steps=4 --repo_id=local/obstacle_reach_state_hold --root=outputs/data/obstacle_reach_state_hold
#   (labelled as configs/README.md says), lerobot-train --config_path=configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-20-camera-target-reading/obstacle_reach_validation_decision_diffuser_plan_target_reference.yaml --workers=2
#   python experiments/2026-12-20-camera-target-reading/plan_target_error.py --artifact outputs/eval/obstacle_reach_validation_decision_diffuser_plan_target_reference
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_plan_target_reference
