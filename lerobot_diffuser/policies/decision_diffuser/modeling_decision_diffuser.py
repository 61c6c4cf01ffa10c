"""Decision Diffuser (Ajay et al. 2022): denoise future states conditioned on a return-to-go with
classifier-free guidance; an inverse-dynamics head turns the observed state and the plan's next
state into the action that runs."""

import numpy as np
import torch
import torch.nn.functional as F  # noqa: N812
from lerobot.utils.constants import ACTION, OBS_STATE
from torch import Tensor, nn

from lerobot_diffuser.feasibility.filters import CandidateBatch
from lerobot_diffuser.policies.common import inference_graph
from lerobot_diffuser.policies.common.encoder import ObservationEncoder
from lerobot_diffuser.policies.common.networks import (
    InverseDynamics,
    ReturnCondition,
    ValueHead,
    make_temporal_unet,
)
from lerobot_diffuser.policies.common.policy import (
    PlannedCandidates,
    PlannerPolicy,
    current_value,
    padded_states,
    planned_states,
    recorded_actions,
    split_state_blocks,
)
from lerobot_diffuser.policies.common.sampler import (
    make_noise_scheduler,
    noised_for_training,
    sample,
)
from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import (
    DecisionDiffuserConfig,
)
from lerobot_diffuser.returns import condition_normalisation, load_return_metadata


class DecisionDiffuserModel(nn.Module):
    def __init__(self, config: DecisionDiffuserConfig):
        super().__init__()
        self.config = config
        self.state_dim = config.state_dim
        self.encoder = ObservationEncoder(config)
        # One embedding per condition; the first keeps its name so that one-condition checkpoints load as before.
        keys = config.condition_keys
        self.return_condition = ReturnCondition(config.return_embed_dim)
        if len(keys) > 1:
            self.extra_conditions = nn.ModuleList(ReturnCondition(config.return_embed_dim) for _ in keys[1:])
        self.unet = make_temporal_unet(config, self.state_dim, self.encoder.output_dim + len(keys) * config.return_embed_dim)
        self.inverse_dynamics = InverseDynamics(
            self.state_dim, config.action_feature.shape[0],
            self.encoder.output_dim if config.inverse_dynamics_observation else 0, config.inverse_dynamics_hidden_dim,
        )
        self.noise_scheduler = make_noise_scheduler(config)
        self.value_head = ValueHead.for_planner(self.state_dim, config) if config.train_value else None

    def encode(self, batch: dict[str, Tensor]) -> Tensor:
        return self.encoder(batch)

    def _inpainting(self, current_state: Tensor) -> tuple[Tensor, Tensor]:
        shape = (current_state.shape[0], self.config.horizon, self.state_dim)
        mask = torch.zeros(shape, dtype=torch.bool, device=current_state.device)
        mask[:, 0] = True
        values = torch.zeros(shape, dtype=current_state.dtype, device=current_state.device)
        values[:, 0] = current_state
        return mask, values

    @property
    def condition_embeddings(self) -> list[ReturnCondition]:
        return [self.return_condition, *getattr(self, "extra_conditions", [])]

    def _embed_conditions(self, values: list[Tensor], drop: Tensor) -> Tensor:
        """values: one (B,) tensor per condition; drop: (B, K) -> (B, K * return_embed_dim)."""
        embeddings = self.condition_embeddings
        return torch.cat([embed(value, drop[:, i]) for i, (embed, value) in enumerate(zip(embeddings, values, strict=True))], dim=-1)

    def compute_loss(self, batch: dict[str, Tensor], state_noise_std: Tensor | None = None) -> tuple[Tensor, dict]:
        """state_noise_std: (S,) per planned-state dimension, in normalised units, of the noise on the
        state the inverse-dynamics head acts from (`DecisionDiffuserPolicy._state_noise_std` derives it from
        `inverse_dynamics_state_noise`); None = none."""
        config = self.config
        n_obs = config.n_obs_steps
        observation_cond = self.encode(batch)
        states = planned_states(batch, config)[:, n_obs - 1 :]  # (B, H, S), step 0 = now
        labels = [current_value(batch, key, n_obs) for key in config.condition_keys]
        # Each condition dropped on its own (what composing them at sampling needs: every one alone).
        drop = torch.stack(
            [ReturnCondition.training_drop_mask(states.shape[0], config.condition_dropout, states.device) for _ in labels], dim=1
        )
        mask, values = self._inpainting(states[:, 0])

        noisy, noise, timesteps = noised_for_training(self.noise_scheduler, states, mask, values)
        global_cond = torch.cat([observation_cond, self._embed_conditions(labels, drop)], dim=-1)
        prediction = self.unet(noisy, timesteps, global_cond=global_cond)
        target = states if config.prediction_type == "sample" else noise
        weights = (~mask).float()
        # LeRobot pads a window past the episode's end with copies of its last frame, which a
        # demonstration records *before* the action that succeeds: learning those copies teaches
        # plans to stop short of the goal. No loss on them, as on padded actions.
        pad = padded_states(batch, config) if config.do_mask_loss_for_padding else None
        if pad is not None:
            pad = pad[:, n_obs - 1 :]
            weights = weights * (~pad)[..., None]
        diffusion_loss = (F.mse_loss(prediction, target, reduction="none") * weights).sum() / weights.sum()

        # Inverse dynamics on the data's own states, a_t from (s_t, s_{t+1}) (Ajay et al. train it on
        # real transitions).
        current_states, head_cond = None, observation_cond
        if state_noise_std is not None:
            # At inference the head acts from a state estimate, in its pair and in its embedding alike:
            # one draw per frame of the window, which the pair's s_t and the embedding's frames share.
            window = planned_states(batch, config)
            noise = state_noise_std.to(window) * torch.randn_like(window)
            current_states = (window + noise)[:, n_obs - 1 :]
            if self.inverse_dynamics.global_cond_dim:
                head_cond = self.encoder.with_state_noise(observation_cond, noise[:, :n_obs])
        predicted_actions = self.inverse_dynamics(states, head_cond, current_states=current_states)
        n_pairs = predicted_actions.shape[1]  # H - 1
        action_error = F.mse_loss(predicted_actions, batch[ACTION][:, :n_pairs], reduction="none").mean(dim=-1)
        valid = torch.ones_like(action_error)
        if config.do_mask_loss_for_padding and "action_is_pad" in batch:
            valid = (~batch["action_is_pad"][:, :n_pairs]).float()
        if pad is not None:  # a pair whose later state is a padded copy is not a transition
            valid = valid * (~pad[:, 1:]).float()
        if (recorded := recorded_actions(batch, config, n_pairs)) is not None:  # no action, nothing to learn from
            valid = valid * recorded.float()
        inverse_dynamics_loss = (action_error * valid).sum() / valid.sum().clamp_min(1)
        loss = diffusion_loss + config.inverse_dynamics_weight * inverse_dynamics_loss
        info = {"diffusion_loss": diffusion_loss.item(), "inverse_dynamics_loss": inverse_dynamics_loss.item()}
        if self.value_head is not None:
            # It only ranks finished plans, so it learns from clean windows (t = 0), not noisy ones.
            value = self.value_head(states, torch.zeros(states.shape[0], dtype=torch.long, device=states.device))
            value_loss = F.mse_loss(value, current_value(batch, config.value_key, n_obs))
            info["value_loss"] = value_loss.item()
            loss = loss + value_loss
        return loss, info

    def plan(
        self, batch, global_cond, goal=None, num_candidates=1, generator=None, noise=None, init_trajectory=None
    ) -> PlannedCandidates:
        config = self.config
        batch_size = global_cond.shape[0]
        mask, values = self._inpainting(planned_states(batch, config)[:, -1])
        k = len(config.condition_keys)
        targets = [torch.full((batch_size,), target, dtype=global_cond.dtype, device=global_cond.device) for target in config.targets]

        # Each condition's embedding, with and without it, computed once per plan rather than at
        # every denoising step; each row of a step picks one per condition by its drop flags.
        keep = torch.zeros(batch_size, k, dtype=torch.bool, device=global_cond.device)
        embedded = {"observation": global_cond}
        for i, embed in enumerate(self.condition_embeddings):
            embedded[f"with_{i}"] = embed(targets[i], keep[:, i])
            embedded[f"without_{i}"] = embed(targets[i], ~keep[:, i])

        def denoise_fn(x_t, t, condition, drop_condition):
            drop = drop_condition.reshape(x_t.shape[0], -1).expand(-1, k)  # (rows,) when one condition
            parts = [torch.where(drop[:, i, None], condition[f"without_{i}"], condition[f"with_{i}"]) for i in range(k)]
            global_cond = torch.cat([condition["observation"], *parts], dim=-1)
            return inference_graph.run(self.unet, x_t, t, global_cond, enabled=config.frozen_inference)

        states = sample(
            denoise_fn,
            self.noise_scheduler,
            embedded,
            (config.horizon, self.state_dim),
            batch_size=batch_size,
            num_inference_steps=config.num_inference_steps or config.num_train_timesteps,
            num_candidates=num_candidates,
            inpaint_mask=mask,
            inpaint_values=values,
            guidance_weight=config.weights if k > 1 else config.guidance_weight,
            temperature=config.sampling_temperature,
            eta=config.ddim_eta,
            generator=generator,
            noise=noise,
            init_trajectory=init_trajectory,
            warm_start_timestep=config.warm_start_timestep,
        )
        actions = self.inverse_dynamics(states.flatten(0, 1), global_cond.repeat_interleave(num_candidates, dim=0))
        scores = self.value_head.rank(states, config.frozen_inference) if self.value_head is not None else None
        conditioning = {"target_return": config.target_return, "guidance_weight": config.guidance_weight}
        if k > 1:
            conditioning = {"conditions": dict(zip(config.condition_keys, config.targets, strict=True)),
                            "guidance_weights": dict(zip(config.condition_keys, config.weights, strict=True))}
        return PlannedCandidates(
            actions=actions.reshape(batch_size, num_candidates, *actions.shape[1:]),
            states=states,
            scores=scores,
            conditioning=conditioning,
            trajectories=states,
        )


class DecisionDiffuserPolicy(PlannerPolicy):
    """Decision Diffuser as a LeRobot policy: `lerobot-train --policy.type=decision_diffuser`."""

    config_class = DecisionDiffuserConfig
    name = "decision_diffuser"

    def __init__(self, config: DecisionDiffuserConfig, dataset_stats: dict | None = None, dataset_meta=None, **kwargs):
        super().__init__(config, dataset_stats=dataset_stats, **kwargs)
        if dataset_meta is not None:
            self._record_return_labelling(dataset_meta)

    def _record_return_labelling(self, dataset_meta) -> None:
        """Copy the labelled dataset's reward spec, discount and scale into the config (saved with the checkpoint)."""
        metadata = load_return_metadata(dataset_meta.root)
        normalisation = condition_normalisation(metadata, self.config.return_key) if metadata else None
        if normalisation is not None:
            self.config.return_spec = metadata.get("reward_spec")
            self.config.return_discount = metadata.get("discount")
            self.config.return_normalisation = normalisation

    def make_model(self, config: DecisionDiffuserConfig) -> DecisionDiffuserModel:
        return DecisionDiffuserModel(config)

    def _loss_kwargs(self) -> dict:
        return {"state_noise_std": self._state_noise_std()}

    def _state_noise_std(self) -> Tensor | None:
        """`inverse_dynamics_state_noise` (in the state's own units) per planned-state dimension in
        normalised units, zero where the data has no range (the state guard fixes those at inference,
        so no noise reaches them there); None when it is 0."""
        noise = self.config.inverse_dynamics_state_noise
        if noise == 0:
            return None
        blocks = split_state_blocks(self.config)
        low = torch.zeros(1, self.config.state_dim, device=self.units.stat(OBS_STATE, "min").device)
        high = low + 1  # one unit of the state
        slope = (self.units.map_blocks(blocks, high, inverse=False) - self.units.map_blocks(blocks, low, inverse=False))[0]
        constant = torch.zeros_like(slope, dtype=torch.bool)
        start = 0
        for key, dim in blocks:
            constant[[start + d for d in self.state_guard.constant_dims(key)]] = True
            start += dim
        return torch.where(constant, torch.zeros_like(slope), noise * slope.abs())

    def get_optim_params(self):
        """With `inverse_dynamics_lr`, the inverse-dynamics head is its own parameter group at that
        rate (LeRobot's optimiser presets take param groups, as ACT's backbone group does; the
        scheduler scales every group alike)."""
        lr = self.config.inverse_dynamics_lr
        if lr is None:
            return super().get_optim_params()
        head = list(self.model.inverse_dynamics.parameters())
        in_head = {id(p) for p in head}
        return [{"params": [p for p in self.model.parameters() if id(p) not in in_head]}, {"params": head, "lr": lr}]

    @torch.no_grad()
    def select_action(self, batch: dict[str, Tensor], **kwargs) -> Tensor:
        """One action per call, from the *observed* state: a_j = f(s_j observed, s_{j+1} planned).

        Ajay et al. compute every executed action from the current observation and the plan's next
        state; executing the actions inferred from planned pairs would run the chunk open loop, so a
        robot that drifts off the plan would not be corrected. Replanning stays every
        `n_action_steps` calls (`predict_action_chunk` still returns the open-loop chunk, the
        plan's own actions). The plan record's `executed_actions[:, k]` is overwritten with what
        is sent at step k. With feasibility filters on, the corrected action must pass them as the
        plan did (the chosen chunk with this step's action replaced); one that fails is not sent:
        the plan's own action for this step runs, and `rejected_corrections` lists the step. With
        `state_filter_gain` g, s_j observed is the planner's estimate, g x observed + (1 - g) x the
        plan's s_j, for the pair and the observation embedding alike, kept in the observation
        history in place of the reading; at a planning step the action is the new plan's own first
        one (the plan was drawn from the estimate).
        """
        planned = super().select_action(batch, **kwargs)  # replans when due; the open-loop action
        record = self.last_plan
        step = record.executed_steps - 1
        record.action_source = "inverse_dynamics_from_observed_state"
        if step == 0:
            # The plan was just drawn from this observation (its step 0 is the state it was inpainted
            # with, the filtered estimate when the filter ran, and its embedding is this one's): its
            # own first action is f(s_0, s_1), already checked by the filters.
            return planned
        model = self.planning_model
        # The estimate the planner uses, for the state and for the observation embedding alike, so that
        # observation noise is not fed to the head whole.
        history = self._filtered_state(self._history_batch(batch), step)
        observed = planned_states(history, self.config)[:, -1]
        following = self._chosen_states_normalised[:, step + 1]
        # The observation embedding only where the head reads it (one encoder forward per step between plans).
        observation = model.encode(history) if model.inverse_dynamics.global_cond_dim else None
        action = model.inverse_dynamics.act(observed, following, observation)
        action = torch.where(self._hold[:, None], planned, action)  # the hold fallback sends hold_action
        physical = self._numpy(self.units.unnormalize(ACTION, action))
        if self.config.feasibility.any_filter:
            rejected = ~self._passes_filters(record, step, physical)
            if rejected.any():
                action = torch.where(torch.as_tensor(rejected, device=action.device)[:, None], planned, action)
                physical = self._numpy(self.units.unnormalize(ACTION, action))
                record.rejected_corrections.append(step)
        record.executed_actions[:, step] = physical
        return action

    def _passes_filters(self, record, step: int, corrected: np.ndarray) -> np.ndarray:
        """(B,) whether the chosen chunk, with step `step`'s action replaced by `corrected`, passes every filter."""
        rows = np.arange(len(record.chosen_index))
        actions = record.candidate_actions[rows, record.chosen_index].copy()  # (B, H_a, A)
        actions[:, step] = corrected
        states = record.candidate_states[rows, record.chosen_index]
        chunk = CandidateBatch(actions[:, None], states[:, None], record.state_keys)
        feasible = np.ones(len(rows), dtype=bool)
        for check in self._filters():
            feasible &= check.check(chunk).feasible[:, 0]
        return feasible
