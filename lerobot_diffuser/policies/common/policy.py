"""What both planner policies share: LeRobot's policy plumbing around a planning model.

A planning model (`DiffuserModel`, `DecisionDiffuserModel`) is an nn.Module with
  - `encode(batch) -> global_cond`: the observation embedding, computed once per plan;
  - `plan(batch, global_cond, goal, num_candidates, generator, noise) -> PlannedCandidates` (normalised);
  - `compute_loss(batch) -> (loss, {name: float})`.
`PlannerPolicy` adds the observation / action queues (as Diffusion Policy), candidate selection,
the conversion of every candidate to physical units and the plan record.
"""

import time
from collections import deque
from dataclasses import dataclass

import torch
from lerobot.policies.pretrained import PreTrainedPolicy
from lerobot.policies.utils import populate_queues
from lerobot.utils.constants import ACTION
from torch import Tensor, nn

from lerobot_diffuser.feasibility.plan_record import PlanRecord
from lerobot_diffuser.policies.common.configuration_planner import PlannerConfig
from lerobot_diffuser.policies.common.units import PhysicalUnits


@dataclass
class PlannedCandidates:
    """Normalised planner output for B batch elements x N candidates."""

    actions: Tensor  # (B, N, H_a, action_dim)
    states: Tensor  # (B, N, H, state_dim)
    scores: Tensor | None  # (B, N), higher is better
    conditioning: dict


def split_state_blocks(config: PlannerConfig) -> list[tuple[str, int]]:
    return [(key, ft.shape[0]) for key, ft in config.planned_state_features.items()]


def planned_states(batch: dict[str, Tensor], config: PlannerConfig) -> Tensor:
    """[observation.state, environment_state] concatenated: (B, T, state_dim)."""
    return torch.cat([batch[key] for key in config.planned_state_features], dim=-1)


class PlannerPolicy(PreTrainedPolicy):
    config_class = PlannerConfig
    name = "planner"

    def __init__(self, config: PlannerConfig, dataset_stats: dict | None = None, **kwargs):
        super().__init__(config)
        config.validate_features()
        self.config = config
        self.model = self.make_model(config)
        unit_features = {**config.planned_state_features, ACTION: config.action_feature}
        goal_feature = getattr(config, "goal_feature", None)
        if goal_feature:
            unit_features[goal_feature] = config.input_features[goal_feature]
        self.units = PhysicalUnits(unit_features, config.normalization_mapping, dataset_stats)
        self.last_plan: PlanRecord | None = None
        self._queues: dict[str, deque] = {}
        self.reset()

    def make_model(self, config: PlannerConfig) -> nn.Module:
        raise NotImplementedError

    def get_optim_params(self) -> dict:
        return self.model.parameters()

    @property
    def _observation_keys(self) -> list[str]:
        keys = list(self.config.planned_state_features) + list(self.config.image_features)
        goal_feature = getattr(self.config, "goal_feature", None)
        return keys + ([goal_feature] if goal_feature else [])

    def reset(self):
        """Clear observation and action queues; call on `env.reset()`."""
        self._queues = {key: deque(maxlen=self.config.n_obs_steps) for key in self._observation_keys}
        self._queues[ACTION] = deque(maxlen=self.config.n_action_steps)
        self.last_plan = None

    def forward(self, batch: dict[str, Tensor]) -> tuple[Tensor, dict]:
        return self.model.compute_loss(batch)

    def _history_batch(self, batch: dict[str, Tensor]) -> dict[str, Tensor]:
        """Observations as (B, n_obs_steps, ...): from the queues online, or from an offline batch."""
        if any(len(self._queues[key]) > 0 for key in self._observation_keys):
            return {key: torch.stack(list(self._queues[key]), dim=1) for key in self._observation_keys}
        history = {}
        for key in self._observation_keys:
            value = batch[key]
            single_frame_ndim = 4 if key in self.config.image_features else 2
            if value.ndim == single_frame_ndim:
                value = value.unsqueeze(1).expand(-1, self.config.n_obs_steps, *value.shape[1:])
            history[key] = value[:, : self.config.n_obs_steps]
        return history

    def _goal_in_trajectory_units(self, history: dict[str, Tensor]) -> Tensor | None:
        """The goal feature (normalised with its own stats by the processor) in planned-state units."""
        goal_feature = getattr(self.config, "goal_feature", None)
        if not goal_feature:
            return None
        goal = self.units.unnormalize(goal_feature, history[goal_feature][:, -1])
        blocks = split_state_blocks(self.config)
        physical_state = torch.cat(
            [self.units.unnormalize(key, history[key][:, -1]) for key, _ in blocks], dim=-1
        )
        physical_state[:, self.config.goal_state_dims] = goal
        normalised, start = [], 0
        for key, dim in blocks:
            normalised.append(self.units.normalize(key, physical_state[:, start : start + dim]))
            start += dim
        return torch.cat(normalised, dim=-1)[:, self.config.goal_state_dims]

    @torch.no_grad()
    def plan(self, batch: dict[str, Tensor], generator: torch.Generator | None = None, noise: Tensor | None = None) -> PlanRecord:
        """Draw `num_candidates` plans in one batch, pick one, and record everything (physical units)."""
        t_start = time.perf_counter()
        history = self._history_batch(batch)
        global_cond = self.model.encode(history)
        t_encoded = time.perf_counter()
        candidates = self.model.plan(
            history,
            global_cond,
            goal=self._goal_in_trajectory_units(history),
            num_candidates=self.config.num_candidates,
            generator=generator,
            noise=noise,
        )
        t_denoised = time.perf_counter()
        if candidates.scores is not None:
            chosen = candidates.scores.argmax(dim=1)
        else:
            chosen = torch.zeros(candidates.actions.shape[0], dtype=torch.long, device=candidates.actions.device)
        rows = torch.arange(chosen.shape[0], device=chosen.device)
        executed = candidates.actions[rows, chosen, : self.config.n_action_steps]
        t_end = time.perf_counter()
        self.last_plan = self._record(history, candidates, chosen, executed)
        self.last_plan.timings_ms = {
            "encode": 1e3 * (t_encoded - t_start),
            "denoise": 1e3 * (t_denoised - t_encoded),
            "filter": 1e3 * (t_end - t_denoised),
            "total": 1e3 * (t_end - t_start),
        }
        self._executed_normalised = executed
        return self.last_plan

    def _record(self, history, candidates: PlannedCandidates, chosen: Tensor, executed: Tensor) -> PlanRecord:
        blocks = split_state_blocks(self.config)
        state_parts, start = [], 0
        for key, dim in blocks:
            state_parts.append(self.units.unnormalize(key, candidates.states[..., start : start + dim]))
            start += dim
        to_numpy = lambda tensor: tensor.detach().float().cpu().numpy()  # noqa: E731
        return PlanRecord(
            observation={key: to_numpy(self.units.unnormalize(key, history[key][:, -1])) for key, _ in blocks},
            conditioning=candidates.conditioning,
            candidate_actions=to_numpy(self.units.unnormalize(ACTION, candidates.actions)),
            candidate_states=to_numpy(torch.cat(state_parts, dim=-1)),
            state_keys=blocks,
            scores=None if candidates.scores is None else to_numpy(candidates.scores),
            chosen_index=to_numpy(chosen).astype(int),
            executed_actions=to_numpy(self.units.unnormalize(ACTION, executed)),
        )

    @torch.no_grad()
    def predict_action_chunk(self, batch: dict[str, Tensor], **kwargs) -> Tensor:
        """The chunk of `n_action_steps` (normalised) actions that the chosen plan executes."""
        self.plan(batch, generator=kwargs.get("generator"), noise=kwargs.get("noise"))
        return self._executed_normalised

    @torch.no_grad()
    def select_action(self, batch: dict[str, Tensor], **kwargs) -> Tensor:
        """One action per call; replans every `n_action_steps` calls (receding horizon)."""
        batch = {key: value for key, value in batch.items() if key != ACTION}
        self._queues = populate_queues(self._queues, batch)
        if len(self._queues[ACTION]) == 0:
            chunk = self.predict_action_chunk(batch, **kwargs)
            self._queues[ACTION].extend(chunk.transpose(0, 1))
        return self._queues[ACTION].popleft()

