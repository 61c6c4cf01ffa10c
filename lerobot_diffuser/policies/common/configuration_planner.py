"""What both planners can set: a `DiffusionConfig` (LeRobot's visual encoder, U-Net and scheduler
fields, documented there) plus the fields that trajectory planning adds. The two inherited fields
no planner reads, `compile_model` and `compile_mode` (torch.compile's), are refused when set.

Not registered as a policy type itself; `DiffuserConfig` and `DecisionDiffuserConfig` are.
"""

from dataclasses import dataclass, field
from typing import ClassVar

from lerobot.configs import FeatureType, NormalizationMode, PolicyFeature
from lerobot.policies.diffusion.configuration_diffusion import DiffusionConfig
from lerobot.utils.constants import ACTION, OBS_ENV_STATE, OBS_PREFIX, OBS_STATE

from lerobot_diffuser.feasibility.config import FeasibilityConfig
from lerobot_diffuser.config_checks import check_finite
from lerobot_diffuser.returns import ACTION_VALIDITY_FEATURE, RETURN_CONDITION_KEYS

RETURN_LABEL_COMMAND = "lerobot-diffuser-label-returns"


# Fields that earlier releases had (their experiments were not adopted), with the value they
# defaulted to: a checkpoint saved before their removal still loads where it holds that value;
# any other value is refused in one line (the behaviour it asked for no longer exists).
REMOVED_FIELDS: dict[str, object] = {
    "open_loop_actions": False,
    "inverse_dynamics_lookahead": 1,
    "inverse_dynamics_next_state_noise": 0.0,
    "inverse_dynamics_state_noise_units": "state",
    "inverse_dynamics_state_noise_fraction": 1.0,
    "state_filter_velocity_gain": None,
    "state_filter_environment_gain": None,
}
LAST_COMMIT_WITH_REMOVED_FIELDS = "45f34ed"


@dataclass
class PlannerConfig(DiffusionConfig):
    """Fields shared by `diffuser` and `decision_diffuser` (documented in each subclass)."""

    removed_fields: ClassVar[dict[str, object]] = REMOVED_FIELDS
    removed_fields_commit: ClassVar[str] = LAST_COMMIT_WITH_REMOVED_FIELDS

    # Frames of camera / state history encoded for conditioning, the current one last.
    n_obs_steps: int = 2
    # Planned steps H, step 0 = now; a multiple of 2**len(down_dims). Raise it to plan farther ahead.
    horizon: int = 16
    # Planned actions executed before replanning, at most horizon; fewer = replan more often, more planning time.
    n_action_steps: int = 8
    # Episode-end frames never used as a window start (0: windows past the end are padded).
    drop_n_last_frames: int = 0

    # Normalisation per feature type; ENV is MIN_MAX (Diffusion Policy leaves it raw) since the planners denoise it.
    normalization_mapping: dict[str, NormalizationMode] = field(
        default_factory=lambda: {
            "VISUAL": NormalizationMode.MEAN_STD,
            "STATE": NormalizationMode.MIN_MAX,
            "ENV": NormalizationMode.MIN_MAX,
            "ACTION": NormalizationMode.MIN_MAX,
        }
    )

    # torchvision weights of the ResNet encoder, e.g. ResNet18_Weights.IMAGENET1K_V1 (with use_group_norm=false); None = from scratch.
    pretrained_backbone_weights: str | None = None
    # GroupNorm instead of BatchNorm in the encoder (needs pretrained_backbone_weights=None).
    use_group_norm: bool = True
    # (H, W) random crop in training, center crop at inference; None = no crop.
    crop_shape: tuple[int, int] | None = None
    # One encoder backbone per camera; false = cameras of the same size share one.
    use_separate_rgb_encoder_per_camera: bool = False
    # Channels per stage of the temporal U-Net (the papers' is nearer (128, 256, 512)).
    down_dims: tuple[int, ...] = (64, 128, 256)
    # Width of the diffusion-timestep embedding.
    diffusion_step_embed_dim: int = 64

    # "DDIM" (fast; deterministic with ddim_eta=0) or "DDPM".
    noise_scheduler_type: str = "DDIM"
    # Forward-process (noising) steps in training.
    num_train_timesteps: int = 100
    # Reverse (denoising) steps per plan, fewer = faster; None = num_train_timesteps.
    num_inference_steps: int | None = 10
    # DDIM stochasticity: 0 = deterministic, 1 = DDPM-like.
    ddim_eta: float = 0.0
    # Scale of the initial and injected noise; below 1 samples closer to the modes.
    sampling_temperature: float = 1.0
    # Continue the previous plan, re-noised to warm_start_timestep; None = wherever the schedule allows it.
    warm_start: bool | None = False
    # Timestep a warm start re-noises to; only the reverse steps at or below it run (lower = faster).
    warm_start_timestep: int = 39
    # On the CPU, plan through frozen TorchScript graphs (faster, the same outputs).
    frozen_inference: bool = True
    # Plans drawn per planning step in one batch, ranked by a value head, checked by the filters.
    num_candidates: int | None = 1
    # Explicit checks on the candidates (--policy.feasibility.*); all off by default.
    feasibility: FeasibilityConfig = field(default_factory=FeasibilityConfig)
    # Filled from the dataset: the labels used as conditions; leave unset.
    condition_features: dict[str, PolicyFeature] | None = None

    # State dims whose range in the data is below this (their units) keep their training value.
    constant_state_floor: float = 1e-6
    # Clamp observed states to the training range widened by this fraction of it; None = no clamp.
    state_clamp_margin: float | None = 0.5
    # Plan from gain x observed + (1 - gain) x the last plan's forecast, in (0, 1]; None = as observed.
    state_filter_gain: float | None = None

    # Returns-to-go label (from lerobot-diffuser-label-returns) that trains the value head.
    value_key: str = "observation.return_to_go"
    # Channels of the value head (stages of value_hidden_dim / 2 and value_hidden_dim).
    value_hidden_dim: int = 128

    # No loss on the copies LeRobot pads past an episode's end (they teach plans to stop short).
    do_mask_loss_for_padding: bool = True
    # Column 1.0 where a frame's action was recorded (no action loss elsewhere); None = observation.has_action if any.
    action_validity_key: str | None = None

    # Decay per optimiser step of the weight average that plans (papers: 0.995); 0 or None = off.
    ema_decay: float | None = 0.995
    # Steps during which the average copies the weights (Janner et al.'s step_start_ema).
    ema_start_step: int = 2000
    # Timesteps the reverse steps visit: "trailing" (from pure noise), "leading" or "linspace".
    timestep_spacing: str = "trailing"

    def __post_init__(self):
        check_finite(self, "--policy.")
        downsampling = 2 ** len(self.down_dims)
        if self.horizon % downsampling != 0:
            raise ValueError(
                f"`horizon` ({self.horizon}) must be a multiple of 2**len(down_dims) = {downsampling} "
                f"(the U-Net halves the time axis {len(self.down_dims)} times for down_dims={tuple(self.down_dims)}). "
                f"Use e.g. --policy.horizon={max(downsampling, self.horizon // downsampling * downsampling)} "
                "or fewer --policy.down_dims."
            )
        if self.resize_shape is not None and self.crop_shape is not None:
            # LeRobot's DiffusionConfig replaces crop_shape by the one crop_ratio gives once resize_shape is set
            derived = None if self.crop_ratio >= 1.0 else tuple(int(d * self.crop_ratio) for d in self.resize_shape)
            if tuple(self.crop_shape) != derived:
                raise ValueError(
                    f"--policy.crop_shape={list(self.crop_shape)} is not used with --policy.resize_shape="
                    f"{list(self.resize_shape)}: the crop is resize_shape times --policy.crop_ratio ({self.crop_ratio}, "
                    f"{'no crop' if derived is None else list(derived)}). Pass --policy.crop_ratio instead, e.g. "
                    f"{self.crop_shape[0] / self.resize_shape[0]:g}."
                )
        super().__post_init__()
        if self.action_validity_key is not None and not self.action_validity_key.startswith(OBS_PREFIX):
            raise ValueError(
                f"--policy.action_validity_key={self.action_validity_key} must name an `{OBS_PREFIX}*` column "
                f"(LeRobot's processor passes only those to the policy), e.g. {ACTION_VALIDITY_FEATURE}."
            )
        if self.compile_model:
            # Inherited from DiffusionConfig, where it torch.compiles the U-Net; accepting it here and
            # training uncompiled would be a run that succeeds on something else than was asked.
            raise ValueError(
                f"--policy.compile_model=true is not supported by {self.type}: it does not torch.compile its "
                "networks (on the CPU it plans through frozen TorchScript graphs, --policy.frozen_inference). "
                "Pass --policy.compile_model=false (the default)."
            )
        if self.compile_mode != DiffusionConfig.compile_mode:
            # Also inherited, and read only by that torch.compile call: every other inherited field is used.
            raise ValueError(
                f"--policy.compile_mode={self.compile_mode} is not used by {self.type}: it is torch.compile's mode, and "
                f"{self.type} does not torch.compile its networks. Leave it at {DiffusionConfig.compile_mode} (the default)."
            )
        if self.n_action_steps is not None and self.n_action_steps > self.horizon:
            raise ValueError(
                f"`n_action_steps` ({self.n_action_steps}) must be <= `horizon` ({self.horizon}): the planner "
                f"can only execute actions it planned. Lower --policy.n_action_steps or raise --policy.horizon."
            )
        # The value head's two stages have value_hidden_dim / 2 and value_hidden_dim channels, each
        # group-normalised in n_groups groups (networks.ValueHead).
        half = self.value_hidden_dim // 2
        if self.value_hidden_dim < 2 or self.value_hidden_dim % 2 or half % self.n_groups:
            good = 2 * self.n_groups * max(1, round(self.value_hidden_dim / (2 * self.n_groups)))
            raise ValueError(
                f"`value_hidden_dim` ({self.value_hidden_dim}) must be even with value_hidden_dim / 2 a multiple of "
                f"n_groups ({self.n_groups}): the value head's stages of {half} and {self.value_hidden_dim} channels "
                f"are group-normalised in {self.n_groups} groups. Use e.g. --policy.value_hidden_dim={good}."
            )
        if (self.n_action_steps is not None and self.n_action_steps < 1) or self.n_obs_steps < 1:
            raise ValueError("`n_action_steps` and `n_obs_steps` must be >= 1.")
        if self.num_candidates is not None and self.num_candidates < 1:
            raise ValueError(f"`num_candidates` must be >= 1, got {self.num_candidates}.")
        if self.sampling_temperature <= 0:
            raise ValueError(f"`sampling_temperature` must be > 0, got {self.sampling_temperature}.")
        if self.ema_decay is not None and not 0.0 <= self.ema_decay < 1.0:
            raise ValueError(
                f"`ema_decay` must be in [0, 1) (0 or null = no weight average), got {self.ema_decay}. "
                "The papers use --policy.ema_decay=0.995."
            )
        if self.constant_state_floor < 0:
            raise ValueError(f"`constant_state_floor` must be >= 0 (0 = only dims with max == min), got {self.constant_state_floor}.")
        if self.state_clamp_margin is not None and self.state_clamp_margin < 0:
            raise ValueError(
                f"`state_clamp_margin` must be >= 0 (a fraction of the training range) or null for no clamp, got "
                f"{self.state_clamp_margin}."
            )
        if self.state_filter_gain is not None and not 0.0 < self.state_filter_gain <= 1.0:
            raise ValueError(
                f"`state_filter_gain` must be in (0, 1] (1 = the observation alone) or null, got {self.state_filter_gain}."
            )
        if self.ema_start_step < 0:
            raise ValueError(f"`ema_start_step` must be >= 0, got {self.ema_start_step}.")
        if self.timestep_spacing not in ("trailing", "leading", "linspace"):
            raise ValueError(
                f"`timestep_spacing` must be 'trailing', 'leading' or 'linspace' (diffusers' names), got "
                f"{self.timestep_spacing!r}. 'trailing' (the default) starts sampling from pure noise."
            )
        if self.warm_start:
            problem = self._warm_start_problem()
            if problem:
                raise ValueError(problem)

    @property
    def warm_start_enabled(self) -> bool:
        """`warm_start`, with None resolved: on wherever this schedule can warm-start."""
        return self.warm_start if self.warm_start is not None else self._warm_start_problem() is None

    def _warm_start_problem(self) -> str | None:
        """Why this schedule cannot warm-start, or None. A warm start must re-noise below the
        schedule's first step (at or above it is a cold start) and at or above its last (below it
        no step would denoise)."""
        from lerobot_diffuser.policies.common.sampler import reverse_timesteps

        # Cached by the fields that decide the schedule: the policy asks before every replan.
        steps = reverse_timesteps(
            self.noise_scheduler_type, self.num_train_timesteps, self.num_inference_steps or self.num_train_timesteps,
            self.timestep_spacing,
        )
        if len(steps) < 2:
            return (
                f"--policy.warm_start=true runs fewer reverse steps than a cold plan, which has {len(steps)} "
                "(--policy.num_inference_steps); raise it to at least 2 or pass --policy.warm_start=false."
            )
        if not steps[-1] <= self.warm_start_timestep < steps[0]:
            return (
                f"--policy.warm_start_timestep={self.warm_start_timestep} must be in [{steps[-1]}, {steps[0]}), "
                f"inside this schedule's reverse steps {steps}: at or above {steps[0]} is a cold start, below "
                f"{steps[-1]} leaves no step to denoise. Pass e.g. --policy.warm_start_timestep={steps[len(steps) // 2]}."
            )
        return None

    def validate_features(self) -> None:
        # Return labels (returns-to-go, episode return) are conditions wherever a dataset has them,
        # used or not: an unused one left in input_features would be asked of the environment.
        for key in RETURN_CONDITION_KEYS:
            self.take_condition_feature(key)
        # Which frames' actions were recorded: a label like those, never an observation.
        if not self.take_condition_feature(self.action_validity_column) and self.action_validity_key:
            raise ValueError(
                f"--policy.action_validity_key={self.action_validity_key}: the dataset has no such column (its "
                f"features: {sorted(self.input_features)}). Mark the episodes recorded without actions with "
                f"`{RETURN_LABEL_COMMAND} --action_free_episodes=[...]` (it writes {ACTION_VALIDITY_FEATURE}), "
                "or leave --policy.action_validity_key out if every frame's action was recorded."
            )
        # Diffusion Policy requires a camera or an environment state; planners also run state-only
        # (the papers' own setting), so only `observation.state` and `action` are required here.
        if self.robot_state_feature is None:
            raise ValueError(
                f"The {self.type} policy plans future robot states, so the dataset must have a "
                f"`{OBS_STATE}` feature; found input features {sorted(self.input_features)}. "
                "Rename your proprioception key to `observation.state` (lerobot-train --rename_map=...)."
            )
        if self.action_feature is None:
            raise ValueError(f"The {self.type} policy needs an `action` output feature; none was found.")
        self._validate_feasibility_dims()
        for key, image_ft in self.image_features.items():
            if self.crop_shape is not None and self.resize_shape is None and (
                self.crop_shape[0] > image_ft.shape[1] or self.crop_shape[1] > image_ft.shape[2]
            ):
                raise ValueError(
                    f"`crop_shape` {tuple(self.crop_shape)} does not fit in camera `{key}` of shape "
                    f"{tuple(image_ft.shape)} (C, H, W). Set --policy.crop_shape=null or a smaller crop."
                )

    def _validate_feasibility_dims(self) -> None:
        """Filters index the planned state and the action: reject indices they do not have."""
        fz, state_dim, action_dim = self.feasibility, self.state_dim, self.action_feature.shape[0]
        layout = ", ".join(f"{key} {ft.shape[0]}" for key, ft in self.planned_state_features.items())
        state_dims = [
            ("rate_state_dims", fz.rate_state_dims, fz.max_state_velocity is not None or fz.max_state_acceleration is not None),
            ("workspace_dims", fz.workspace_dims, fz.workspace_low is not None),
            ("collision_position_dims", fz.collision_position_dims, fz.collision),
        ]
        for name, dims, used in state_dims:
            if used and any(d < 0 or d >= state_dim for d in dims):
                raise ValueError(
                    f"--policy.feasibility.{name}={list(dims)} indexes the planned state, which has {state_dim} dims "
                    f"({layout}); pass indices below {state_dim}, e.g. --policy.feasibility.{name}="
                    f"[{','.join(map(str, range(min(3, state_dim))))}]."
                )
        if fz.workspace_low is not None and not len(fz.workspace_low) == len(fz.workspace_high) == len(fz.workspace_dims):
            raise ValueError(
                f"--policy.feasibility.workspace_low/high need one bound per workspace_dims entry ({list(fz.workspace_dims)})."
            )
        for name in ("action_low", "action_high", "hold_action"):
            value = getattr(fz, name)
            if value is not None and len(value) != action_dim:
                raise ValueError(f"--policy.feasibility.{name} has {len(value)} values; the action has {action_dim}.")

    def take_condition_feature(self, key: str) -> bool:
        """Move a label feature (e.g. returns-to-go) out of `input_features` into `condition_features`.

        Such a label lives under `observation.*` only because LeRobot's processor keeps those keys;
        it is a condition, not an observation: it must not be normalised as a state, and at inference
        its value comes from the config, not from the environment. Returns whether it is available.
        """
        if self.input_features and key in self.input_features:
            self.condition_features = {**(self.condition_features or {}), key: self.input_features.pop(key)}
        return bool(self.condition_features) and key in self.condition_features

    @property
    def action_validity_column(self) -> str:
        """The column read for which frames' actions were recorded: `action_validity_key` or the labeller's."""
        return self.action_validity_key or ACTION_VALIDITY_FEATURE

    @property
    def action_validity_feature(self) -> str | None:
        """That column, where the dataset has it."""
        key = self.action_validity_column
        return key if self.condition_features and key in self.condition_features else None

    def check_value_feature(self, required: bool) -> bool:
        """Whether the dataset has `value_key` (taken as a condition); a value head `required`
        (`--policy.train_value=true`) without it is refused with the fix."""
        has_value = self.take_condition_feature(self.value_key)
        if required and not has_value:
            raise ValueError(
                f"--policy.train_value=true needs the returns-to-go feature `{self.value_key}`, which the "
                f"dataset lacks. Label it first with `{RETURN_LABEL_COMMAND}`, or pass "
                "--policy.train_value=false."
            )
        return has_value

    @property
    def planned_state_features(self) -> dict:
        """The state features a trajectory carries at every step: robot state, then environment state."""
        features = {OBS_STATE: self.robot_state_feature}
        if self.env_state_feature is not None:
            key = next(k for k, ft in self.input_features.items() if ft.type is FeatureType.ENV)
            features[key] = self.env_state_feature
        return features

    @property
    def state_dim(self) -> int:
        return sum(ft.shape[0] for ft in self.planned_state_features.values())

    @property
    def observation_delta_indices(self) -> list:
        # History for conditioning, then the planned window. LeRobot gives every `observation.*` key
        # these indices; `delta_indices_for` narrows them per feature.
        return list(range(1 - self.n_obs_steps, self.horizon))

    def delta_indices_for(self, key: str, feature: dict) -> list | None:
        """The frames of dataset feature `key` a training sample needs (None: the current frame only).

        `lerobot-train` asks this through `policies.common.delta_timestamps` for every key LeRobot
        would window: the planned states get the whole window, cameras their history (the encoder
        reads no future frame), and every other observation (return labels, a goal) its current
        frame, which is all the losses read of it.
        """
        if key in (ACTION, self.action_validity_column):  # whether each action was recorded
            return self.action_delta_indices
        if not key.startswith(OBS_PREFIX):
            return None
        if feature.get("dtype") in ("image", "video"):
            return list(range(1 - self.n_obs_steps, 1))
        if key in (OBS_STATE, OBS_ENV_STATE):
            return self.observation_delta_indices
        return None

    @property
    def action_delta_indices(self) -> list:
        return list(range(0, self.horizon))

    @property
    def reward_delta_indices(self) -> None:
        return None
