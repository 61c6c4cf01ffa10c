import logging
from dataclasses import dataclass

from lerobot.configs import PreTrainedConfig

from lerobot_diffuser.policies.common.configuration_planner import (
    RETURN_LABEL_COMMAND,
    PlannerConfig,
)

# n_action_steps when none is given (see its help): replanning every 2 steps won on the state-based
# validation panel, 8 steps per plan on both camera tasks' validation panels (docs/RESULTS.md).
STATE_N_ACTION_STEPS = 2
CAMERA_N_ACTION_STEPS = 8
# guidance_weight when none is given: 3.0 met its rule on the state-based validation panel over two
# trainings (fewer collisions, as many successes); the camera policies keep 1.2 (docs/RESULTS.md).
STATE_GUIDANCE_WEIGHT = 3.0
CAMERA_GUIDANCE_WEIGHT = 1.2


@PreTrainedConfig.register_subclass("decision_diffuser")
@dataclass
class DecisionDiffuserConfig(PlannerConfig):
    """Decision Diffuser (Ajay et al. 2022, "Is Conditional Generative Modeling All You Need for
    Decision Making?").

    Denoises future *states* only ([robot state, environment state] for `horizon` steps, the current
    state inpainted at step 0), conditioned on a desired return through classifier-free
    guidance and on the camera embedding of the last `n_obs_steps` frames. An inverse-dynamics head
    a_t = f(s_t, s_{t+1}, observation embedding), trained jointly, gives the action that runs at
    each control step j from the *observed* state s_j and the plan's state s_{j+1} (as Ajay et al.
    evaluate); after `n_action_steps` (<= horizon - 1) such steps it replans. Unset, `n_action_steps`
    is chosen when the policy is made: 2 without
    cameras (replanning more often cut its collisions on the state-based validation panel), 8 with
    cameras (there 8 steps per plan let the actions follow the plans and won on ObstacleReach's and
    EdgeGrasp's camera validation panels; docs/RESULTS.md); Diffuser's default is 8 either way.
    Inherits LeRobot's `DiffusionConfig` fields; the planning window, encoder, U-Net and scheduler
    fields and their defaults are as documented in `DiffuserConfig`. The ones specific to it:

    Return conditioning:
        return_key: the dataset's return label that conditions the plan (default
            "observation.episode_return": the return of the frame's whole episode, as written by
            `lerobot-diffuser-label-returns`, normalised there to [0, 1] with 1.0 = the best episode;
            "observation.return_to_go" is the discounted return-to-go, the paper's label). The
            default asks for a condition the data shows from any state of a good episode: under a
            time penalty the return-to-go of a good episode is high only near its end, its episode
            return at every step (the measurements: docs/RESULTS.md). It is a condition, not an
            observation: it is not normalised again and is not read from the environment.
        target_return: the return asked for at inference, in return_key's units (default 1.0).
        condition_dropout: probability of dropping the return condition in training, which teaches
            the unconditional model used by classifier-free guidance (paper: 0.25).
        guidance_weight: classifier-free guidance weight w, out = out_u + w (out_c - out_u) on the U-Net's
            output (noise or clean states). Unset, it is chosen when the policy is made, as
            `n_action_steps` is: 3.0 without cameras (on the state-based validation panel it cut the
            collisions over two trainings and kept the successes), 1.2 with cameras (the weight
            every camera result was measured at); the checkpoint records the value.
        sampling_temperature: scales the initial and injected noise (paper: 0.5).
        ddim_eta / num_inference_steps: DD's own defaults 1.0 and 5 (Diffuser's: 0 and 10). The
            paper's low temperature scales DDPM's noise at every step; with eta = 0 DDIM injects
            none, so a temperature below 1 would scale only the initial noise, which leaves more
            samples between the modes of a multimodal distribution, not fewer; eta = 1 injects
            DDPM's posterior noise at every step, which the temperature scales. The number of steps
            and the temperature were chosen in the closed loop on the validation panel
            (docs/RESULTS.md). Every step runs the U-Net on two rows (guidance), so 5 steps cost
            about Diffusion Policy's 10.
        return_spec / return_discount / return_normalisation: recorded from the labelled dataset's
            `meta/returns.json` at training time, so that a checkpoint says what `target_return` means.

    Diffusion:
        prediction_type: "sample" (default: the U-Net predicts the clean states, as Diffuser's does)
            or "epsilon" (the noise, as Ajay et al.). An epsilon model needs many more training
            steps to learn the low-noise end, which is what a plan's last reverse steps use; at this
            project's budgets its plans were far from the data's futures (docs/RESULTS.md).
        ema_decay / ema_start_step: the weight average that plans, as in `DiffuserConfig` (defaults
            0.995 and 2000, the paper's code).

    Inverse dynamics:
        inverse_dynamics_hidden_dim: width of the 2-hidden-layer MLP (default 256).
        inverse_dynamics_weight: weight of its loss next to the diffusion loss (default 1.0).
        inverse_dynamics_observation: whether the head also reads the observation embedding (default
            True); False is the reference's f(s_t, s_{t+1}), which must follow the plan.
        inverse_dynamics_state_noise: Gaussian noise in the state's own units (metres for robosuite's
            positions) on s_t and on the states of the head's observation embedding, one draw for both
            (default 0), so it acts sensibly from a state estimate that is off by as much.
        inverse_dynamics_lr: the head's own learning rate, a parameter group of its own (default
            1e-3; null = `optimizer_lr`, 1e-4, as the U-Net, which earlier releases used). At 1e-4
            under the cosine schedule the head underfit the demonstrations' actions near the goal
            (0.43 of the action range toward the target where they act with 0.73) and the closed
            loop stopped short of the target (docs/RESULTS.md).

    State estimate:
        state_filter_gain: plan and act from g x observed + (1 - g) x the previous plan's forecast
            of the current state (default 0.5 here, None for Diffuser); each step's estimate also
            replaces its raw reading in the observation history. A head that follows the plan turns
            observation noise into action noise at full gain; on the validation panel under 1 cm of
            noise the estimate took success from 42% to 92%, clean success unchanged
            (docs/RESULTS.md, "The state estimate at every step").

    Candidates:
        num_candidates: plans drawn per planning step in one batch (default 1); the first feasible
            one runs, or with a value head the feasible one it values most.
        train_value: train a value head (Diffuser's `ValueHead`, on the planned states alone) that
            regresses `value_key` (default "observation.return_to_go") from clean data windows and
            ranks the candidates at inference (default False: Ajay et al. rank nothing). It costs one
            value-head pass over the candidates per plan; it does not guide the sampler.
        feasibility: explicit checks that decide which candidate may run (`--policy.feasibility.*`,
            see lerobot_diffuser/feasibility/config.py); off by default.
    """

    # Planned steps executed before replanning, each from the observed state (<= horizon - 1); null = chosen from the features when the policy is made: 2 without cameras (replanning at 10 Hz at 20 Hz control, chosen on the state-based validation panel; the reference replans every step), 8 with cameras (chosen on ObstacleReach's camera validation panel and kept on EdgeGrasp's, docs/RESULTS.md), capped at horizon - 1; the checkpoint records the value (default null).
    n_action_steps: int | None = None
    # What the U-Net predicts: "sample" (the clean states; learns faster, see the docstring) or "epsilon" (the noise, as the paper) (default "sample").
    prediction_type: str = "sample"
    # Clip predicted clean states to the normalised range [-1, 1].
    clip_sample: bool = True
    # Scale of the initial and injected noise (paper: 0.5).
    sampling_temperature: float = 0.5
    # Plan and act from a filtered state: gain x observed + (1 - gain) x the previous plan's forecast of the current state, in (0, 1], the estimate kept in the observation history; None = the observed state as it is; 0.5 chosen on the validation panel, clean and under observation noise (default 0.5).
    state_filter_gain: float | None = 0.5

    # The dataset's return label that conditions the plan (written by lerobot-diffuser-label-returns, in [0, 1]): observation.episode_return or observation.return_to_go; a condition, not an observation (default observation.episode_return).
    return_key: str = "observation.episode_return"
    # Return asked for at inference, in return_key's units (1.0 = the best in the training data).
    target_return: float = 1.0
    # Probability of dropping the return condition in training, which teaches the unconditional model for guidance (paper: 0.25).
    condition_dropout: float = 0.25
    # Classifier-free guidance weight w: eps = eps_u + w (eps_c - eps_u); 1.0 = no guidance, one U-Net pass per step; null = chosen from the features when the policy is made: 3.0 without cameras (chosen on the state-based validation panel over two trainings), 1.2 with cameras (docs/RESULTS.md); the checkpoint records the value (default null).
    guidance_weight: float | None = None
    # Width of the return embedding.
    return_embed_dim: int = 64
    # Labels the plan is conditioned on together, each with its own embedding and independent dropout, composed at sampling as eps_u + sum_i w_i (eps_i - eps_u) (Ajay et al. sec. 3.3), e.g. [observation.episode_success, observation.episode_no_contact]; None = return_key alone (default None).
    conditions: list[str] | None = None
    # Value asked of each of `conditions` at inference, in its label's units; None = target_return for each (default None).
    condition_targets: list[float] | None = None
    # Guidance weight of each of `conditions`; None = guidance_weight for each (default None).
    condition_weights: list[float] | None = None
    # Recorded at training time from the dataset's meta/returns.json: the reward spec behind return_key.
    return_spec: dict | None = None
    # Recorded at training time from meta/returns.json: the discount of the returns-to-go.
    return_discount: float | None = None
    # Recorded at training time from meta/returns.json: the raw return scale that target_return is normalised by.
    return_normalisation: dict | None = None

    # Width of the inverse-dynamics MLP (two hidden layers) that turns consecutive planned states into actions.
    inverse_dynamics_hidden_dim: int = 256
    # Weight of the inverse-dynamics loss next to the diffusion loss.
    inverse_dynamics_weight: float = 1.0
    # Give the inverse-dynamics head the observation embedding as well as (s_t, s_t+1); false = the pair alone, as the reference (default true).
    inverse_dynamics_observation: bool = True
    # Std, in the state's own units (metres for robosuite positions, as the obs_noise perturbation), of noise added in training to the state the inverse-dynamics head acts from (s_t, and the states of its observation embedding), so it acts sensibly from a state estimate as far off as the filter's; dims without range in the data get none (default 0).
    inverse_dynamics_state_noise: float = 0.0

    # Learning rate of the inverse-dynamics head, its own parameter group (the rest of the model keeps optimizer_lr); None = optimizer_lr for every parameter, as before this release (default 0.001).
    inverse_dynamics_lr: float | None = 1e-3

    # Train a value head on the planned states (the return-to-go of value_key, from clean data windows) that ranks the num_candidates plans, the best feasible one running; the paper ranks nothing (default false).
    train_value: bool = False

    # DDIM stochasticity; 1 = DDPM's noise at every step, which sampling_temperature scales as the paper's sampler does (default 1.0).
    ddim_eta: float = 1.0
    # Reverse steps at planning time, chosen in the closed loop on the validation panel (default 5).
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
