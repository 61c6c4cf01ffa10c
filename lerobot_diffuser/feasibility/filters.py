"""Feasibility filters: each checks a batch of candidate plans, in physical units, in one call.

A filter returns a `FilterResult`: which of the B x N candidates it accepts, by how much each
violates it (0 when accepted; used by the least-violating fallback) and a reason per rejection.
Filters are vectorised over candidates and steps with NumPy (the collision filter, in
`collision.py`, calls MuJoCo). They compose: `selection.select` runs them in order and ANDs them.

A filter is one class registered with `@register_filter`: its `from_config` builds it from the
`--policy.feasibility.*` settings (None when they leave it off), and `selection.build_filters` runs
every registered filter that is on, in registration order. A new filter is that class (and its
settings in `FeasibilityConfig`).
"""

import abc
from dataclasses import dataclass

import numpy as np


@dataclass
class CandidateBatch:
    """Candidates of one planning step in physical units.

    actions: (B, N, Ha, action_dim); states: (B, N, H, state_dim), step 0 = now;
    state_keys: (key, dim) blocks of the state, e.g. [("observation.state", 8), ...].
    """

    actions: np.ndarray
    states: np.ndarray
    state_keys: list[tuple[str, int]]

    @property
    def shape(self) -> tuple[int, int]:
        return self.actions.shape[:2]

    def subset(self, candidate_indices: np.ndarray) -> "CandidateBatch":
        return CandidateBatch(self.actions[:, candidate_indices], self.states[:, candidate_indices], self.state_keys)


@dataclass
class FilterResult:
    feasible: np.ndarray  # (B, N) bool
    violation: np.ndarray  # (B, N) float, 0 where feasible
    reasons: np.ndarray  # (B, N) object: "" where feasible


class FeasibilityFilter(abc.ABC):
    name: str = "filter"

    @abc.abstractmethod
    def check(self, candidates: CandidateBatch) -> FilterResult:
        """Verdicts for every candidate of the batch."""

    @classmethod
    def from_config(cls, config, action_min: np.ndarray, action_max: np.ndarray, scene=None) -> "FeasibilityFilter | None":
        """This filter as `config` (a FeasibilityConfig) sets it, or None when it is off."""
        return None


FILTERS: list[type[FeasibilityFilter]] = []


def register_filter(filter_class: type[FeasibilityFilter]) -> type[FeasibilityFilter]:
    """Add a filter to the ones `selection.build_filters` considers, after those registered before it."""
    FILTERS.append(filter_class)
    return filter_class


def _box_violation(values: np.ndarray, low: np.ndarray, high: np.ndarray, what: str, dim_names) -> FilterResult:
    """values (B, N, T, D) against [low, high] per dim: worst excess per candidate and where it is."""
    excess = np.maximum(low - values, 0.0) + np.maximum(values - high, 0.0)  # (B, N, T, D)
    flat = excess.reshape(*excess.shape[:2], -1)
    worst = flat.max(axis=-1)
    where = flat.argmax(axis=-1)
    feasible = worst <= 0.0
    reasons = np.full(feasible.shape, "", dtype=object)
    steps, dims = np.divmod(where, values.shape[-1])
    for b, n in zip(*np.nonzero(~feasible), strict=True):
        t, d = steps[b, n], dims[b, n]
        value = values[b, n, t, d]
        bound = f"< low {low[d]:.4g}" if value < low[d] else f"> high {high[d]:.4g}"
        reasons[b, n] = f"{what} {dim_names[d]} at step {t} = {value:.4g} {bound}"
    return FilterResult(feasible, np.where(feasible, 0.0, worst), reasons)


@register_filter
class ActionBounds(FeasibilityFilter):
    """Every planned action inside [low, high] per dimension (default: the dataset's min / max)."""

    name = "action_bounds"

    @classmethod
    def from_config(cls, config, action_min, action_max, scene=None):
        if not config.action_bounds:
            return None
        span = action_max - action_min
        low = np.asarray(config.action_low) if config.action_low is not None else action_min - config.action_bounds_margin * span
        high = np.asarray(config.action_high) if config.action_high is not None else action_max + config.action_bounds_margin * span
        return cls(low, high)

    def __init__(self, low, high, dim_names=None):
        self.low, self.high = np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)
        self.dim_names = dim_names or [f"dim {i}" for i in range(len(self.low))]

    def check(self, candidates: CandidateBatch) -> FilterResult:
        return _box_violation(candidates.actions, self.low, self.high, "action", self.dim_names)


@register_filter
class RateLimits(FeasibilityFilter):
    """Per-step change limits: of actions, and of planned states (velocity and acceleration).

    max_action_delta: |a_{k+1} - a_k| per dim (scalar or per dim), or None.
    max_state_velocity: |s_{k+1} - s_k| over `state_dims` (Euclidean norm per step), or None.
    max_state_acceleration: |s_{k+2} - 2 s_{k+1} + s_k| over `state_dims` (norm), or None.
    Units are the dataset's, per control step.
    """

    name = "rate_limits"

    @classmethod
    def from_config(cls, config, action_min, action_max, scene=None):
        limits = (config.max_action_delta, config.max_state_velocity, config.max_state_acceleration)
        if all(limit is None for limit in limits):
            return None
        return cls(*limits, config.rate_state_dims)

    def __init__(self, max_action_delta=None, max_state_velocity=None, max_state_acceleration=None, state_dims=(0, 1, 2)):
        self.max_action_delta = None if max_action_delta is None else np.asarray(max_action_delta, dtype=np.float64)
        self.max_state_velocity = max_state_velocity
        self.max_state_acceleration = max_state_acceleration
        self.state_dims = list(state_dims)

    def check(self, candidates: CandidateBatch) -> FilterResult:
        shape = candidates.shape
        violation = np.zeros(shape)
        reasons = np.full(shape, "", dtype=object)

        def add(excess_per_step: np.ndarray, describe) -> None:
            """excess_per_step (B, N, T): how far each step is over its limit."""
            worst = excess_per_step.max(axis=-1)
            step = excess_per_step.argmax(axis=-1)
            for b, n in zip(*np.nonzero((worst > 0) & (worst > violation)), strict=True):
                reasons[b, n] = describe(b, n, step[b, n])
            np.maximum(violation, worst, out=violation)

        if self.max_action_delta is not None and candidates.actions.shape[2] > 1:
            delta = np.abs(np.diff(candidates.actions, axis=2))  # (B, N, T-1, A)
            over = (delta - self.max_action_delta).max(axis=-1)
            add(over, lambda b, n, k: f"action change at step {k}->{k + 1} = {delta[b, n, k].max():.4g} > {self.max_action_delta.max():.4g}")
        states = candidates.states[..., self.state_dims]
        if self.max_state_velocity is not None:
            speed = np.linalg.norm(np.diff(states, axis=2), axis=-1)  # (B, N, H-1)
            add(speed - self.max_state_velocity, lambda b, n, k: f"planned speed at step {k} = {speed[b, n, k]:.4g} > {self.max_state_velocity:.4g} per step")
        if self.max_state_acceleration is not None and states.shape[2] > 2:
            accel = np.linalg.norm(np.diff(states, n=2, axis=2), axis=-1)
            add(accel - self.max_state_acceleration, lambda b, n, k: f"planned acceleration at step {k} = {accel[b, n, k]:.4g} > {self.max_state_acceleration:.4g} per step^2")
        feasible = violation <= 0
        return FilterResult(feasible, np.where(feasible, 0.0, violation), reasons)


@register_filter
class Workspace(FeasibilityFilter):
    """Planned end-effector positions (state dims `dims`) inside an axis-aligned box."""

    name = "workspace"

    @classmethod
    def from_config(cls, config, action_min, action_max, scene=None):
        if config.workspace_low is None:
            return None
        return cls(config.workspace_low, config.workspace_high, config.workspace_dims)

    def __init__(self, low, high, dims=(0, 1, 2)):
        self.low, self.high = np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)
        self.dims = list(dims)
        if not len(self.low) == len(self.high) == len(self.dims):
            raise ValueError(
                f"workspace low {list(self.low)}, high {list(self.high)} and dims {self.dims} must have one entry per dim."
            )

    def check(self, candidates: CandidateBatch) -> FilterResult:
        names = [f"state[{d}]" for d in self.dims]
        return _box_violation(candidates.states[..., self.dims], self.low, self.high, "planned position", names)
