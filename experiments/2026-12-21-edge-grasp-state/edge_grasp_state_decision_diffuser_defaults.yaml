# EdgeGrasp, state-based: Decision Diffuser at this release's defaults beside the defaults before it, on the
# test panel, run once after experiments/2026-12-21-edge-grasp-state/edge_grasp_state_validation_decision_diffuser_defaults.yaml and choosing nothing
# (its header says what was trained).
# After the validation run: the head's noise missed this rule (51 successes of 100 against 86) and was withdrawn
# as a default, so the first training config now pins the 0.03 of each range it trained with; `dd_defaults` names
# the defaults as they stood when it ran (docs/RESULTS.md, "Do the state-only choices carry to a second task?").
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-edge-grasp-state/edge_grasp_state_decision_diffuser_defaults.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: state
policies:
  dd_defaults: outputs/train/edge_grasp_state_decision_diffuser_hold_4000 --state_filter_gain=0.5
  dd_data_states_w12: outputs/train/edge_grasp_state_decision_diffuser_hold_data_states_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  dd_data_states_w3: outputs/train/edge_grasp_state_decision_diffuser_hold_data_states_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: test
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/edge_grasp_state_decision_diffuser_defaults
