from dataclasses import dataclass

from lerobot.configs import PreTrainedConfig

from lerobot_diffuser.policies.common.configuration_planner import (
    RETURN_LABEL_COMMAND,
    PlannerConfig,
)


@PreTrainedConfig.register_subclass("decision_diffuser")
@dataclass
class DecisionDiffuserConfig(PlannerConfig):
    """Decision Diffuser (Ajay et al. 2022, "Is Conditional Generative Modeling All You Need for
    Decision Making?").

    Denoises future *states* only ([robot state, environment state] for `horizon` steps, the current
    state inpainted at step 0), conditioned on a desired return-to-go through classifier-free
    guidance and on the camera embedding of the last `n_obs_steps` frames. An inverse-dynamics head
    a_t = f(s_t, s_{t+1}, observation embedding), trained jointly, gives the action that runs at
    each control step k from the *observed* state s_k and the plan's state s_{k+1} (as Ajay et al.
    evaluate); after `n_action_steps` (<= horizon - 1) such steps it replans.
    Inherits LeRobot's `DiffusionConfig` fields; the planning window, encoder, U-Net and scheduler
    fields and their defaults are as documented in `DiffuserConfig`. The ones specific to it:

    Return conditioning:
        return_key: the dataset's returns-to-go feature (default "observation.return_to_go", as
            written by `lerobot-diffuser-label-returns`, normalised there to [0, 1] with 1.0 = the best
            return-to-go in the data). It is a condition, not an observation: it is not normalised
            again and is not read from the environment.
        target_return: the return-to-go asked for at inference, in the same units (default 1.0).
        condition_dropout: probability of dropping the return condition in training, which teaches
            the unconditional model used by classifier-free guidance (paper: 0.25).
        guidance_weight: classifier-free guidance weight w, eps = eps_u + w (eps_c - eps_u) (default 1.2).
        sampling_temperature: scales the initial and injected noise (paper: 0.5).
        ddim_eta / num_inference_steps: DD's own defaults 1.0 and 20 (Diffuser's: 0 and 10). The
            paper's low temperature scales DDPM's noise at every step; with eta = 0 DDIM injects
            none, so 0.5 scaled only the initial noise, which on a two-mode problem with the exact
            denoiser *doubled* the samples left between the modes (0.031 -> 0.059 at 10 steps)
            instead of concentrating them. eta = 1 injects DDPM's posterior noise at every step;
            with 20 (of 100) steps, 0.5 then concentrates samples on the modes (mean distance to
            the mode 0.058 -> 0.043, none left between them); at 10 steps it does not yet. Twice
            the planning time of 10 steps; `--policy.ddim_eta=0 --policy.num_inference_steps=10
            --policy.sampling_temperature=1.0` is the fast setting without low temperature.
        return_spec / return_discount / return_normalisation: recorded from the labelled dataset's
            `meta/returns.json` at training time, so that a checkpoint says what `target_return` means.

    Diffusion:
        prediction_type: "epsilon" (default, as the paper) or "sample".
        ema_decay / ema_start_step: the weight average that plans, as in `DiffuserConfig` (defaults
            0.995 and 2000, the paper's code).

    Inverse dynamics:
        inverse_dynamics_hidden_dim: width of the 2-hidden-layer MLP (default 256).
        inverse_dynamics_weight: weight of its loss next to the diffusion loss (default 1.0).

    Candidates:
        num_candidates: plans drawn per planning step in one batch (default 1); the first feasible
            one runs.
        feasibility: explicit checks that decide which candidate may run (`--policy.feasibility.*`,
            see lerobot_diffuser/feasibility/config.py); off by default.
    """

    # What the U-Net predicts: "epsilon" (the noise, as the paper) or "sample" (the clean states).
    prediction_type: str = "epsilon"
    # Clip predicted clean states to the normalised range [-1, 1].
    clip_sample: bool = True
    # Scale of the initial and injected noise (paper: 0.5).
    sampling_temperature: float = 0.5

    # The dataset's returns-to-go feature (as written by lerobot-diffuser-label-returns, in [0, 1]); a condition, not an observation.
    return_key: str = "observation.return_to_go"
    # Return-to-go asked for at inference, in return_key's units (1.0 = the best in the training data).
    target_return: float = 1.0
    # Probability of dropping the return condition in training, which teaches the unconditional model for guidance (paper: 0.25).
    condition_dropout: float = 0.25
    # Classifier-free guidance weight w: eps = eps_u + w (eps_c - eps_u); 1.0 = no guidance, one U-Net pass per step.
    guidance_weight: float = 1.2
    # Width of the return embedding.
    return_embed_dim: int = 64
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

    # DDIM stochasticity; 1 = DDPM's noise at every step, which sampling_temperature scales as the paper's sampler does (default 1.0).
    ddim_eta: float = 1.0
    # Reverse steps at planning time; 20 of 100 lets the low temperature concentrate plans (default 20).
    num_inference_steps: int | None = 20

    def __post_init__(self):
        super().__post_init__()
        if self.n_action_steps > self.horizon - 1:
            raise ValueError(
                f"decision_diffuser derives action t from planned states t and t+1, so `n_action_steps` "
                f"({self.n_action_steps}) must be <= horizon - 1 ({self.horizon - 1})."
            )
        if not 0.0 <= self.condition_dropout < 1.0:
            raise ValueError(f"`condition_dropout` must be in [0, 1), got {self.condition_dropout}.")

    def validate_features(self) -> None:
        super().validate_features()
        if not self.take_condition_feature(self.return_key):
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
