"""Diffuser (Janner et al. 2022): denoise [action, state] trajectories, inpaint the current state
(and goal), optionally guide by and rank with a learned value head."""

import torch
import torch.nn.functional as F  # noqa: N812
from lerobot.utils.constants import ACTION
from torch import Tensor, nn

from lerobot_diffuser.policies.common import inference_graph
from lerobot_diffuser.policies.common.encoder import ObservationEncoder
from lerobot_diffuser.policies.common.networks import ValueHead, make_temporal_unet
from lerobot_diffuser.policies.common.policy import (
    PlannedCandidates,
    PlannerPolicy,
    current_value,
    padded_states,
    planned_states,
    recorded_actions,
)
from lerobot_diffuser.policies.common.sampler import (
    make_noise_scheduler,
    noised_for_training,
    sample,
)
from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig
from lerobot_diffuser.returns import condition_normalisation, load_return_metadata


class DiffuserModel(nn.Module):
    def __init__(self, config: DiffuserConfig):
        super().__init__()
        self.config = config
        self.action_dim = config.action_feature.shape[0]
        self.transition_dim = self.action_dim + config.state_dim
        self.encoder = ObservationEncoder(config)
        self.unet = make_temporal_unet(config, self.transition_dim, self.encoder.output_dim)
        self.noise_scheduler = make_noise_scheduler(config)
        self.value_head = ValueHead.for_planner(self.transition_dim, config) if config.train_value else None
        # Janner et al.: the first action's loss is weighted by action_weight (paper: 10).
        loss_weights = torch.ones(config.horizon, self.transition_dim)
        loss_weights[0, : self.action_dim] = config.action_weight
        self.register_buffer("loss_weights", loss_weights, persistent=False)

    def encode(self, batch: dict[str, Tensor]) -> Tensor:
        return self.encoder(batch)

    def _inpainting(self, current_state: Tensor, goal: Tensor | None, action_prefix: Tensor | None = None) -> tuple[Tensor, Tensor]:
        """Mask and clean values: the current state at step 0, the goal dims at the last step, and
        the given first actions (real-time chunking: those the arm runs while this plan is computed)."""
        batch_size = current_state.shape[0]
        mask = torch.zeros(batch_size, self.config.horizon, self.transition_dim, dtype=torch.bool, device=current_state.device)
        values = torch.zeros(mask.shape, dtype=current_state.dtype, device=current_state.device)
        mask[:, 0, self.action_dim :] = True
        values[:, 0, self.action_dim :] = current_state
        if goal is not None:
            goal_columns = [self.action_dim + d for d in self.config.goal_state_dims]
            mask[:, -1, goal_columns] = True
            values[:, -1, goal_columns] = goal
        if action_prefix is not None:
            steps = action_prefix.shape[1]
            mask[:, :steps, : self.action_dim] = True
            values[:, :steps, : self.action_dim] = action_prefix.to(values.dtype).expand(batch_size, -1, -1)
        return mask, values

    def compute_loss(self, batch: dict[str, Tensor]) -> tuple[Tensor, dict]:
        n_obs = self.config.n_obs_steps
        global_cond = self.encode(batch)
        states = planned_states(batch, self.config)[:, n_obs - 1 :]  # (B, H, S), step 0 = now
        trajectory = torch.cat([batch[ACTION], states], dim=-1)
        goal = states[:, -1, self.config.goal_state_dims] if self.config.goal_feature else None
        mask, values = self._inpainting(states[:, 0], goal)

        noisy, noise, timesteps = noised_for_training(self.noise_scheduler, trajectory, mask, values)
        recorded = recorded_actions(batch, self.config, trajectory.shape[1])
        if recorded is not None:
            # A frame without a recorded action holds a placeholder there: the network sees pure noise in its
            # action channels instead (as at the first reverse step), and they carry no loss (below).
            action_channels = noisy[..., : self.action_dim]
            noisy = torch.cat([torch.where(recorded[..., None], action_channels, noise[..., : self.action_dim]),
                               noisy[..., self.action_dim :]], dim=-1)
        prediction = self.unet(noisy, timesteps, global_cond=global_cond)
        target = trajectory if self.config.prediction_type == "sample" else noise

        # Inpainted entries are given, not predicted: no loss there. Padded actions and states (copies
        # past the episode's end, see DecisionDiffuserModel.compute_loss): no loss either.
        weights = self.loss_weights.expand_as(trajectory) * (~mask)
        if self.config.do_mask_loss_for_padding:
            pad = torch.zeros_like(mask)
            if "action_is_pad" in batch:
                pad[..., : self.action_dim] = batch["action_is_pad"][..., None]
            state_pad = padded_states(batch, self.config)
            if state_pad is not None:
                pad[..., self.action_dim :] = state_pad[:, n_obs - 1 :, None]
            weights = weights * (~pad)
        if recorded is not None:  # frames without a recorded action: their states train, their actions do not
            weights = weights.clone()
            weights[..., : self.action_dim] *= recorded[..., None].to(weights.dtype)
        diffusion_loss = (F.mse_loss(prediction, target, reduction="none") * weights).sum() / (weights > 0).sum().clamp_min(1)
        info = {"diffusion_loss": diffusion_loss.item()}
        loss = diffusion_loss
        if self.value_head is not None:
            return_to_go = current_value(batch, self.config.value_key, n_obs)
            # The value head learns from the same noisy trajectories it will guide (Janner et al. sec. 3.2).
            value = self.value_head(noisy.detach(), timesteps)
            value_loss = F.mse_loss(value, return_to_go)
            info["value_loss"] = value_loss.item()
            loss = loss + value_loss
        return loss, info

    def plan(
        self, batch, global_cond, goal=None, num_candidates=1, generator=None, noise=None, init_trajectory=None,
        action_prefix=None,
    ) -> PlannedCandidates:
        config = self.config
        current_state = planned_states(batch, config)[:, -1]
        mask, values = self._inpainting(current_state, goal, action_prefix)
        guide = self.value_head is not None and config.guide_scale > 0 and config.n_guide_steps > 0

        def denoise_fn(x_t, t, condition, drop_condition):
            return inference_graph.run(self.unet, x_t, t, condition["global_cond"], enabled=config.frozen_inference)

        def value_fn(x_t, t, condition):
            return self.value_head(x_t, t)

        trajectories = sample(
            denoise_fn,
            self.noise_scheduler,
            {"global_cond": global_cond},
            (config.horizon, self.transition_dim),
            batch_size=global_cond.shape[0],
            num_inference_steps=config.num_inference_steps or config.num_train_timesteps,
            num_candidates=num_candidates,
            inpaint_mask=mask,
            inpaint_values=values,
            value_fn=value_fn if guide else None,
            guide_scale=config.value_guide_scale,
            n_guide_steps=config.n_guide_steps,
            t_stopgrad=config.t_stopgrad,
            scale_grad_by_std=config.scale_grad_by_std,
            temperature=config.sampling_temperature,
            eta=config.ddim_eta,
            generator=generator,
            noise=noise,
            init_trajectory=init_trajectory,
            warm_start_timestep=config.warm_start_timestep,
        )
        scores = self.value_head.rank(trajectories, config.frozen_inference) if self.value_head is not None else None
        conditioning = {"goal": None if goal is None else goal.detach().cpu().numpy(), "value_guidance": guide}
        return PlannedCandidates(
            actions=trajectories[..., : self.action_dim],
            states=trajectories[..., self.action_dim :],
            scores=scores,
            conditioning=conditioning,
            trajectories=trajectories,
        )


class DiffuserPolicy(PlannerPolicy):
    """Diffuser as a LeRobot policy: `lerobot-train --policy.type=diffuser`."""

    config_class = DiffuserConfig
    name = "diffuser"

    def __init__(self, config: DiffuserConfig, dataset_stats: dict | None = None, dataset_meta=None, **kwargs):
        super().__init__(config, dataset_stats=dataset_stats, **kwargs)
        if dataset_meta is not None and config.train_value:
            # The raw return scale that converts guide_scale to our [0, 1] value units (saved in config.json).
            metadata = load_return_metadata(dataset_meta.root)
            if metadata:  # the value label's own record (return-to-go or episode return)
                config.value_normalisation = condition_normalisation(metadata, config.value_key)

    def make_model(self, config: DiffuserConfig) -> DiffuserModel:
        return DiffuserModel(config)

    def supports_rtc(self) -> bool:
        return True  # the executed prefix is inpainted in the action channels (DiffuserModel._inpainting)
