# LeRobot's Diffusion Policy on the held EdgeGrasp camera demonstrations: the baseline of
# edge_grasp_pixels_hold.yaml (same data, panel, perturbations and episode limit), trained by
# configs/train/edge_grasp_pixels_hold_diffusion.json on the unlabelled copy of the same frames
# (local/edge_grasp_hold; the camera recipe: 2000 steps, batch 32, one image frame, 76x76 random
# crop, U-Net (64, 128, 256), horizon 16, 8 actions a chunk, DDIM 10 steps). Decision Diffuser at its
# defaults runs beside it so that the two plan latencies come from one run (its rows repeat those of
# edge_grasp_pixels_hold.yaml: same checkpoint, seeds and threads).
#   lerobot-train --config_path=configs/train/edge_grasp_pixels_hold_diffusion.json
#   lerobot-diffuser-eval --config_path=configs/eval/edge_grasp_pixels_hold_diffusion.yaml --workers=2
env:
  type: robosuite
  task: EdgeGrasp
  obs_type: pixels_agent_pos
  privileged_state: false
  camera_name: agentview,robot0_eye_in_hand
policies:
  diffusion: outputs/train/edge_grasp_pixels_hold_diffusion
  decision_diffuser: outputs/train/edge_grasp_pixels_hold_decision_diffuser
seeds: test
max_steps: 150
perturbations:
  - none
  - distractor
  - obs_noise=0.01
  - platform_raise=0.03
output_dir: outputs/eval/edge_grasp_pixels_hold_diffusion
