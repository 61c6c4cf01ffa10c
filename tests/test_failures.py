"""Each failure rule gives its label on a constructed trace (the rules: evaluation/failures.py)."""

import numpy as np
import pytest

from lerobot_diffuser.evaluation.config import FailureRulesConfig
from lerobot_diffuser.evaluation.failures import EpisodeContext, failed, label_episode
from lerobot_diffuser.evaluation.report import episode_summary


def _row(step, x=0.0, *, planned=False, collision=False, success=False, **plan):
    row = {
        "policy": "p", "perturbation": "none", "seed": 0, "step": step, "state": [x, 0.0, 0.9],
        "env_state": [0.1, 0.0, 0.85, -0.04, 0.0, 0.86], "action": [0.0, 0.0, 0.0, 1.0], "reward": -0.01,
        "collision": collision, "success": success, "error": "", "planned": planned,
        "plan_latency_ms": 10.0 if planned else float("nan"), "n_candidates": 4, "status": "no_filters",
        "over_budget": False, "resamples": 0, "filtered": False, "candidate_feasible": [], "candidate_reasons": [],
        "chosen_verdicts": [], "plan_positions": [], "plan_env_states": [],
    }
    row.update(plan)
    return row


def _plan(step, xs, **extra):
    return dict(planned=True, plan_positions=[[x, 0.0, 0.9] for x in xs], **extra)


def _label(rows, **ctx):
    summary = episode_summary(rows)
    assert failed(summary)
    rules = {name: ctx.pop(name) for name in ("latency_budget_ms", "tracking_tolerance") if name in ctx}
    return label_episode(summary, rows, EpisodeContext(**ctx, rules=FailureRulesConfig(**rules)))


def test_timeout_with_followed_plans_is_planning():
    rows = [_row(0, 0.0, **_plan(0, [0.0, 0.01, 0.02, 0.03])), *[_row(t, 0.01 * t) for t in range(1, 4)]]
    label, evidence = _label(rows)
    assert label == "planning" and "timed out after 4 steps" in evidence


def test_all_candidates_infeasible_is_planning_with_the_reason():
    rows = [
        _row(0, **_plan(0, [0.0, 0.0], status="fallback:least_violating", filtered=True,
                        candidate_reasons=["collision: contact at step 3"] * 4, candidate_feasible=[False] * 4)),
        _row(1),
    ]
    label, evidence = _label(rows)
    assert label == "planning"
    assert "none of the 4 candidates was feasible" in evidence and "collision: contact at step 3" in evidence


def test_collision_while_the_chosen_plan_passed_the_filter_and_was_followed_is_dynamics():
    verdicts = [["collision", True, "clear"]]
    rows = [_row(0, 0.0, **_plan(0, [0.0, 0.01, 0.02], chosen_verdicts=verdicts, filtered=True)),
            _row(1, 0.01), _row(2, 0.02, collision=True)]
    label, evidence = _label(rows)
    assert label == "dynamics" and "passed the collision filter" in evidence


def test_collision_after_leaving_the_plan_is_control():
    rows = [_row(0, 0.0, **_plan(0, [0.0, 0.01, 0.02], chosen_verdicts=[["collision", True, "clear"]])),
            _row(1, 0.05), _row(2, 0.10, collision=True)]
    label, evidence = _label(rows)
    assert label == "control" and "off the plan" in evidence


def test_unchecked_plan_into_contact_is_planning():
    rows = [_row(0, 0.0, **_plan(0, [0.0, 0.01, 0.02])), _row(1, 0.01), _row(2, 0.02, collision=True, success=True)]
    label, evidence = _label(rows)  # reached the target, but through the obstacle: a failed episode
    assert label == "planning" and "led into contact unchecked" in evidence


def test_over_budget_is_timing():
    rows = [_row(0, **_plan(0, [0.0], over_budget=True, plan_latency_ms=130.0)), _row(1)]
    label, evidence = _label(rows)
    assert label == "timing" and "130 ms" in evidence
    rows = [_row(0, **_plan(0, [0.0], plan_latency_ms=90.0)), _row(1)]
    assert _label(rows, latency_budget_ms=50.0)[0] == "timing"


def test_an_exception_is_evaluation():
    rows = [_row(0), {**_row(1), "error": "Traceback (most recent call last):\nRuntimeError: the env broke"}]
    label, evidence = _label(rows)
    assert label == "evaluation" and "RuntimeError: the env broke" in evidence


def test_state_outside_the_training_range_is_data_coverage():
    rows = [_row(0, 0.0), _row(1, 0.5)]
    label, evidence = _label(rows, state_range=(np.array([-0.2, -0.2, 0.8]), np.array([0.2, 0.2, 1.0])))
    assert label == "data_coverage" and "observation.state[0] = 0.500" in evidence


def test_plan_that_moves_the_static_scene_is_representation():
    drifting = [[0.1, 0.0, 0.85, -0.04 + 0.1 * k, 0.0, 0.86] for k in range(3)]
    rows = [_row(0, **_plan(0, [0.0, 0.0, 0.0], plan_env_states=drifting)), _row(1), _row(2)]
    assert _label(rows)[0] == "representation"


def test_observation_perturbation_that_breaks_a_clean_success_is_perception():
    rows = [_row(0), _row(1)]
    assert _label(rows, perturbation_observation_only=True, clean_twin_succeeded=True)[0] == "perception"
    assert _label(rows, perturbation_observation_only=True, clean_twin_succeeded=False)[0] == "planning"


@pytest.mark.parametrize("success,collision,expected", [(True, False, False), (False, False, True), (True, True, True)])
def test_what_counts_as_failed(success, collision, expected):
    assert failed(episode_summary([_row(0, success=success, collision=collision)])) is expected


def test_a_new_rule_is_one_registered_class(monkeypatch):
    from lerobot_diffuser.evaluation import failures

    monkeypatch.setattr(failures, "RULES", list(failures.RULES))

    @failures.failure_rule
    class Everything:  # registered last: never reached while TimedOut decides every episode before it
        def __call__(self, summary, rows, ctx):
            return "evaluation", "never"

    failures.RULES.insert(0, failures.RULES.pop())  # and first, it decides
    rows = [_row(0, 0.0), _row(1, 0.0)]
    assert _label(rows) == ("evaluation", "never")
