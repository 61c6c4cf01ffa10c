"""The plan record: what every planning step leaves behind, the planners' output.

The policy fills one per planning step and keeps the latest as `policy.last_plan`; the feasibility
filters write their verdicts into it, and the evaluation's trace, its failure rules and the Rerun
logging read it. Nothing else keeps this information in another shape. No framework imports.
"""

from dataclasses import dataclass, field

import numpy as np


@dataclass
class CandidateVerdict:
    """One filter's decision on one candidate."""

    filter_name: str
    feasible: bool
    reason: str = ""


# RGB of a candidate by its verdict, and of the chosen plan (the Rerun log and the path plots).
VERDICT_COLOURS = {True: (40, 190, 60), False: (220, 40, 40), None: (150, 150, 150)}
CHOSEN_COLOUR = (255, 200, 0)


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
    warm_started: the sampler started from the previous plan, re-noised (`--policy.warm_start`),
        not from pure noise.
    chosen_index: (B,) the candidate that runs.
    executed_actions: (B, n_action_steps, action_dim) what is sent to the robot.
    timings_ms: {"encode": ..., "denoise": ..., "filter": ..., "total": ...}.
    executed_steps: how many of `executed_actions` `select_action` has sent so far (0 right after
        planning; n_action_steps once the chunk has run).
    path_disagreement: (B,) how far apart the candidates' planned end-effector paths are: the mean
        over candidate pairs of the mean distance between their positions at the same planned step
        (state units: metres in robosuite); None with one candidate. A per-plan uncertainty.
    score_disagreement: (B,) the standard deviation of the candidates' scores (value units), None
        without scores or with one candidate.
    rejected_corrections: decision_diffuser: the control steps whose action recomputed from the
        observed state failed a feasibility filter, so the plan's own action ran instead.
    input_corrections: per observed key, the dimensions the state guard changed before the network
        saw them (a dimension constant in the training data that was observed elsewhere, or a value
        clamped to the widened training range; `policies/common/input_guard.py`); {} when none.
    action_source: "plan" (executed_actions are the chosen plan's own actions) or
        "inverse_dynamics_from_observed_state" (decision_diffuser: action j is computed at control
        step j from the observed state and the plan's state j + 1, and entry j is overwritten then;
        until it is sent it holds the action inferred from the planned pair, what it would be if
        the robot tracked the plan exactly).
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
    warm_started: bool = False
    timings_ms: dict[str, float] = field(default_factory=dict)
    executed_steps: int = 0
    action_source: str = "plan"
    input_corrections: dict[str, list[int]] = field(default_factory=dict)
    rejected_corrections: list[int] = field(default_factory=list)
    path_disagreement: np.ndarray | None = None
    score_disagreement: np.ndarray | None = None

    @property
    def num_candidates(self) -> int:
        return self.candidate_actions.shape[1]

    def candidate_verdicts(self, batch_index: int = 0) -> list[tuple[bool | None, str]]:
        """Per candidate: (feasible, reason); feasible is None when no filter checked it."""
        out = []
        verdicts = self.verdicts[batch_index] if self.verdicts else [[] for _ in range(self.num_candidates)]
        for candidate in verdicts:
            if not candidate:
                out.append((None, "unchecked"))
                continue
            rejected = [v for v in candidate if not v.feasible]
            out.append((not rejected, "; ".join(f"{v.filter_name}: {v.reason}" for v in rejected) or "feasible"))
        return out

    def candidate_colours(self, batch_index: int = 0) -> list[tuple[int, int, int]]:
        """Per candidate, the RGB of its verdict: green feasible, red rejected, grey unchecked."""
        return [VERDICT_COLOURS[ok] for ok, _ in self.candidate_verdicts(batch_index)]


def path_disagreement(candidate_states: np.ndarray, position_dims: int) -> np.ndarray | None:
    """(B, N, H, S) planned states -> (B,) mean pairwise distance of the candidates' planned
    positions (the first `position_dims` state dims), averaged over the planned steps; None for N = 1."""
    positions = np.asarray(candidate_states, dtype=np.float64)[..., :position_dims]
    n = positions.shape[1]
    if n < 2:
        return None
    distances = np.linalg.norm(positions[:, :, None] - positions[:, None, :], axis=-1).mean(axis=-1)  # (B, N, N)
    upper = np.triu_indices(n, k=1)
    return distances[:, upper[0], upper[1]].mean(axis=-1)


def score_disagreement(scores: np.ndarray | None) -> np.ndarray | None:
    """(B, N) candidate scores -> (B,) their standard deviation; None without scores or with N = 1."""
    if scores is None or np.asarray(scores).shape[1] < 2:
        return None
    return np.asarray(scores, dtype=np.float64).std(axis=1)
