"""The evaluation trace (`episodes.parquet`): one row per control step, its columns defined here once.

The harness writes rows with `step_row` and `plan_fields`; the failure rules (`failures.py`) and
the report (`report.py`) read them by these names; `report.md` lists them with their units. Columns
marked planning-only hold the plan record of that step and their empty value on steps that did not
plan; JSON columns hold nested lists as JSON text (parquet keeps them as strings).
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Column:
    name: str
    unit: str
    meaning: str
    planning_only: bool = False
    empty: object = None  # the value on steps that did not plan (planning-only columns)
    json: bool = False


NAN = float("nan")
COLUMNS = (
    Column("policy", "", "the row's name in --policies"),
    Column("perturbation", "", "the perturbation's name, e.g. obs_noise=0.02"),
    Column("seed", "", "the env seed of the episode"),
    Column("step", "control steps", "the step within the episode, from 0"),
    Column("state", "state units (metres, quaternion, gripper)", "observation.state before the step, as the env gave it"),
    Column("env_state", "state units", "observation.environment_state before the step (target, obstacle)"),
    Column("action", "action units", "the action the env executed (after any action_delay)"),
    Column("reward", "reward units", "the env's reward for the step"),
    Column("collision", "", "the env reported a collision at this step (None: the env has no such signal)"),
    Column("success", "", "the env's is_success after the step"),
    Column("error", "", "the traceback when an exception ended the episode, else empty"),
    Column("scene", "", "the static scene at step 0 (target, obstacle geometry), JSON", json=True),
    Column("planned", "", "the policy planned at this step"),
    Column("plan_latency_ms", "ms", "wall time of the policy call that planned", planning_only=True, empty=NAN),
    Column("n_candidates", "", "candidates drawn", planning_only=True, empty=0),
    Column("chosen_index", "", "the candidate that ran", planning_only=True, empty=-1),
    Column("scores", "value units", "each candidate's score", planning_only=True, empty=[]),
    Column("status", "", "no_filters, feasible, fallback:least_violating or fallback:hold", planning_only=True, empty=""),
    Column("over_budget", "", "the latency budget ran out while planning", planning_only=True, empty=False),
    Column("resamples", "", "fresh draws of the resample fallback", planning_only=True, empty=0),
    Column("warm_started", "", "the plan continued the previous one", planning_only=True, empty=False),
    Column("filtered", "", "some filter checked the candidates", planning_only=True, empty=False),
    Column("candidate_feasible", "", "per candidate: passed every filter (None: unchecked)", planning_only=True, empty=[]),
    Column("candidate_reasons", "", "per candidate: why it was rejected", planning_only=True, empty=[]),
    Column("chosen_verdicts", "", "[filter, feasible, reason] of the chosen candidate", planning_only=True, empty="[]", json=True),
    Column("candidate_positions", "metres", "every candidate's planned end-effector path", planning_only=True, empty="[]", json=True),
    Column("plan_positions", "metres", "the chosen plan's end-effector path", planning_only=True, empty="[]", json=True),
    Column("plan_env_states", "state units", "the chosen plan's environment state", planning_only=True, empty="[]", json=True),
    Column("timings_ms", "ms", "encode, denoise, filter and total time of the plan", planning_only=True, empty="{}", json=True),
    Column("input_corrections", "", "observed dims the state guard changed, per key", planning_only=True, empty="{}", json=True),
    Column("path_disagreement", "metres", "mean pairwise distance of the candidates' planned paths", planning_only=True, empty=NAN),
    Column("score_disagreement", "value units", "std of the candidates' scores", planning_only=True, empty=NAN),
    Column("episode_wall_s", "s", "the episode's wall time (reset, policy, env, traces, Rerun)"),
)
BY_NAME = {column.name: column for column in COLUMNS}
JSON_COLUMNS = tuple(column.name for column in COLUMNS if column.json)
EMPTY_PLAN_FIELDS = {c.name: c.empty for c in COLUMNS if c.planning_only and c.name != "plan_latency_ms"}


def jsonable(value):
    if isinstance(value, dict):
        return {k: jsonable(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


def step_row(policy: str, perturbation_name: str, seed: int, step: int, observation: dict, action, reward, info) -> dict:
    """The columns every step has (the plan's are `plan_fields`)."""
    collision = info.get("collision")
    return {
        "policy": policy,
        "perturbation": perturbation_name,
        "seed": int(seed),
        "step": int(step),
        "state": np.asarray(observation.get("agent_pos", []), dtype=float).tolist(),
        "env_state": np.asarray(observation.get("environment_state", []), dtype=float).tolist(),
        "action": [] if action is None else np.asarray(action, dtype=float).tolist(),
        "reward": float(reward),
        "collision": None if collision is None else bool(collision),
        "success": bool(info.get("is_success", False)),
        "error": "",
    }


def _first(values) -> float:
    return NAN if values is None else float(np.asarray(values).reshape(-1)[0])


def plan_fields(record) -> dict:
    """The plan record's columns for the trace (their empty values on steps that did not plan)."""
    if record is None:
        return dict(EMPTY_PLAN_FIELDS)
    chosen = int(record.chosen_index[0])
    verdicts = record.candidate_verdicts()
    states = np.asarray(record.candidate_states[0], dtype=float)
    position_dims = min(3, record.state_keys[0][1])
    env_block = None
    offset = 0
    for key, dim in record.state_keys:
        if key.endswith("environment_state"):
            env_block = (offset, offset + dim)
        offset += dim
    return {
        "n_candidates": int(record.num_candidates),
        "chosen_index": chosen,
        "scores": [] if record.scores is None else np.asarray(record.scores[0], dtype=float).tolist(),
        "status": record.status[0] if record.status else "no_filters",
        "over_budget": bool(record.over_budget),
        "resamples": int(record.resamples),
        "warm_started": bool(record.warm_started),
        "filtered": bool(record.verdicts and any(record.verdicts[0])),
        "candidate_feasible": [ok for ok, _ in verdicts],
        "candidate_reasons": [reason for _, reason in verdicts],
        "chosen_verdicts": json.dumps(
            [[v.filter_name, bool(v.feasible), v.reason] for v in (record.verdicts[0][chosen] if record.verdicts else [])]
        ),
        "candidate_positions": json.dumps(np.round(states[..., :position_dims], 5).tolist()),
        "plan_positions": json.dumps(np.round(states[chosen, :, :position_dims], 5).tolist()),
        "plan_env_states": json.dumps([] if env_block is None else np.round(states[chosen, :, env_block[0]:env_block[1]], 5).tolist()),
        "timings_ms": json.dumps(record.timings_ms),
        "input_corrections": json.dumps(record.input_corrections),
        "path_disagreement": _first(record.path_disagreement),
        "score_disagreement": _first(record.score_disagreement),
    }


def glossary() -> list[str]:
    """The columns as a markdown table, for report.md."""
    lines = ["| column | unit | meaning |", "|---|---|---|"]
    for c in COLUMNS:
        lines.append(f"| `{c.name}` | {c.unit} | {c.meaning}{' (planning steps only)' if c.planning_only else ''} |")
    return lines
