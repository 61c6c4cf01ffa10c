# Does running the plan's own actions between plans (--open_loop_actions=true, as Diffuser runs its chunk) help the
# state-based Decision Diffuser? Its default computes every action between plans from the filtered state estimate;
# under 1 cm of noise that estimate's error reaches the actions. This runs the state-based checkpoint at this
# release's defaults (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json, state_filter_gain 0.5) with
# open-loop actions at 2 and at 8 actions per plan on the validation panel, clean and under 1 cm of noise; the
# closed-loop rows at 2 are decision_diffuser_chunk_2 of experiments/2026-12-21-actions-per-plan/obstacle_reach_validation_decision_diffuser_chunk_8.yaml
# (deterministic per seed): 49 / 3 clean and 46 / 9 under noise, 95 / 12 successes / colliding episodes of 100.
# Rule, written before the run: a row qualifies if its two perturbations together succeed in at least 95 of 100 and
# collide in fewer than 12 episodes; the qualifying row with the most successes (then the fewest colliding episodes)
# becomes the state-based default (open-loop actions, at its chunk length); if none qualifies the closed loop at 2
# stays.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-21-actions-per-plan/obstacle_reach_validation_decision_diffuser_open_loop.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser_open_loop_chunk_2: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --n_action_steps=2 --open_loop_actions=true --guidance_weight=1.2
  decision_diffuser_open_loop_chunk_8: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --n_action_steps=8 --open_loop_actions=true --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_open_loop
