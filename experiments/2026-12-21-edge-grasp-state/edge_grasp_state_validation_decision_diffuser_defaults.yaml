# Do the state-only defaults chosen on ObstacleReach carry to a second task? Decision Diffuser's state-only
# defaults (w = 3.0, head trained with noise at 0.03 of each state dimension's range) were chosen on ObstacleReach's
# validation panel alone. Here EdgeGrasp, state-based (the robot's state and the cube's pose from the simulator):
# 200 scripted demonstrations held for 4 frames after success, labelled as ObstacleReach's (configs/README.md), and
# Decision Diffuser trained twice on them at ObstacleReach's state recipe (4000 steps, batch 64, widths 64/128/256,
# horizon 16, seed 1000): at this release's defaults
# (experiments/2026-12-21-edge-grasp-state/edge_grasp_state_decision_diffuser_hold_4000.json: the noise left unset, chosen when the policy
# is made) and with the head trained on the data's states
# (configs/train/edge_grasp_state_decision_diffuser_hold_data_states_4000.json), the latter sampled at the
# earlier w = 1.2 (the defaults before this release) and at w = 3.0. 50 validation seeds, clean and under 1 cm of
# observation noise. Rule, written before the run: the defaults carry to EdgeGrasp if over both rows they
# succeed in at least as many of the 100 episodes as the earlier defaults and collide in no more; otherwise the
# README says they are ObstacleReach's choice, with this task's numbers. One training each (ObstacleReach's
# choices used two).
# After the validation run: the head's noise missed this rule (51 successes of 100 against 86) and was withdrawn
# as a default, so the first training config now pins the 0.03 of each range it trained with; `dd_defaults` names
# the defaults as they stood when it ran (docs/RESULTS.md, "Do the state-only choices carry to a second task?").
#   lerobot-train --config_path=experiments/2026-12-21-edge-grasp-state/edge_grasp_state_decision_diffuser_hold_4000.json
#   lerobot-train --config_path=configs/train/edge_grasp_state_decision_diffuser_hold_data_states_4000.json
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-edge-grasp-state/edge_grasp_state_validation_decision_diffuser_defaults.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: state
policies:
  dd_defaults: outputs/train/edge_grasp_state_decision_diffuser_hold_4000 --state_filter_gain=0.5
  dd_data_states_w12: outputs/train/edge_grasp_state_decision_diffuser_hold_data_states_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  dd_data_states_w3: outputs/train/edge_grasp_state_decision_diffuser_hold_data_states_4000 --state_filter_gain=0.5 --guidance_weight=3.0
seeds: validation
max_steps: 150
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/edge_grasp_state_validation_decision_diffuser_defaults
