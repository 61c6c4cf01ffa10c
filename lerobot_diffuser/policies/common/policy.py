"""What both planner policies share: LeRobot's policy plumbing around a planning model.

A planning model (`DiffuserModel`, `DecisionDiffuserModel`) is an nn.Module with
  - `encode(batch) -> global_cond`: the observation embedding, computed once per plan;
  - `plan(batch, global_cond, goal, num_candidates, generator, noise, init_trajectory) -> PlannedCandidates`
    (normalised; `init_trajectory`, shaped as one candidate's `trajectories`, warm-starts the sampler);
  - `compute_loss(batch) -> (loss, {name: float})`.
`PlannerPolicy` adds the observation / action queues (as Diffusion Policy), candidate selection,
the conversion of every candidate to physical units, the plan record, and the exponential moving
average of the model's weights that it plans with (`update()`, called by lerobot-train).
"""

import logging
import time
from collections import deque
from dataclasses import dataclass

import torch
from lerobot.policies.pretrained import PreTrainedPolicy
from lerobot.policies.utils import populate_queues
from lerobot.utils.constants import ACTION
from torch import Tensor, nn

from lerobot_diffuser.errors import PolicyFeatureError
from lerobot_diffuser.feasibility.collision import MujocoScene
from lerobot_diffuser.feasibility.filters import CandidateBatch
from lerobot_diffuser.plan_record import PlanRecord, path_disagreement, score_disagreement
from lerobot_diffuser.feasibility.selection import build_filters, select
from lerobot_diffuser.operator_notices import OperatorNotices, note_plan
from lerobot_diffuser.policies.common import inference_graph
from lerobot_diffuser.policies.common.configuration_planner import PlannerConfig
from lerobot_diffuser.policies.common.ema import WeightAverage
from lerobot_diffuser.policies.common.input_guard import StateGuard
from lerobot_diffuser.policies.common.units import PhysicalUnits


@dataclass
class PlannedCandidates:
    """Normalised planner output for B batch elements x N candidates."""

    actions: Tensor  # (B, N, H_a, action_dim)
    states: Tensor  # (B, N, H, state_dim)
    scores: Tensor | None  # (B, N), higher is better
    conditioning: dict
    trajectories: Tensor  # (B, N, H, D) what the model denoised, in the layout a warm start takes back


def split_state_blocks(config: PlannerConfig) -> list[tuple[str, int]]:
    return [(key, ft.shape[0]) for key, ft in config.planned_state_features.items()]


def planned_states(batch: dict[str, Tensor], config: PlannerConfig) -> Tensor:
    """[observation.state, environment_state] concatenated: (B, T, state_dim)."""
    return torch.cat([batch[key] for key in config.planned_state_features], dim=-1)


def padded_states(batch: dict[str, Tensor], config: PlannerConfig) -> Tensor | None:
    """(B, T): whether each frame of the planned-state window lies past its episode's end, where
    LeRobot repeats the last frame (its `{key}_is_pad` masks); None for a batch without them."""
    masks = [batch[f"{key}_is_pad"] for key in config.planned_state_features if f"{key}_is_pad" in batch]
    return torch.stack(masks).any(dim=0) if masks else None


def recorded_actions(batch: dict[str, Tensor], config: PlannerConfig, steps: int) -> Tensor | None:
    """(B, steps) bool: whether each of the window's first `steps` actions was recorded (the dataset's
    action-validity column, `PlannerConfig.action_validity_feature`); None where every action was."""
    key = config.action_validity_feature
    if key is None or key not in batch:
        return None
    value = batch[key].reshape(batch[key].shape[0], -1)  # (B, H) from (B, H, 1); (B, 1) if loaded unwindowed
    return (value > 0.5).expand(-1, steps) if value.shape[1] == 1 else value[:, :steps] > 0.5


def current_value(batch: dict[str, Tensor], key: str, n_obs_steps: int) -> Tensor:
    """A per-frame scalar label (e.g. returns-to-go) at the current step, as (B,): `lerobot-train`
    loads it unwindowed, (B,) or (B, 1) (see `PlannerConfig.delta_indices_for`); a batch windowed
    as LeRobot's own windows would, (B, T) or (B, T, 1) with T > 1, gives its current frame."""
    value = batch[key]
    if value.ndim >= 2 and value.shape[1] > 1:
        value = value[:, n_obs_steps - 1]
    return value.reshape(-1).float()


class PlannerPolicy(PreTrainedPolicy):
    config_class = PlannerConfig
    name = "planner"

    def __init__(self, config: PlannerConfig, dataset_stats: dict | None = None, **kwargs):
        super().__init__(config)
        try:
            config.validate_features()
        except ValueError as error:  # the dataset or env does not fit: the user's to fix, in one line
            raise PolicyFeatureError(str(error)) from error
        self.config = config
        self.model = self.make_model(config)
        self.ema = WeightAverage(self.model, config.ema_decay, config.ema_start_step) if config.ema_decay else None
        unit_features = {**config.planned_state_features, ACTION: config.action_feature}
        goal_feature = getattr(config, "goal_feature", None)
        if goal_feature:
            unit_features[goal_feature] = config.input_features[goal_feature]
        self.units = PhysicalUnits(unit_features, config.normalization_mapping, dataset_stats)
        self.state_guard = StateGuard(
            self.units, [key for key in unit_features if key != ACTION], config.constant_state_floor, config.state_clamp_margin
        )
        if dataset_stats is not None and (note := self.state_guard.describe()):
            logging.warning(note)  # once, where training starts; the checkpoint keeps the stats and the floor
        self._input_corrections: dict[str, list[int]] = {}
        self.last_plan: PlanRecord | None = None
        self._collision_scene = None
        self._queues: dict[str, deque] = {}
        # Clamped inputs, fallbacks and missed latency budgets, said on the console (rate-limited) as they happen.
        self.notices = OperatorNotices(config.type)
        self.reset()

    def make_model(self, config: PlannerConfig) -> nn.Module:
        raise NotImplementedError

    def get_optim_params(self) -> dict:
        return self.model.parameters()

    def update(self) -> None:
        """Advance the weight average; `lerobot-train` calls this after every optimiser step."""
        if self.ema is not None:
            self.ema.update(self.model)

    @property
    def planning_model(self) -> nn.Module:
        """The averaged weights once there are any (Janner et al. and Ajay et al. plan with them), else the trained ones."""
        return self.ema.averaged if self.ema is not None and self.ema.ready else self.model

    @property
    def _observation_keys(self) -> list[str]:
        keys = list(self.config.planned_state_features) + list(self.config.image_features)
        goal_feature = getattr(self.config, "goal_feature", None)
        return keys + ([goal_feature] if goal_feature else [])

    def will_plan(self) -> bool:
        """Whether the next `select_action` plans (the chunk of the last plan has run)."""
        return len(self._queues[ACTION]) == 0

    def reset(self):
        """Clear observation and action queues; call on `env.reset()`."""
        self._queues = {key: deque(maxlen=self.config.n_obs_steps) for key in self._observation_keys}
        self._queues[ACTION] = deque(maxlen=self.config.n_action_steps)
        self.last_plan = None
        self.notices.reset()

    def _warm_start_init(self, batch_size: int) -> Tensor | None:
        """The previous chosen plan advanced by the steps executed since, its last step held to fill
        the horizon; None for a cold start: warm_start off, the first plan since reset(), or a plan
        none of whose actions ran through select_action (a caller of predict_action_chunk alone,
        e.g. LeRobot's async inference, executes chunks on its own clock, which this cannot shift by),
        or a plan whose chunk was replaced by the hold fallback's action."""
        if not self.config.warm_start_enabled or self.last_plan is None or self.last_plan.executed_steps == 0:
            return None
        if self._hold.any():  # the hold fallback ran, not the plan: nothing of it to continue
            return None
        previous = self._chosen_trajectory
        if previous.shape[0] != batch_size:
            raise ValueError(
                f"--policy.warm_start=true continues the previous plan of each of its {previous.shape[0]} "
                f"environments, but this batch has {batch_size}; call policy.reset() when an episode starts."
            )
        shift = self.last_plan.executed_steps
        return torch.cat([previous[:, shift:], previous[:, -1:].expand(-1, shift, -1)], dim=1)

    def forward(self, batch: dict[str, Tensor]) -> tuple[Tensor, dict]:
        batch, _ = self.state_guard.apply(batch)  # as at inference (input_guard.py); in-range data is unchanged
        return self.model.compute_loss(batch, **self._loss_kwargs())

    def _loss_kwargs(self) -> dict:
        """Extra arguments of the model's compute_loss that need the policy (its units); none here."""
        return {}

    def _history_batch(self, batch: dict[str, Tensor]) -> dict[str, Tensor]:
        """Observations as (B, n_obs_steps, ...), from the queues online or from an offline batch,
        with the planned states bounded by the state guard (which values it changed:
        `self._input_corrections`)."""
        history, self._input_corrections = self.state_guard.apply(self._raw_history(batch))
        return history

    def _filtered_state(self, history: dict[str, Tensor], step: int | None = None) -> dict[str, Tensor]:
        """With `state_filter_gain`, the current planned state becomes gain x observed + (1 - gain) x
        the last plan's prediction of it (its state `step`, by default the number of steps executed
        since, as at a planning step): a fixed-gain filter over one noisy reading and the model's own
        forecast. The estimate also replaces the reading in the observation queues, so that the next
        step's history holds the estimates of the steps before it: with two frames, the embedding
        would otherwise read the motion between a filtered frame and a raw, noisy one. The first plan
        after reset(), and a plan that did not run (hold fallback), leave the observation as it is."""
        gain = self.config.state_filter_gain
        record = self.last_plan
        if gain is None or record is None or record.executed_steps == 0 or bool(self._hold.any()):
            return history
        if step is None:
            step = min(record.executed_steps, self._chosen_states_normalised.shape[1] - 1)
        history = self._estimated_history(history, self._chosen_states_normalised[:, step])
        for key, _ in split_state_blocks(self.config):
            if self._queues.get(key):
                self._queues[key][-1] = history[key][:, -1]
        return history

    def _estimated_history(self, history: dict[str, Tensor], forecast: Tensor) -> dict[str, Tensor]:
        """`history` with its current planned state replaced by the estimate g x observed + (1 - g) x
        `forecast` (B, S), g = `state_filter_gain`, block by block."""
        gain = self.config.state_filter_gain
        out, start = dict(history), 0
        for key, dim in split_state_blocks(self.config):
            observed = history[key][:, -1]
            estimate = gain * observed + (1 - gain) * forecast[:, start : start + dim].to(observed.dtype)
            out[key] = torch.cat([history[key][:, :-1], estimate[:, None]], dim=1)
            start += dim
        return out

    def _raw_history(self, batch: dict[str, Tensor]) -> dict[str, Tensor]:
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
        physical_state = self.units.map_blocks(blocks, planned_states(history, self.config)[:, -1], inverse=True)
        physical_state[:, self.config.goal_state_dims] = goal
        return self.units.map_blocks(blocks, physical_state, inverse=False)[:, self.config.goal_state_dims]

    def set_collision_scene(self, scene) -> None:
        """Attach the MuJoCo scene (`feasibility.collision.MujocoScene`) the collision filter checks
        against, e.g. `MujocoScene.from_robosuite_env(env)` (a private copy of the live state) before
        each step that may plan."""
        self._collision_scene = scene

    def _filters(self):
        feasibility = self.config.feasibility
        if feasibility.collision and self._collision_scene is None and feasibility.collision_mjcf:
            self._collision_scene = MujocoScene.from_mjcf(
                feasibility.collision_mjcf,
                feasibility.collision_moving_body,
                feasibility.collision_obstacle_bodies,
                feasibility.collision_eef_site,
            )
        action_min = self.units.stat(ACTION, "min").cpu().numpy()
        action_max = self.units.stat(ACTION, "max").cpu().numpy()
        return build_filters(feasibility, action_min, action_max, self._collision_scene)

    @torch.no_grad()
    def plan(
        self, batch: dict[str, Tensor], generator: torch.Generator | None = None, noise: Tensor | None = None,
        action_prefix: Tensor | None = None,
    ) -> PlanRecord:
        """Draw `num_candidates` plans in one batch, check them, pick one per batch element, and
        record everything in physical units (`self.last_plan`). `action_prefix` (B, d, action_dim),
        normalised: the first d actions are given (real-time chunking; planners that denoise actions)."""
        feasibility = self.config.feasibility
        t_start = time.perf_counter()
        deadline = None if feasibility.latency_budget_ms is None else t_start + feasibility.latency_budget_ms / 1e3
        model = self.planning_model
        history = self._filtered_state(self._history_batch(batch))
        global_cond = model.encode(history)
        goal = self._goal_in_trajectory_units(history)
        t_encoded = time.perf_counter()
        init_trajectory = self._warm_start_init(global_cond.shape[0])
        filters = self._filters()
        resamples, denoise_s, filter_s = 0, 0.0, 0.0
        while True:
            t0 = time.perf_counter()
            prefix = {} if action_prefix is None else {"action_prefix": action_prefix}
            with inference_graph.one_plan():
                candidates = model.plan(
                    history,
                    global_cond,
                    goal=goal,
                    num_candidates=self.config.num_candidates,
                    generator=generator,
                    noise=noise,
                    init_trajectory=init_trajectory,
                    **prefix,
                )
            t1 = time.perf_counter()
            physical = self._physical(candidates)
            selection = select(CandidateBatch(*physical), self._numpy(candidates.scores), filters, feasibility, deadline)
            t2 = time.perf_counter()
            denoise_s, filter_s = denoise_s + t1 - t0, filter_s + t2 - t1
            all_feasible = all(status in ("feasible", "no_filters") for status in selection.status)
            if all_feasible or feasibility.fallback != "resample" or resamples >= feasibility.max_resamples:
                break
            resamples, noise = resamples + 1, None  # a fresh draw; the record keeps the last one

        device = candidates.actions.device
        chosen = torch.as_tensor(selection.chosen_index, device=device)
        rows = torch.arange(chosen.shape[0], device=device)
        executed = candidates.actions[rows, chosen, : self.config.n_action_steps]
        if selection.hold.any():
            hold = self.units.normalize(ACTION, torch.as_tensor(feasibility.hold_action, dtype=executed.dtype, device=device))
            executed = torch.where(torch.as_tensor(selection.hold, device=device)[:, None, None], hold, executed)
        t_end = time.perf_counter()
        self.last_plan = self._record(history, candidates, physical, selection, executed)
        self.last_plan.resamples = resamples
        self.last_plan.warm_started = init_trajectory is not None
        self.last_plan.input_corrections = self._input_corrections
        self.last_plan.timings_ms = {
            "encode": 1e3 * (t_encoded - t_start),
            "denoise": 1e3 * denoise_s,
            "filter": 1e3 * filter_s,
            "total": 1e3 * (t_end - t_start),
        }
        note_plan(self.notices, self.last_plan, self.state_guard.constant_dims, feasibility.latency_budget_ms)
        self._executed_normalised = executed
        self._chosen_states_normalised = candidates.states[rows, chosen]  # (B, H, S)
        self._chosen_trajectory = candidates.trajectories[rows, chosen]  # (B, H, D)
        self._hold = torch.as_tensor(selection.hold, device=device)
        return self.last_plan

    @staticmethod
    def _numpy(tensor: Tensor | None):
        return None if tensor is None else tensor.detach().float().cpu().numpy()

    def _physical(self, candidates: PlannedCandidates):
        """(actions, states, state_keys) of every candidate in the dataset's units."""
        blocks = split_state_blocks(self.config)
        states = self.units.map_blocks(blocks, candidates.states, inverse=True)
        actions = self.units.unnormalize(ACTION, candidates.actions)
        return self._numpy(actions), self._numpy(states), blocks

    def _record(self, history, candidates: PlannedCandidates, physical, selection, executed: Tensor) -> PlanRecord:
        actions, states, blocks = physical
        scores = self._numpy(candidates.scores)
        return PlanRecord(
            observation={key: self._numpy(self.units.unnormalize(key, history[key][:, -1])) for key, _ in blocks},
            conditioning=candidates.conditioning,
            candidate_actions=actions,
            candidate_states=states,
            state_keys=blocks,
            scores=scores,
            chosen_index=selection.chosen_index.astype(int),
            executed_actions=self._numpy(self.units.unnormalize(ACTION, executed)),
            verdicts=selection.verdicts,
            status=selection.status,
            over_budget=selection.over_budget,
            # The robot state's first (up to 3) dims are the end-effector position in our tasks.
            path_disagreement=path_disagreement(states, min(3, blocks[0][1])),
            score_disagreement=score_disagreement(scores),
        )

    def check_observation_keys(self, batch: dict[str, Tensor]) -> None:
        """An observation without a key this checkpoint plans on is refused, naming it: a robot
        observes `observation.state` and its cameras, never the `observation.environment_state` of a
        simulator, so a checkpoint trained with one cannot run on the other."""
        missing = [key for key in self._observation_keys if key not in batch]
        if missing:
            raise PolicyFeatureError(
                f"the observation has no {', '.join(f'`{k}`' for k in missing)}, which this {self.config.type} checkpoint "
                f"plans on (trained with {', '.join(sorted(self._observation_keys))}; given "
                f"{', '.join(sorted(k for k in batch if k.startswith('observation.'))) or 'nothing'}). A robot observes "
                "`observation.state` and `observation.images.<camera>` only: train on data recorded from it "
                "(lerobot-record), or map a camera of another name with --rename_map."
            )

    def check_camera_shapes(self, batch: dict[str, Tensor]) -> None:
        """A camera frame of another size than the training data's is refused, naming both, unless
        `resize_shape` is set (LeRobot's encoder then resizes every frame to it, in training and here):
        without it, a bigger frame would be center-cropped or pooled over another feature map, and
        the plan would run on features the network never saw."""
        if self.config.resize_shape is not None:
            return
        for key, feature in self.config.image_features.items():
            if key in batch and tuple(batch[key].shape[-3:]) != tuple(feature.shape):
                trained = "x".join(map(str, feature.shape[-2:]))
                raise PolicyFeatureError(
                    f"camera `{key}` gives {'x'.join(map(str, batch[key].shape[-2:]))} frames (H x W), but this "
                    f"{self.config.type} checkpoint was trained on {trained} (C x H x W {tuple(feature.shape)}); "
                    f"pass --policy.resize_shape=[{feature.shape[-2]},{feature.shape[-1]}] to resize each frame "
                    f"to the trained size, or set the camera to {trained}."
                )

    def supports_rtc(self) -> bool:
        """LeRobot's real-time chunking (`lerobot-rollout --inference.type=rtc`) needs a plan whose first
        actions can be given: a planner that denoises actions inpaints them (`diffuser`)."""
        return False

    @torch.no_grad()
    def predict_action_chunk(
        self, batch: dict[str, Tensor], inference_delay: int | None = None, prev_chunk_left_over: Tensor | None = None, **kwargs
    ) -> Tensor:
        """The chunk of `n_action_steps` (normalised) actions that the chosen plan executes.

        Real-time chunking (LeRobot's RTC engine, when `supports_rtc()`): the `inference_delay` actions
        the robot runs from the previous chunk while this plan is computed (`prev_chunk_left_over`,
        normalised, (T, action_dim), zero rows padding it to LeRobot's execution horizon) are inpainted
        as the plan's first actions, so the plan continues from what the arm actually does."""
        self.check_camera_shapes(batch)
        prefix = self._rtc_prefix(inference_delay, prev_chunk_left_over)
        self.plan(batch, generator=kwargs.get("generator"), noise=kwargs.get("noise"), action_prefix=prefix)
        return self._executed_normalised

    def _rtc_prefix(self, inference_delay: int | None, prev_chunk_left_over: Tensor | None) -> Tensor | None:
        if not inference_delay or prev_chunk_left_over is None or not self.supports_rtc():
            return None
        left_over = prev_chunk_left_over if prev_chunk_left_over.ndim == 3 else prev_chunk_left_over[None]
        real = left_over.abs().sum(dim=(0, 2)) > 0  # LeRobot pads the left-over chunk with zero rows
        length = int(real.nonzero().max()) + 1 if real.any() else 0
        steps = min(int(inference_delay), length, self.config.horizon)
        if self.config.n_obs_steps > 1 and not self._queues_hold_history():
            self.notices.note(
                "rtc_history", f"real-time chunking gives one frame per plan: the n_obs_steps={self.config.n_obs_steps} "
                "history is that frame repeated (train with --policy.n_obs_steps=1 for RTC)",
            )
        return left_over[:, :steps] if steps > 0 else None

    def _queues_hold_history(self) -> bool:
        return any(len(self._queues[key]) > 0 for key in self._observation_keys)

    @torch.no_grad()
    def select_action(self, batch: dict[str, Tensor], **kwargs) -> Tensor:
        """One action per call; replans every `n_action_steps` calls (receding horizon)."""
        batch = {key: value for key, value in batch.items() if key != ACTION}
        self.check_observation_keys(batch)
        self.check_camera_shapes(batch)
        self._queues = populate_queues(self._queues, batch)
        if len(self._queues[ACTION]) == 0:
            chunk = self.predict_action_chunk(batch, **kwargs)
            self._queues[ACTION].extend(chunk.transpose(0, 1))
        self.last_plan.executed_steps += 1
        return self._queues[ACTION].popleft()

