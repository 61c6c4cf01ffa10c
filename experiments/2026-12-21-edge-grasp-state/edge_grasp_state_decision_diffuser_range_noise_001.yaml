# The head trained with noise at 0.01 of each state dimension's range beside the data's-states head, both at
# w = 3.0, on EdgeGrasp's state-based test panel, run once after
# experiments/2026-12-21-edge-grasp-state/edge_grasp_state_validation_decision_diffuser_range_noise_001.yaml and choosing nothing. The data's-states row
# repeats that row of experiments/2026-12-21-edge-grasp-state/edge_grasp_state_decision_diffuser_defaults.yaml (48 / 0 clean, 25 / 3 noisy of 50).
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-edge-grasp-state/edge_grasp_state_decision_diffuser_range_noise_001.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: state
policies:
  dd_range_noise_001_w3: outputs/train/edge_grasp_state_decision_diffuser_hold_range_noise_001_4000 --state_filter_gain=0.5 --guidance_weight=3.0
  dd_data_states_w3: outputs/train/edge_grasp_state_decision_diffuser_hold_data_states_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/edge_grasp_state_decision_diffuser_range_noise_001
