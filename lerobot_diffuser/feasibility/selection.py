"""Candidate selection: run the filters within the latency budget, rank the feasible, fall back.

`build_filters` turns a `FeasibilityConfig` into filter objects; `select` decides, per batch
element, which candidate runs and why, and returns the verdicts for the plan record.
"""

import time
from dataclasses import dataclass

import numpy as np

from lerobot_diffuser.feasibility import collision  # noqa: F401  (registers the collision filter, after filters.py's)
from lerobot_diffuser.feasibility.config import FeasibilityConfig
from lerobot_diffuser.feasibility import filters as registry
from lerobot_diffuser.feasibility.filters import CandidateBatch, FeasibilityFilter
from lerobot_diffuser.plan_record import CandidateVerdict


def build_filters(config: FeasibilityConfig, action_min: np.ndarray, action_max: np.ndarray, scene=None) -> list[FeasibilityFilter]:
    """Every registered filter (`filters.register_filter`) that `config` turns on, in registration order."""
    built = (filter_class.from_config(config, action_min, action_max, scene) for filter_class in registry.FILTERS)
    return [f for f in built if f is not None]


@dataclass
class Selection:
    chosen_index: np.ndarray  # (B,)
    verdicts: list[list[list[CandidateVerdict]]]  # [b][n] -> one verdict per filter ([] if unchecked)
    status: list[str]  # per b: "feasible", "fallback:least_violating", "fallback:hold", "no_filters"
    over_budget: bool
    feasible: np.ndarray  # (B, N) bool; False for unchecked candidates
    hold: np.ndarray  # (B,) bool: execute the hold action instead of a candidate


def select(
    candidates: CandidateBatch,
    scores: np.ndarray | None,
    filters: list[FeasibilityFilter],
    config: FeasibilityConfig,
    deadline: float | None = None,
) -> Selection:
    """Check candidates group by group until the deadline (time.perf_counter() seconds), then choose."""
    batch, num = candidates.shape
    order_score = scores if scores is not None else -np.arange(num, dtype=np.float64)[None].repeat(batch, 0)
    if not filters:
        chosen = order_score.argmax(axis=1)
        return Selection(chosen, [[[] for _ in range(num)] for _ in range(batch)], ["no_filters"] * batch, False,
                         np.ones((batch, num), bool), np.zeros(batch, bool))

    checked = np.zeros(num, bool)
    feasible = np.zeros((batch, num), bool)
    failed = np.zeros((batch, num))
    violation = np.zeros((batch, num))
    verdicts = [[[] for _ in range(num)] for _ in range(batch)]
    over_budget = False
    for start in range(0, num, config.check_group_size):
        if start > 0 and deadline is not None and time.perf_counter() > deadline:
            over_budget = True
            break
        group = np.arange(start, min(num, start + config.check_group_size))
        subset = candidates.subset(group)
        group_ok = np.ones((batch, len(group)), bool)
        for flt in filters:
            result = flt.check(subset)
            group_ok &= result.feasible
            failed[:, group] += ~result.feasible
            violation[:, group] += result.violation
            for b in range(batch):
                for j, n in enumerate(group):
                    verdicts[b][n].append(CandidateVerdict(flt.name, bool(result.feasible[b, j]), result.reasons[b, j]))
        feasible[:, group] = group_ok
        checked[group] = True
    if deadline is not None and time.perf_counter() > deadline:
        over_budget = True

    chosen = np.zeros(batch, dtype=int)
    status, hold = [], np.zeros(batch, bool)
    for b in range(batch):
        if feasible[b].any():
            chosen[b] = int(np.argmax(np.where(feasible[b], order_score[b], -np.inf)))
            status.append("feasible")
            continue
        # Fewest failed filters, then smallest total violation, among the checked candidates.
        key = np.where(checked, failed[b] * 1e12 + violation[b], np.inf)
        chosen[b] = int(np.argmin(key))
        hold[b] = config.fallback == "hold"
        status.append("fallback:hold" if hold[b] else "fallback:least_violating")
    return Selection(chosen, verdicts, status, over_budget, feasible, hold)
