import logging
from dataclasses import dataclass

from lerobot.configs import PreTrainedConfig

from lerobot_diffuser.policies.common.configuration_planner import (
    RETURN_LABEL_COMMAND,
    PlannerConfig,
)

# n_action_steps and guidance_weight when none is given, by whether the dataset has cameras
# (docs/guide-planners.md says where these values come from).
STATE_N_ACTION_STEPS = 2
CAMERA_N_ACTION_STEPS = 8
STATE_GUIDANCE_WEIGHT = 3.0
CAMERA_GUIDANCE_WEIGHT = 1.2


@PreTrainedConfig.register_subclass("decision_diffuser")
@dataclass
class DecisionDiffuserConfig(PlannerConfig):
    """Decision Diffuser (Ajay et al. 2022, "Is Conditional Generative Modeling All You Need for
    Decision Making?").

    Denoises future states only ([robot state, environment state] over `horizon` steps, the current
    state inpainted at step 0), conditioned on a return through classifier-free guidance and on the
    embedding of the last `n_obs_steps` observations. An inverse-dynamics head a_t = f(s_t, s_{t+1},
    embedding), trained jointly, turns the observed state and the plan's next state into each
    executed action; it replans every `n_action_steps` steps. Fields beyond `DiffuserConfig`'s
    planning window, encoder, U-Net and scheduler (each field's text: `--help`):

    - its own sampling defaults: n_action_steps, prediction_type, sampling_temperature, ddim_eta,
      num_inference_steps, state_filter_gain;
    - return conditioning: return_key, target_return, condition_dropout, guidance_weight,
      return_embed_dim; composed: conditions, condition_targets, condition_weights; recorded from
      the labelled dataset: return_spec, return_discount, return_normalisation;
    - inverse dynamics: inverse_dynamics_hidden_dim, inverse_dynamics_weight,
      inverse_dynamics_observation, inverse_dynamics_state_noise, inverse_dynamics_lr;
    - candidates: num_candidates, train_value (a value head that ranks them), feasibility.
    """

    # Steps run before replanning, each action from the observed state (<= horizon - 1); None = 2 without cameras, 8 with.
    n_action_steps: int | None = None
    # "sample" (the U-Net predicts the clean states, as Diffuser's) or "epsilon" (the noise, as the paper; learns more slowly).
    prediction_type: str = "sample"
    # Clip predicted clean states to the normalised range [-1, 1].
    clip_sample: bool = True
    # Scale of the initial and injected noise (paper: 0.5).
    sampling_temperature: float = 0.5
    # Plan and act from gain x observed + (1 - gain) x the last plan's forecast, in (0, 1]; None = as observed.
    state_filter_gain: float | None = 0.5

    # The return label the plan is conditioned on: observation.episode_return or observation.return_to_go (the paper's).
    return_key: str = "observation.episode_return"
    # Return asked for at inference, in return_key's units (1.0 = the best in the training data).
    target_return: float = 1.0
    # Probability of dropping the return condition in training, which teaches the unconditional model for guidance (paper: 0.25).
    condition_dropout: float = 0.25
    # Classifier-free guidance weight w (1.0 = none, one U-Net pass per step); None = 3.0 without cameras, 1.2 with.
    guidance_weight: float | None = None
    # Width of the return embedding.
    return_embed_dim: int = 64
    # Labels conditioned on together, composed at sampling (Ajay et al. sec. 3.3), e.g. [observation.episode_success, observation.episode_no_contact]; None = return_key.
    conditions: list[str] | None = None
    # Value asked of each of `conditions`, in its label's units; None = target_return.
    condition_targets: list[float] | None = None
    # Guidance weight of each of `conditions`; None = guidance_weight.
    condition_weights: list[float] | None = None
    # Recorded from meta/returns.json in training: the reward spec behind return_key.
    return_spec: dict | None = None
    # Recorded from meta/returns.json in training: the discount of the returns-to-go.
    return_discount: float | None = None
    # Recorded from meta/returns.json in training: the raw scale of target_return.
    return_normalisation: dict | None = None

    # Width of the inverse-dynamics MLP (two hidden layers) that turns planned states into actions.
    inverse_dynamics_hidden_dim: int = 256
    # Weight of the inverse-dynamics loss next to the diffusion loss.
    inverse_dynamics_weight: float = 1.0
    # Give the inverse-dynamics head the observation embedding too; false = the pair (s_t, s_t+1) alone, as the paper.
    inverse_dynamics_observation: bool = True
    # Std, in the state's units, of noise on the state the head learns to act from; raise it for noisy sensors.
    inverse_dynamics_state_noise: float = 0.0
    # Learning rate of the inverse-dynamics head, its own parameter group; None = optimizer_lr.
    inverse_dynamics_lr: float | None = 1e-3

    # Train a value head on the planned states (on value_key) to rank the num_candidates plans.
    train_value: bool = False

    # DDIM stochasticity; 1 = DDPM's noise at every step, which sampling_temperature scales.
    ddim_eta: float = 1.0
    # Reverse steps per plan, each on two U-Net rows (guidance); None = num_train_timesteps.
    num_inference_steps: int | None = 5

    def __post_init__(self):
        super().__post_init__()
        if self.n_action_steps is not None and self.n_action_steps > self.horizon - 1:
            raise ValueError(
                f"decision_diffuser derives action t from planned states t and t+1, so `n_action_steps` "
                f"({self.n_action_steps}) must be <= horizon - 1 ({self.horizon - 1}); lower --policy.n_action_steps "
                "or raise --policy.horizon."
            )
        if self.inverse_dynamics_lr is not None and not self.inverse_dynamics_lr > 0:
            raise ValueError(
                f"`inverse_dynamics_lr` must be > 0, got {self.inverse_dynamics_lr}; pass e.g. "
                "--policy.inverse_dynamics_lr=0.001 (the default), or null to train the head at optimizer_lr."
            )
        if self.inverse_dynamics_state_noise < 0:
            raise ValueError(
                f"`inverse_dynamics_state_noise` must be >= 0 (a std), got {self.inverse_dynamics_state_noise}; pass e.g. "
                "--policy.inverse_dynamics_state_noise=0.01, or 0 for none."
            )
        if not 0.0 <= self.condition_dropout < 1.0:
            raise ValueError(f"`condition_dropout` must be in [0, 1), got {self.condition_dropout}.")
        if self.conditions is not None:
            if not self.conditions or len(set(self.conditions)) != len(self.conditions):
                raise ValueError(f"--policy.conditions={self.conditions} must list distinct labels (or be null).")
            for name in ("condition_targets", "condition_weights"):
                value = getattr(self, name)
                if value is not None and len(value) != len(self.conditions):
                    raise ValueError(
                        f"--policy.{name} has {len(value)} values for {len(self.conditions)} --policy.conditions "
                        f"{self.conditions}; give one per condition, or null."
                    )
        elif self.condition_targets is not None or self.condition_weights is not None:
            raise ValueError("--policy.condition_targets / condition_weights need --policy.conditions=[...].")

    @property
    def condition_keys(self) -> list[str]:
        """The labels the plan is conditioned on, in order (`conditions`, or `return_key` alone)."""
        return list(self.conditions) if self.conditions else [self.return_key]

    @property
    def targets(self) -> list[float]:
        return list(self.condition_targets) if self.condition_targets else [self.target_return] * len(self.condition_keys)

    @property
    def weights(self) -> list[float]:
        return list(self.condition_weights) if self.condition_weights else [self.guidance_weight] * len(self.condition_keys)

    def resolve_sampling_defaults(self) -> None:
        """The sampling settings left unset, chosen once the features are known (the checkpoint then
        records the values that ran): `n_action_steps` 2 without cameras, 8 with (capped at
        horizon - 1); `guidance_weight` 3.0 without cameras, 1.2 with."""
        if self.guidance_weight is None:
            self.guidance_weight = CAMERA_GUIDANCE_WEIGHT if self.image_features else STATE_GUIDANCE_WEIGHT
            logging.info(
                "decision_diffuser: guidance_weight=%s (%s; pass --policy.guidance_weight=W to choose)",
                self.guidance_weight, "cameras" if self.image_features else "no camera",
            )
        if self.n_action_steps is None:
            chosen = CAMERA_N_ACTION_STEPS if self.image_features else STATE_N_ACTION_STEPS
            self.n_action_steps = min(chosen, self.horizon - 1)
            logging.info(
                "decision_diffuser: n_action_steps=%d (%s; pass --policy.n_action_steps=K to choose)",
                self.n_action_steps, "cameras" if self.image_features else "no camera",
            )

    def validate_features(self) -> None:
        super().validate_features()
        self.resolve_sampling_defaults()
        if self.train_value:
            self.check_value_feature(required=True)
        if self.num_candidates is None:  # the shared field allows None for Diffuser's value-head default
            self.num_candidates = 1
        if self.conditions:
            missing = [key for key in self.conditions if not self.take_condition_feature(key)]
            if missing:
                raise ValueError(
                    f"--policy.conditions names {missing}, which the dataset lacks (its labels: "
                    f"{sorted(self.condition_features or {})}). `{RETURN_LABEL_COMMAND}` writes "
                    "observation.episode_success (with a success signal) and observation.episode_no_contact (with "
                    "a collision column) next to the returns; label the dataset again, or list labels it has."
                )
        elif not self.take_condition_feature(self.return_key):
            labels = sorted(self.condition_features or {})
            instead = (
                f"or pass --policy.return_key={labels[0]} (a return label the dataset has)"
                if labels
                else "or point --policy.return_key at the return feature your dataset has"
            )
            raise ValueError(
                f"decision_diffuser conditions on `{self.return_key}`, which the dataset lacks (return labels: "
                f"{labels}; input features: {sorted(self.input_features or {})}). Label the dataset first: "
                f"`{RETURN_LABEL_COMMAND} --repo_id=... --root=IN --output_repo_id=... --output_root=OUT "
                f"--reward.type=sparse_success` (it writes observation.episode_return and "
                f"observation.return_to_go), then train on OUT; {instead}."
            )
