# Issue 19 (Decision Diffuser's collisions at most Diffuser's), state-based, validation panel: the
# headline's Decision Diffuser (configs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000.json,
# as in obstacle_reach_4000_hold_headline.yaml) at its defaults, one plan, against 8 candidates at
# sampling temperature 1.0 of which the first that passes the collision filter runs (each candidate's
# end-effector path checked against a private copy of the live scene). From the cameras on EdgeGrasp
# this cut collisions (experiments/2026-12-18-collision-filtered-candidates/edge_grasp_pixels_hold_validation_decision_diffuser_candidates.yaml); at the
# default temperature (0.5) the state-based candidates lie about 0.7 mm apart and a ranking among them
# changed nothing. The third row counts 1 cm of clearance as contact (when no candidate keeps it, the
# least-violating fallback runs the one with the most clearance). Clean and under 1 cm of observation noise.
#   lerobot-diffuser-eval --config_path=experiments/2026-12-18-collision-filtered-candidates/obstacle_reach_validation_decision_diffuser_hold_candidates.yaml --workers=2
env:
  type: robosuite
  task: ObstacleReach
  obs_type: state
policies:
  decision_diffuser: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --guidance_weight=1.2
  decision_diffuser_filters_t1: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --num_candidates=8 --sampling_temperature=1.0 --feasibility.collision=true --guidance_weight=1.2
  decision_diffuser_filters_t1_margin: outputs/train/obstacle_reach_decision_diffuser_hold_id_lr_4000 --state_filter_gain=0.5 --num_candidates=8 --sampling_temperature=1.0 --feasibility.collision=true --feasibility.collision_margin=0.01 --guidance_weight=1.2
seeds: validation
perturbations:
  - none
  - obs_noise=0.01
output_dir: outputs/eval/obstacle_reach_validation_decision_diffuser_hold_candidates
