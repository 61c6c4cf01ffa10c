"""Networks both planners compose: the temporal U-Net (LeRobot's), a return-condition embedding
with classifier-free dropout, a value head over noisy trajectories, and an inverse-dynamics MLP."""

import dataclasses

import torch
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.policies.diffusion.modeling_diffusion import (
    DiffusionConditionalResidualBlock1d,
    DiffusionConditionalUnet1d,
    DiffusionSinusoidalPosEmb,
)
from lerobot.utils.constants import ACTION
from torch import Tensor, nn

from lerobot_diffuser.policies.common import inference_graph
from lerobot_diffuser.policies.common.configuration_planner import PlannerConfig


def make_temporal_unet(config: PlannerConfig, transition_dim: int, global_cond_dim: int) -> DiffusionConditionalUnet1d:
    """LeRobot's Diffusion Policy U-Net over `transition_dim` channels per step.

    Its channel count comes from `config.action_feature`, so it is built from a copy of the
    config whose action feature has the trajectory's width.
    """
    unet_config = dataclasses.replace(
        config, output_features={ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(transition_dim,))}
    )
    return DiffusionConditionalUnet1d(unet_config, global_cond_dim=global_cond_dim)


class ReturnCondition(nn.Module):
    """Embeds a scalar return-to-go; `drop` rows get a learned null embedding (classifier-free guidance).

    The dropout for training lives here, next to the embedding (as CleanDiffuser does), so the
    planner only says which rows drop: Ajay et al. train with p = 0.25.
    """

    def __init__(self, embed_dim: int):
        super().__init__()
        self.mlp = nn.Sequential(
            nn.Linear(1, embed_dim), nn.Mish(), nn.Linear(embed_dim, embed_dim * 2), nn.Mish(), nn.Linear(embed_dim * 2, embed_dim)
        )
        self.null_embedding = nn.Parameter(torch.zeros(embed_dim))

    def forward(self, return_to_go: Tensor, drop: Tensor) -> Tensor:
        embedding = self.mlp(return_to_go.reshape(-1, 1))
        return torch.where(drop[:, None], self.null_embedding.expand_as(embedding), embedding)

    @staticmethod
    def training_drop_mask(batch_size: int, p: float, device) -> Tensor:
        return torch.rand(batch_size, device=device) < p


class ValueHead(nn.Module):
    """J(tau_t, t): predicts the (normalised) return-to-go of a noisy trajectory.

    The shape of Diffuser's `ValueFunction` (the down half of its temporal U-Net): residual blocks
    (LeRobot's `DiffusionConditionalResidualBlock1d`) that each receive the diffusion-time embedding,
    the time axis halved after each, then flattened rather than pooled, so the head knows *when*
    along the plan a feature occurs (a return-to-go discounts late events), and the time embedding
    again at the output MLP. Its gradient guides sampling and its value at t = 0 ranks candidates.

    Like the reference's, it sees the trajectory and t only (the current state is inpainted at step
    0): a head that also read the observation could read the return off it, which the sampler cannot
    change, and its gradient with respect to the plan would leave guidance and ranking inert.
    """

    @classmethod
    def for_planner(cls, transition_dim: int, config: PlannerConfig) -> "ValueHead":
        """The head a planner config asks for (`value_hidden_dim`, the U-Net's time embedding, kernel and groups)."""
        return cls(transition_dim, config.horizon, config.value_hidden_dim, config.diffusion_step_embed_dim,
                   config.kernel_size, config.n_groups)

    def rank(self, trajectories: Tensor, frozen: bool) -> Tensor:
        """(B, N, H, D) finished plans -> (B, N) values at t = 0, the candidates' ranking scores."""
        flat = trajectories.flatten(0, 1)
        t0 = torch.zeros(flat.shape[0], dtype=torch.long, device=flat.device)
        return inference_graph.run(self, flat, t0, enabled=frozen).reshape(trajectories.shape[:2])

    def __init__(
        self, transition_dim: int, horizon: int, hidden_dim: int, time_embed_dim: int, kernel_size: int, n_groups: int
    ):
        super().__init__()
        self.time_embedding = nn.Sequential(
            DiffusionSinusoidalPosEmb(time_embed_dim),
            nn.Linear(time_embed_dim, time_embed_dim * 4),
            nn.Mish(),
            nn.Linear(time_embed_dim * 4, time_embed_dim),
        )
        widths = [transition_dim, hidden_dim // 2, hidden_dim]
        self.blocks = nn.ModuleList()
        length = horizon
        for in_channels, out_channels in zip(widths[:-1], widths[1:], strict=True):
            self.blocks.append(
                nn.ModuleList(
                    [
                        DiffusionConditionalResidualBlock1d(
                            in_channels, out_channels, time_embed_dim, kernel_size=kernel_size, n_groups=n_groups
                        ),
                        nn.Conv1d(out_channels, out_channels, 3, stride=2, padding=1),  # the U-Net's downsampling
                    ]
                )
            )
            length = (length + 1) // 2
        self.head = nn.Sequential(
            nn.Linear(widths[-1] * length + time_embed_dim, hidden_dim), nn.Mish(), nn.Linear(hidden_dim, 1)
        )

    def forward(self, trajectory: Tensor, timestep: Tensor) -> Tensor:
        """trajectory (B, H, D), timestep (B,) -> (B,)."""
        time = self.time_embedding(timestep)
        features = trajectory.transpose(1, 2)
        for block, downsample in self.blocks:
            features = downsample(block(features, time))
        return self.head(torch.cat([features.flatten(1), time], dim=-1)).squeeze(-1)


class InverseDynamics(nn.Module):
    """a_t = f(s_t, s_{t+1}[, observation embedding]) (Ajay et al. 2022, sec. 3.1: the pair alone).

    global_cond_dim = 0 leaves the observation embedding out, as the reference does: with it the head
    can act as a behaviour-cloning policy of the observation and ignore the plan it should follow.
    """

    def __init__(self, state_dim: int, action_dim: int, global_cond_dim: int, hidden_dim: int):
        super().__init__()
        self.global_cond_dim = global_cond_dim
        self.mlp = nn.Sequential(
            nn.Linear(2 * state_dim + global_cond_dim, hidden_dim),
            nn.Mish(),
            nn.Linear(hidden_dim, hidden_dim),
            nn.Mish(),
            nn.Linear(hidden_dim, action_dim),
        )

    def forward(self, states: Tensor, global_cond: Tensor | None, current_states: Tensor | None = None) -> Tensor:
        """states (B, T, S) -> actions (B, T - 1, A), one per pair (s_t, s_{t+1}). `current_states`
        (B, T, S), if given, is read as each pair's s_t instead of `states` (e.g. the states with an
        estimate's error added)."""
        current = states if current_states is None else current_states
        return self._actions(torch.cat([current[:, :-1], states[:, 1:]], dim=-1), global_cond)

    def act(self, current: Tensor, following: Tensor, global_cond: Tensor | None) -> Tensor:
        """(B, S) state now and (B, S) the plan's next state -> (B, A) the action to take now."""
        return self._actions(torch.cat([current, following], dim=-1)[:, None], global_cond)[:, 0]

    def _actions(self, pairs: Tensor, global_cond: Tensor | None) -> Tensor:
        if self.global_cond_dim == 0:
            return self.mlp(pairs)
        cond = global_cond[:, None].expand(-1, pairs.shape[1], -1)
        return self.mlp(torch.cat([pairs, cond], dim=-1))
