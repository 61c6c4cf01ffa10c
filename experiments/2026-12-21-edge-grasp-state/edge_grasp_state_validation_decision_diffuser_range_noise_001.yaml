# How much state noise can a grasp's inverse dynamics train with? On EdgeGrasp, state-based, the head trained with
# noise at 0.03 of each state dimension's range (0.94-0.98 cm on the hand's x and y) closed its fingers beside the
# cube (51 successes of 100 validation episodes against 86 for the head on the data's states;
# experiments/2026-12-21-edge-grasp-state/edge_grasp_state_validation_decision_diffuser_defaults.yaml). Here the head at a third of that, 0.01 of each range
# (about 3 mm on the hand's x and y, 0.4 mm on the finger opening;
# experiments/2026-12-21-edge-grasp-state/edge_grasp_state_decision_diffuser_hold_range_noise_001_4000.json, otherwise the same config and
# seed), beside the data's-states head, both at w = 3.0 (the state-only default), 50 validation seeds, clean and
# under 1 cm of observation noise. Rule, written before the run: the grasp affords 0.01 of each range if over both
# rows the noisy head succeeds in at least as many of the 100 episodes as the data's-states head and collides in no
# more. Either way not a default: that would also need ObstacleReach's two trainings at 0.01.
#   lerobot-train --config_path=experiments/2026-12-21-edge-grasp-state/edge_grasp_state_decision_diffuser_hold_range_noise_001_4000.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-edge-grasp-state/edge_grasp_state_validation_decision_diffuser_range_noise_001.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: state
policies:
  dd_range_noise_001_w3: outputs/train/edge_grasp_state_decision_diffuser_hold_range_noise_001_4000 --state_filter_gain=0.5 --guidance_weight=3.0
  dd_data_states_w3: outputs/train/edge_grasp_state_decision_diffuser_hold_data_states_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/edge_grasp_state_validation_decision_diffuser_range_noise_001
