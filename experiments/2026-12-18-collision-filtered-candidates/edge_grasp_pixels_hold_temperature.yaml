# The temperature half of experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_candidates.yaml's option, on the test panel: the
# checkpoint of configs/train/edge_grasp_pixels_hold_decision_diffuser.json planning one candidate at
# sampling temperature 1.0 (the default is 0.5), no filter, no scene model. On the validation panel
# (experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_validation_decision_diffuser_temperature.yaml) it had half of the
# candidates-and-filter option's effect on collisions at the default's plan time. Same panel,
# perturbations and episode limit as edge_grasp_pixels_hold.yaml.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_temperature.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  decision_diffuser_t1: outputs/train/edge_grasp_pixels_hold_decision_diffuser --sampling_temperature=1.0
seeds: test
max_steps: 150
perturbations:
  - none
  - distractor
  - obs_noise=0.01
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_temperature
