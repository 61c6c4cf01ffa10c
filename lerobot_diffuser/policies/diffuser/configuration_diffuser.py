from dataclasses import dataclass

from lerobot.configs import PreTrainedConfig

from lerobot_diffuser.policies.common.configuration_planner import PlannerConfig


# Candidates drawn and ranked by the value head when one is trained (num_candidates unset).
RANKED_CANDIDATES = 16


@PreTrainedConfig.register_subclass("diffuser")
@dataclass
class DiffuserConfig(PlannerConfig):
    """Diffuser (Janner et al. 2022, "Planning with Diffusion for Flexible Behavior Synthesis").

    Denoises a trajectory of `horizon` steps, each [action, robot state, environment state];
    conditions by inpainting the current state at step 0 (and a goal at the last step with
    `goal_feature`) and, through the U-Net's global conditioning, on the embedding of the last
    `n_obs_steps` observations. Executes the first `n_action_steps` planned actions, then replans.
    Inherits LeRobot's `DiffusionConfig`; the fields it sets or adds, by topic (each field's text:
    `--help`):

    - planning window: n_obs_steps, horizon, n_action_steps, drop_n_last_frames;
    - encoder (LeRobot's DiffusionRgbEncoder): pretrained_backbone_weights, use_group_norm, crop_shape,
      use_separate_rgb_encoder_per_camera;
    - temporal U-Net (LeRobot's DiffusionConditionalUnet1d): down_dims, diffusion_step_embed_dim;
    - diffusion: prediction_type, noise_scheduler_type, num_train_timesteps, num_inference_steps,
      ddim_eta, timestep_spacing, sampling_temperature, warm_start, warm_start_timestep,
      action_weight, do_mask_loss_for_padding, ema_decay, ema_start_step, frozen_inference;
    - observed states: constant_state_floor, state_clamp_margin, state_filter_gain;
    - goal: goal_feature, goal_state_dims;
    - value guidance and ranking (Janner et al. sec. 3.2): value_key, train_value, value_hidden_dim,
      guide_scale, n_guide_steps, t_stopgrad, scale_grad_by_std, value_normalisation, num_candidates;
    - feasibility: explicit checks on the candidates (`--policy.feasibility.*`), off by default.
    """

    # "sample" (the U-Net predicts the clean trajectory, as the paper) or "epsilon" (the noise).
    prediction_type: str = "sample"
    # Clip predicted clean trajectories to the normalised range [-1, 1].
    clip_sample: bool = True
    # Loss weight of the first planned action, the one that runs (paper: 10).
    action_weight: float = 10.0

    # Plans drawn per planning step in one batch, ranked by the value head; None = 16 with a value head, else 1.
    num_candidates: int | None = None
    # Replan from the previous plan, re-noised to warm_start_timestep; None = wherever the schedule allows it.
    warm_start: bool | None = None

    # Observation key holding a goal for the last planned state (e.g. a target position); None = no goal.
    goal_feature: str | None = None
    # Indices into the planned state [observation.state, environment_state] that the goal fixes; None = the first len(goal).
    goal_state_dims: list[int] | None = None

    # Train the value head: None = iff the dataset has value_key, true = require it, false = never.
    train_value: bool | None = None
    # Value-gradient step size per unit of raw return, as the paper's (0.1 there); 0 = unguided.
    guide_scale: float = 0.0
    # Value-gradient steps per reverse step (paper: 2).
    n_guide_steps: int = 2
    # No guidance on the last t_stopgrad sampling steps (paper: 2).
    t_stopgrad: int = 2
    # Multiply the value gradient by the variance of the reverse step taken (paper: true).
    scale_grad_by_std: bool = True
    # Recorded from the dataset's meta/returns.json in training: the raw return scale that converts guide_scale.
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
