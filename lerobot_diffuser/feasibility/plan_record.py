"""The plan record: what every planning step leaves behind (DESIGN.md, "The plan record").

The policy fills one per planning step and keeps the latest as `policy.last_plan`; evaluation and
the Rerun logging read it. Nothing else keeps this information in another shape.
"""

from dataclasses import dataclass, field

import numpy as np


@dataclass
class CandidateVerdict:
    """One filter's decision on one candidate."""

    filter_name: str
    feasible: bool
    reason: str = ""


@dataclass
class PlanRecord:
    """One planning step, for a batch of B environments and N candidates each, in physical units.

    observation: summary of the planner input (current robot/environment state per key, (B, dim)).
    conditioning: what the plan was conditioned on, e.g. {"target_return": 1.0, "guidance_weight": 1.2}
        or {"goal": (B, G) array}.
    candidate_actions: (B, N, H_a, action_dim) planned actions of every candidate.
    candidate_states: (B, N, H, state_dim) planned states ([observation.state, environment_state]).
    state_keys: (key, dim) of each block of `candidate_states`, in order.
    scores: (B, N) value / return estimates used for ranking, or None when the planner has none.
    verdicts: [b][n] -> the verdict of every filter that checked candidate n ([] if unchecked:
        no filters configured, or the latency budget ran out first).
    status: per batch element, "no_filters", "feasible", "fallback:least_violating" or "fallback:hold".
    over_budget: the latency budget ran out during this step.
    resamples: how many fresh draws the "resample" fallback made (the record holds the last draw).
    chosen_index: (B,) the candidate that runs.
    executed_actions: (B, n_action_steps, action_dim) what is sent to the robot.
    timings_ms: {"encode": ..., "denoise": ..., "filter": ..., "total": ...}.
    """

    observation: dict[str, np.ndarray]
    conditioning: dict
    candidate_actions: np.ndarray
    candidate_states: np.ndarray
    state_keys: list[tuple[str, int]]
    scores: np.ndarray | None
    chosen_index: np.ndarray
    executed_actions: np.ndarray
    verdicts: list[list[list[CandidateVerdict]]] = field(default_factory=list)
    status: list[str] = field(default_factory=list)
    over_budget: bool = False
    resamples: int = 0
    timings_ms: dict[str, float] = field(default_factory=dict)

    @property
    def num_candidates(self) -> int:
        return self.candidate_actions.shape[1]
