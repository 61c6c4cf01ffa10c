from dataclasses import dataclass

from lerobot.configs import PreTrainedConfig

from lerobot_diffuser.policies.common.configuration_planner import PlannerConfig


# Candidates drawn and ranked by the value head when one is trained (chosen on the validation panel: docs/RESULTS.md).
RANKED_CANDIDATES = 16


@PreTrainedConfig.register_subclass("diffuser")
@dataclass
class DiffuserConfig(PlannerConfig):
    """Diffuser (Janner et al. 2022, "Planning with Diffusion for Flexible Behavior Synthesis").

    Denoises a whole trajectory of `horizon` steps whose every step is [action, robot state,
    environment state]; conditions by inpainting the current state at step 0 (and a goal at the
    last step when `goal_feature` is set) and, through the U-Net's global conditioning, on the
    camera embedding of the last `n_obs_steps` frames. Executes the first `n_action_steps` planned
    actions, then replans. Inherits every field of LeRobot's `DiffusionConfig` (vision backbone,
    crop, U-Net and scheduler settings, optimiser); the ones it changes or adds:

    Planning window:
        n_obs_steps: frames of camera/state history encoded for conditioning (default 2).
        horizon: planned steps H, step 0 = now; must be a multiple of 2**len(down_dims) (default 16).
        n_action_steps: planned actions executed before replanning; <= horizon (default 8).
        drop_n_last_frames: episode-end frames never used as a window start (default 0: windows
            that run past the end are padded with the last state and their padded actions masked).

    Encoder (LeRobot's DiffusionRgbEncoder, encoded once per plan):
        pretrained_backbone_weights: torchvision weights name, default None (no Hub access here;
            "ResNet18_Weights.IMAGENET1K_V1" for ImageNet weights, with use_group_norm=false).
        use_group_norm: GroupNorm instead of BatchNorm in the backbone (default True).
        crop_shape: (H, W) random crop in training / center crop at inference, None = no crop.
        use_separate_rgb_encoder_per_camera: one backbone per camera (default False: shared by
            cameras of the same size; cameras of different sizes always get their own).

    Temporal U-Net (LeRobot's DiffusionConditionalUnet1d over the trajectory channels):
        down_dims: channels per U-Net stage (default (64, 128, 256), CPU-practical; the paper's
            U-Net is closer to (128, 256, 512)).
        diffusion_step_embed_dim: timestep embedding width (default 64).

    Diffusion:
        prediction_type: "sample" (predict x0, as the paper) or "epsilon" (default "sample").
        noise_scheduler_type: "DDIM" (default, fast) or "DDPM".
        num_train_timesteps: forward-process steps (default 100).
        num_inference_steps: reverse steps at planning time (default 10).
        ddim_eta: DDIM stochasticity, 0 = deterministic (default 0).
        timestep_spacing: which training timesteps the reverse steps visit (diffusers' names):
            "trailing" (default) = 99, 89, ..., 9 for 10 of 100, so the first step starts from pure
            noise as the paper's DDPM does; "leading" = 90, 80, ..., 0 (diffusers' default).
        sampling_temperature: scales the initial and injected noise (default 1.0).
        warm_start: at a replan, start from the previous chosen plan moved on by the executed steps
            (its last step repeated to fill the horizon), re-noised to warm_start_timestep, and run
            only the schedule's reverse steps from there; each candidate gets its own noise, the
            inpainting and guidance still apply, and the plan record's `warm_started` marks these
            plans. The first plan after reset() is cold. Default None: on wherever the schedule
            leaves reverse steps below warm_start_timestep (the default 10 DDIM steps do), off
            otherwise (e.g. 2 steps). Chosen on the validation panel, where it kept the cold plans'
            outcome at about a third of the planning time (docs/RESULTS.md).
        warm_start_timestep: the training timestep a warm start re-noises to; the reverse steps are
            the schedule's at or below it (default 39: t = 39, 29, 19, 9, i.e. 4 of the default 10
            steps over 100; Ajay et al. warm-start with 20 of 100).
        action_weight: loss weight of the first planned action (paper: 10).
        do_mask_loss_for_padding: zero loss on actions and planned states padded past the episode
            end (default True). LeRobot pads with copies of the last frame, which a demonstration
            records before its final, successful action: learned, they teach plans to stop short.

    Weight average (both papers plan with an exponential moving average of the weights):
        ema_decay: decay per optimiser step (default 0.995, the papers' value; 0 or None = plan with
            the trained weights). The references update their average every 10 steps, so their time
            constant is ~2000 steps; ours, updated at every step, averages the last ~200 (pass 0.9995
            for the references' ~2000). Saved in model.safetensors and continued by --resume.
        ema_start_step: optimiser steps during which the average is a plain copy of the weights
            (default 2000, the references' step_start_ema): runs shorter than this plan with their
            trained weights.

    Goal conditioning:
        goal_feature: an observation key holding a goal for the planned state (e.g. a target
            position); None = no goal. When set, the last planned step's state dims
            `goal_state_dims` are inpainted with it (in training: with the window's own last state).
        goal_state_dims: indices into the planned state [observation.state, environment_state]
            that the goal fixes; None = the first len(goal) dims.
        Reach: training inpaints each window's own last state, so the model only ever saw goals
            that the data reaches in `horizon` steps. A goal farther than that (e.g. a target 60
            steps away with horizon 16) asks for an out-of-distribution plan. To plan toward it,
            either train with a horizon that covers the distance (a longer `horizon`, or a dataset
            recorded at a lower fps so that each step covers more), or give the policy a waypoint
            as its goal feature: the point on the way to the final goal that the data covers in
            about `horizon` steps, recomputed at each replan (receding horizon). On ObstacleReach the
            default runs without a goal: the target is part of the environment state.

    Value guidance and ranking (Janner et al. sec. 3.2):
        value_key: returns-to-go feature (written by lerobot-diffuser-label-returns) that trains the
            value head J(tau_t, t); default "observation.return_to_go".
        train_value: None = train the value head iff the dataset has `value_key`; True requires it.
        value_hidden_dim: channels of the value head, the down half of a temporal U-Net like the
            paper's ValueFunction: two residual stages (value_hidden_dim / 2, value_hidden_dim) that
            each see the diffusion time, the time axis halved after each and flattened (default 128).
            It sees the noisy trajectory and t only, as the paper's.
        guide_scale: value-gradient step size alpha in the paper's units: per unit of *raw*
            discounted return, which the reference's value function regresses (Janner et al.: 0.1
            for locomotion, 1e-4 to 1e-3 on some tasks). Our value head regresses the return-to-go
            min-max normalised to [0, 1], J = (R - raw_min) / (raw_max - raw_min), so grad R =
            span * grad J and each ascent step is x += guide_scale * span * var * grad J, with span =
            raw_max - raw_min from `value_normalisation` (1 when the dataset's labelling is unknown,
            i.e. guide_scale is then in units of the label's own normalisation). Default 0
            (unguided); pass 0.1 for the paper's guidance.
        n_guide_steps: gradient steps per reverse step (paper default 2).
        t_stopgrad: no guidance on the last t_stopgrad *sampling* steps (default 2: the reference's
            t < 2 of its 20 DDPM steps, each of which is one training step).
        scale_grad_by_std: multiply the gradient by the variance of the reverse step actually taken
            (one DDIM step over 10 of 100 training steps: 2.5-6x the one-step posterior variance) (paper: True).
        value_normalisation: the labelled dataset's return scale {raw_min, raw_max, ...}, recorded
            from its `meta/returns.json` at training time (saved in config.json), which converts
            guide_scale as above.
        num_candidates: plans drawn per planning step in one batch; ranked by the value head when
            trained, otherwise candidate 0 runs. Default None: 16 when the value head is trained (the
            reference ranks 64), else 1. Chosen on the validation panel, where ranking cut
            collisions at about 2.5x the planning time (docs/RESULTS.md).

    Feasibility (`--policy.feasibility.*`, see lerobot_diffuser/feasibility/config.py): explicit
        checks (action bounds, rate limits, workspace, collision, latency budget) that decide which
        candidate may run, with a fallback when none may; off by default.
    """

    # What the U-Net predicts: "sample" (the clean trajectory x0, as the paper) or "epsilon" (the noise).
    prediction_type: str = "sample"
    # Clip predicted clean trajectories to the normalised range [-1, 1].
    clip_sample: bool = True
    # Loss weight of the first planned action (the one that runs; paper: 10).
    action_weight: float = 10.0

    # Plans drawn per planning step in one batch, ranked by the value head; None = 16 when the value head is trained, else 1 (default None).
    num_candidates: int | None = None
    # Replan from the previous plan, re-noised to warm_start_timestep; None = wherever the schedule allows it (default None: on at 10 DDIM steps).
    warm_start: bool | None = None

    # Observation key holding a goal for the last planned state (e.g. a target position); None = no goal.
    goal_feature: str | None = None
    # Indices into the planned state [observation.state, environment_state] that the goal fixes; None = the first len(goal).
    goal_state_dims: list[int] | None = None

    # Train the value head: None = iff the dataset has value_key, true = require it, false = never.
    train_value: bool | None = None
    # Value-gradient step size in the paper's units (per unit of raw return; paper 0.1); 0 = unguided (default 0).
    guide_scale: float = 0.0
    # Value-gradient steps per reverse step (paper: 2).
    n_guide_steps: int = 2
    # No guidance on the last t_stopgrad sampling steps (paper: 2).
    t_stopgrad: int = 2
    # Multiply the value gradient by the variance of the reverse step taken (paper: true).
    scale_grad_by_std: bool = True
    # Recorded at training time from the dataset's meta/returns.json: the raw return scale that converts guide_scale (default None).
    value_normalisation: dict | None = None

    def validate_features(self) -> None:
        super().validate_features()
        has_value = self.check_value_feature(required=bool(self.train_value))
        if self.train_value is None:
            self.train_value = has_value
        if self.num_candidates is None:
            self.num_candidates = RANKED_CANDIDATES if self.train_value else 1
        if self.goal_feature is not None:
            if self.goal_feature not in self.input_features:
                raise ValueError(
                    f"--policy.goal_feature={self.goal_feature} is not a feature of the dataset; "
                    f"available: {sorted(self.input_features)}."
                )
            goal_dim = self.input_features[self.goal_feature].shape[0]
            dims = self.goal_state_dims if self.goal_state_dims is not None else list(range(goal_dim))
            if len(dims) != goal_dim or any(d < 0 or d >= self.state_dim for d in dims):
                raise ValueError(
                    f"--policy.goal_state_dims={dims} must list {goal_dim} indices (the size of "
                    f"`{self.goal_feature}`) into the planned state of size {self.state_dim}."
                )
            self.goal_state_dims = dims

    @property
    def value_guide_scale(self) -> float:
        """`guide_scale` in units of our [0, 1] value target: times the raw return span (see the docstring)."""
        scale = self.value_normalisation or {}
        span = scale.get("raw_max", 1.0) - scale.get("raw_min", 0.0)
        return self.guide_scale * (span if span > 0 else 1.0)
