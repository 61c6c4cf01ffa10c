"""Failure labels: one primary label per failed episode, chosen by rules over its trace
(`evaluation/trace.py`), with thresholds from `--failure.*` (`FailureRulesConfig`, defined once).

An episode *fails* when it does not succeed, or when it collides (on ObstacleReach touching the
obstacle breaks the task's one constraint even if the target is reached). The rules run in this
order and the first that matches gives the label and its evidence:

1. evaluation      an exception in the policy or the env ended the episode (evidence: the error).
2. timing          a plan ran over its latency budget: the policy's own
                   (`feasibility.latency_budget_ms`, the plan record's `over_budget`) or the
                   harness's `--failure.latency_budget_ms`.
3. perception      the perturbation changes only what the policy perceives (obs_noise,
                   distractor) and the same policy on the same seed without it neither failed.
4. planning        at some planning step no candidate passed the feasibility filters (a fallback
                   ran): the planner proposed nothing executable.
5. collided episodes, looking at the plan in force at the first collision:
   control         the observed position had left that plan by more than
                   `--failure.tracking_tolerance` before the contact (the plan was not followed);
   dynamics        the plan passed the collision filter and was followed, yet the robot touched
                   the obstacle (the filter's model of the motion missed the contact);
   planning        otherwise: the chosen plan (or, for a policy without plans, its actions) led
                   into contact unchecked.
6. episodes that timed out without a collision:
   data_coverage   the robot state left the training data's range (min / max from the
                   checkpoint's normaliser, widened by `--failure.data_range_margin` x range);
   representation  the chosen plan's environment state (target, obstacle) drifted more than
                   `--failure.representation_tolerance` from the observed one: the plan lives in a
                   different scene;
   control         some plan was left by more than the tracking tolerance;
   planning        otherwise: the plans never got the robot to the goal in time.

A rule is one class registered with `@failure_rule`: rules run in the order they are registered
and the first that returns `(label, evidence)` decides. A new rule is one class here.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from lerobot_diffuser.evaluation.config import FailureRulesConfig

LABELS = ("perception", "representation", "dynamics", "planning", "control", "data_coverage", "timing", "evaluation")


@dataclass
class EpisodeContext:
    perturbation_observation_only: bool = False
    clean_twin_succeeded: bool = False  # same policy, same seed, no perturbation: succeeded without collision
    state_range: tuple[np.ndarray, np.ndarray] | None = None
    policy_latency_budget_ms: float | None = None
    rules: FailureRulesConfig = field(default_factory=FailureRulesConfig)


Verdict = tuple[str, str] | None
RULES: list[Callable[[dict, list[dict], EpisodeContext], Verdict]] = []


def failure_rule(rule_class):
    """Register a rule (a class whose instances are called with (summary, rows, ctx)) after the others."""
    RULES.append(rule_class())
    return rule_class


def failed(summary: dict) -> bool:
    return bool(summary["error"]) or not summary["success"] or bool(summary["collided"])


def _plan_rows(rows: list[dict]) -> list[dict]:
    return [r for r in rows if r["planned"]]


def _tracking_error(rows: list[dict], plan_row: dict, until_step: int) -> tuple[float, int]:
    """Largest distance between observed positions and the plan's, from the plan's step to `until_step`."""
    planned = np.asarray(plan_row.get("plan_positions") or [], dtype=float)
    if planned.size == 0:
        return 0.0, plan_row["step"]
    worst, worst_step = 0.0, plan_row["step"]
    for row in rows:
        k = row["step"] - plan_row["step"]
        # k = 0 is the observation the plan started from (perception's business, not tracking)
        if k < 1 or row["step"] > until_step or k >= len(planned):
            continue
        position = np.asarray(row["state"][: planned.shape[1]], dtype=float)
        error = float(np.linalg.norm(position - planned[k]))
        if error > worst:
            worst, worst_step = error, row["step"]
    return worst, worst_step


def _plan_in_force(rows: list[dict], step: int) -> dict | None:
    plans = [r for r in _plan_rows(rows) if r["step"] <= step]
    return plans[-1] if plans else None


@failure_rule
class EpisodeError:
    def __call__(self, summary, rows, ctx) -> Verdict:
        if not summary["error"]:
            return None
        last_line = summary["error"].strip().splitlines()[-1] if summary["error"].strip() else "unknown error"
        return "evaluation", f"exception at step {summary['length']}: {last_line}"


@failure_rule
class OverLatencyBudget:
    def __call__(self, summary, rows, ctx) -> Verdict:
        budgets = [b for b in (ctx.rules.latency_budget_ms, ctx.policy_latency_budget_ms) if b is not None]
        for row in _plan_rows(rows):
            if row.get("over_budget") or (budgets and row["plan_latency_ms"] > min(budgets)):
                budget = f"budget {min(budgets):.0f} ms" if budgets else "its latency budget"
                return "timing", f"the plan at step {row['step']} took {row['plan_latency_ms']:.0f} ms ({budget})"
        return None


@failure_rule
class PerceivedOnly:
    def __call__(self, summary, rows, ctx) -> Verdict:
        if ctx.perturbation_observation_only and ctx.clean_twin_succeeded:
            return "perception", "the same policy succeeds on this seed without the perturbation, which only changes what it observes"
        return None


@failure_rule
class NoFeasibleCandidate:
    def __call__(self, summary, rows, ctx) -> Verdict:
        for row in _plan_rows(rows):
            if str(row.get("status", "")).startswith("fallback"):
                reasons = [r for r in (row.get("candidate_reasons") or []) if r and r != "feasible"]
                # most frequent reason, ties broken by the text so that a replay writes the same evidence
                common = min(set(reasons), key=lambda r: (-reasons.count(r), r)) if reasons else "every filter verdict negative"
                return "planning", (
                    f"at step {row['step']} none of the {row['n_candidates']} candidates was feasible "
                    f"({row['status']}; most common reason: {common})"
                )
        return None


@failure_rule
class Collision:
    """A collided episode, by the plan in force at the first contact: control, dynamics or planning."""

    def __call__(self, summary, rows, ctx) -> Verdict:
        if not summary["collided"]:
            return None
        tolerance = ctx.rules.tracking_tolerance
        first = summary["first_collision_step"]
        plan = _plan_in_force(rows, first)
        if plan is None:
            return "planning", f"collision at step {first}: the policy's actions led into contact (it records no plans)"
        error, error_step = _tracking_error(rows, plan, first)
        if error > tolerance:
            return "control", (
                f"before the collision at step {first} the robot was {100 * error:.1f} cm off the plan made at "
                f"step {plan['step']} (step {error_step}; tolerance {100 * tolerance:.1f} cm)"
            )
        verdicts = plan.get("chosen_verdicts") or []
        collision_ok = [v for v in verdicts if v[0] == "collision"]
        if collision_ok and all(v[1] for v in collision_ok):
            return "dynamics", (
                f"collision at step {first} although the plan made at step {plan['step']} passed the collision "
                "filter and was followed"
            )
        return "planning", f"collision at step {first}: the plan made at step {plan['step']} led into contact unchecked"


@failure_rule
class OutsideTrainingData:
    def __call__(self, summary, rows, ctx) -> Verdict:
        if ctx.state_range is None:
            return None
        low, high = (np.asarray(v, dtype=float) for v in ctx.state_range)
        margin = ctx.rules.data_range_margin * np.maximum(high - low, 1e-6)
        for row in rows:
            state = np.asarray(row["state"], dtype=float)[: len(low)]
            outside = np.flatnonzero((state < low - margin) | (state > high + margin))
            if len(outside):
                d = int(outside[0])
                return "data_coverage", (
                    f"at step {row['step']} observation.state[{d}] = {state[d]:.3f}, outside the training data's "
                    f"range [{low[d]:.3f}, {high[d]:.3f}]"
                )
        return None


@failure_rule
class SceneDrift:
    def __call__(self, summary, rows, ctx) -> Verdict:
        tolerance = ctx.rules.representation_tolerance
        for row in _plan_rows(rows):
            planned_env = np.asarray(row.get("plan_env_states") or [], dtype=float)
            if planned_env.size and row.get("env_state") is not None:
                observed = np.asarray(row["env_state"], dtype=float)[: planned_env.shape[1]]
                drift = float(np.abs(planned_env - observed).max())
                if drift > tolerance:
                    return "representation", (
                        f"the plan made at step {row['step']} moves the static scene (environment state) by "
                        f"{drift:.3f} (tolerance {tolerance})"
                    )
        return None


@failure_rule
class PlanNotFollowed:
    def __call__(self, summary, rows, ctx) -> Verdict:
        plans = _plan_rows(rows)
        tolerance = ctx.rules.tracking_tolerance
        for i, row in enumerate(plans):
            following = plans[i + 1] if i + 1 < len(plans) else None
            # Only the part of a plan that ran before the next plan counts.
            until = following["step"] - 1 if following is not None else rows[-1]["step"]
            error, error_step = _tracking_error(rows, row, until)
            if error > tolerance:
                return "control", (
                    f"the robot was {100 * error:.1f} cm off the plan made at step {row['step']} (step {error_step}; "
                    f"tolerance {100 * tolerance:.1f} cm)"
                )
        return None


@failure_rule
class TimedOut:
    def __call__(self, summary, rows, ctx) -> Verdict:
        what = "its plans" if _plan_rows(rows) else "its actions"
        return "planning", f"timed out after {summary['length']} steps without success: {what} never reached the goal"


def label_episode(summary: dict, rows: list[dict], ctx: EpisodeContext) -> tuple[str, str]:
    """(label, evidence) for a failed episode; rows are its steps in order."""
    for rule in RULES:
        verdict = rule(summary, rows, ctx)
        if verdict is not None:
            return verdict
    raise AssertionError("the last rule (TimedOut) always decides")
