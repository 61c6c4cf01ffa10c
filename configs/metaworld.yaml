# Meta-World from pixels, any task: LeRobot's Diffusion Policy, Diffuser and Decision Diffuser at this release's
# defaults with the camera recipe of our robosuite tables (same steps, batch, image size, crop and encoder for the
# three), 50 expert demonstrations recorded in LeRobot's MetaworldEnv, and lerobot-eval on the 50-episode test panel
# (seeds 1000-1049) as it is and with camera noise. The task is given on the command line:
#   lerobot-diffuser-metaworld --config_path=configs/metaworld.yaml --task=reach-v3
#   lerobot-diffuser-metaworld --config_path=configs/metaworld.yaml --task=drawer-open-v3
#   lerobot-diffuser-metaworld --config_path=configs/metaworld.yaml --task=pick-place-v3
# Each run writes outputs/metaworld/<task>/results.{json,md}. These are the command's defaults, spelled out.
# pixel_noise: 52 levels at 480x480 is a std of about 8 levels after the policies' resize to 96x96
# (experiments/2026-12-24-metaworld-noise-row); reach-v3's published perturbation row ran at --pixel_noise=8
# (1.1 levels after the resize), chosen before this was measured.
demonstrations: 50
action_noise: 0.1
collect_seed: 100000
collect_max_steps: 500
reward: sparse_success
discount: 0.99
train_args: [--steps=2000, --batch_size=32, --save_freq=2000, --log_freq=100, --seed=1000, --wandb.enable=false,
  --policy.push_to_hub=false, --policy.horizon=16, --policy.n_action_steps=8, --policy.n_obs_steps=1,
  "--policy.down_dims=[64,128,256]", "--policy.resize_shape=[96,96]", --policy.crop_ratio=0.875,
  --policy.use_group_norm=true, --policy.pretrained_backbone_weights=null]
policies:
  diffusion: [--policy.type=diffusion, --policy.drop_n_last_frames=7, --policy.noise_scheduler_type=DDIM,
    --policy.num_inference_steps=10, --policy.diffusion_step_embed_dim=64]
  diffuser: [--policy.type=diffuser, --policy.ema_start_step=1000]
  decision_diffuser: [--policy.type=decision_diffuser, --policy.ema_start_step=1000]
eval_episodes: 50
eval_seed: 1000
eval_batch_size: 0
episode_length: 500
pixel_noise: 52.0
