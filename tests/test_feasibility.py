"""Feasibility filters and candidate selection: planners propose, explicit checks decide."""

import numpy as np
import pytest
import torch
from policy_helpers import current_observation, policy_and_batch

from lerobot_diffuser.feasibility.config import FeasibilityConfig
from lerobot_diffuser.feasibility.filters import (
    ActionBounds,
    CandidateBatch,
    RateLimits,
    Workspace,
)

STATE_KEYS = [("observation.state", 3)]


def _batch(actions=None, states=None, horizon=6):
    actions = np.zeros((1, 2, horizon, 2)) if actions is None else actions
    states = np.zeros((1, 2, horizon, 3)) if states is None else states
    return CandidateBatch(actions, states, STATE_KEYS)


def test_action_bounds_accepts_inside_and_names_the_violation():
    actions = np.zeros((1, 2, 6, 2))
    actions[0, 1, 4, 1] = 1.5
    result = ActionBounds(low=[-1, -1], high=[1, 1], dim_names=["x", "y"]).check(_batch(actions=actions))
    assert result.feasible.tolist() == [[True, False]]
    assert result.reasons[0, 1] == "action y at step 4 = 1.5 > high 1"
    assert result.violation[0, 1] == pytest.approx(0.5) and result.violation[0, 0] == 0


def test_workspace_box_on_planned_positions():
    states = np.zeros((1, 2, 6, 3))
    states[0, 1, 2, 2] = -0.3
    result = Workspace(low=[-1, -1, -0.1], high=[1, 1, 1]).check(_batch(states=states))
    assert result.feasible.tolist() == [[True, False]]
    assert "planned position state[2] at step 2 = -0.3 < low -0.1" == result.reasons[0, 1]


def test_rate_limits_on_actions_velocity_and_acceleration():
    smooth = np.linspace(0, 0.5, 6)[:, None].repeat(3, 1)  # 0.1 per step on each of 3 dims
    jumpy = smooth.copy()
    jumpy[3:] += 0.4  # one jump at step 2->3
    states = np.stack([smooth, jumpy])[None]
    velocity = RateLimits(max_state_velocity=0.3, state_dims=[0, 1, 2]).check(_batch(states=states))
    assert velocity.feasible.tolist() == [[True, False]]
    assert "planned speed at step 2" in velocity.reasons[0, 1]
    acceleration = RateLimits(max_state_acceleration=0.3).check(_batch(states=states))
    assert acceleration.feasible.tolist() == [[True, False]]
    assert "planned acceleration" in acceleration.reasons[0, 1]
    actions = np.zeros((1, 2, 6, 2))
    actions[0, 1, 5] = [0.0, 0.9]
    jerk = RateLimits(max_action_delta=0.5).check(_batch(actions=actions))
    assert jerk.feasible.tolist() == [[True, False]]
    assert "action change at step 4->5 = 0.9 > 0.5" == jerk.reasons[0, 1]


def test_feasibility_config_rejects_incomplete_settings():
    with pytest.raises(ValueError, match="hold_action"):
        FeasibilityConfig(fallback="hold")
    with pytest.raises(ValueError, match="expected one of"):
        FeasibilityConfig(fallback="pray")
    with pytest.raises(ValueError, match="workspace_low and workspace_high"):
        FeasibilityConfig(workspace_low=[0, 0, 0])


def _plan(policy, batch, seed=0):
    policy.eval()
    observation = current_observation(batch)
    torch.manual_seed(seed)
    chunk = policy.predict_action_chunk(observation)
    return chunk, policy.last_plan


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_permissive_filters_change_nothing(policy_type, pusht_state_dataset):
    plain, batch, *_ = policy_and_batch(policy_type, pusht_state_dataset, batch_size=2, num_candidates=4)
    chunk, record = _plan(plain, batch)
    assert record.status == ["no_filters", "no_filters"]
    filtered, *_ = policy_and_batch(policy_type, pusht_state_dataset, batch_size=2, num_candidates=4)
    filtered.load_state_dict(plain.state_dict())
    filtered.config.feasibility = FeasibilityConfig(
        action_bounds=True, action_bounds_margin=100.0, max_state_velocity=1e6, workspace_low=[-1e6] * 2,
        workspace_high=[1e6] * 2, workspace_dims=[0, 1],
    )
    filtered_chunk, filtered_record = _plan(filtered, batch)
    assert torch.equal(chunk, filtered_chunk)
    assert filtered_record.status == ["feasible", "feasible"]
    assert [v.filter_name for v in filtered_record.verdicts[0][0]] == ["action_bounds", "rate_limits", "workspace"]


def test_no_feasible_candidate_falls_back_and_says_so(pusht_state_dataset):
    policy, batch, *_ = policy_and_batch("diffuser", pusht_state_dataset, batch_size=2, num_candidates=4)
    # A workspace no plan can satisfy: the agent would have to stay within 1 px of (0, 0).
    policy.config.feasibility = FeasibilityConfig(workspace_low=[0, 0], workspace_high=[1, 1], workspace_dims=[0, 1])
    _, record = _plan(policy, batch)
    assert record.status == ["fallback:least_violating"] * 2
    assert all(not v[0].feasible and "planned position" in v[0].reason for v in record.verdicts[0])
    violations = [max(0, -record.candidate_states[0, n, :, :2].min(), record.candidate_states[0, n, :, :2].max() - 1) for n in range(4)]
    assert record.chosen_index[0] == int(np.argmin(violations))
    assert policy.notices.said[-1] == (
        "diffuser: no candidate plan passed the feasibility filters; ran the least-violating fallback (--policy.feasibility.fallback)"
    )

    policy.config.feasibility = FeasibilityConfig(
        workspace_low=[0, 0], workspace_high=[1, 1], workspace_dims=[0, 1], fallback="hold", hold_action=[7.0, 9.0]
    )
    _, record = _plan(policy, batch)
    assert record.status == ["fallback:hold"] * 2
    np.testing.assert_allclose(record.executed_actions, np.broadcast_to([7.0, 9.0], (2, 4, 2)), atol=1e-3)

    policy.config.feasibility = FeasibilityConfig(
        workspace_low=[0, 0], workspace_high=[1, 1], workspace_dims=[0, 1], fallback="resample", max_resamples=2
    )
    _, record = _plan(policy, batch)
    assert record.resamples == 2 and record.status == ["fallback:least_violating"] * 2


def test_latency_budget_selects_among_what_was_checked(pusht_state_dataset):
    policy, batch, *_ = policy_and_batch("diffuser", pusht_state_dataset, batch_size=1, num_candidates=8)
    policy.config.feasibility = FeasibilityConfig(max_state_velocity=1e6, latency_budget_ms=0.0, check_group_size=2)
    _, record = _plan(policy, batch)
    assert record.over_budget
    checked = [len(v) > 0 for v in record.verdicts[0]]
    assert checked == [True, True] + [False] * 6  # the first group is always checked
    assert record.chosen_index[0] in (0, 1)
    assert policy.notices.said[-1].startswith("diffuser: a plan ran out of its latency budget of 0 ms (took ")


def test_a_new_filter_is_one_registered_class(monkeypatch):
    """build_filters runs every registered filter that its settings turn on, in registration order."""
    from lerobot_diffuser.feasibility import filters
    from lerobot_diffuser.feasibility.config import FeasibilityConfig
    from lerobot_diffuser.feasibility.selection import build_filters

    assert [f.name for f in filters.FILTERS] == ["action_bounds", "rate_limits", "workspace", "collision"]
    monkeypatch.setattr(filters, "FILTERS", list(filters.FILTERS))

    @filters.register_filter
    class GripperClosed(filters.FeasibilityFilter):
        name = "gripper_closed"

        def check(self, candidates):
            feasible = candidates.actions[..., -1].max(axis=-1) <= 0
            return filters.FilterResult(feasible, (~feasible).astype(float), np.where(feasible, "", "gripper opens"))

        @classmethod
        def from_config(cls, config, action_min, action_max, scene=None):
            return cls()

    built = build_filters(FeasibilityConfig(action_bounds=True), np.zeros(2), np.ones(2))
    assert [f.name for f in built] == ["action_bounds", "gripper_closed"]


def test_action_bounds_given_without_the_filter_are_refused():
    """Bounds that would not be applied: the run would check less than it was asked to."""
    with pytest.raises(ValueError, match=r"apply only with --policy.feasibility.action_bounds=true"):
        FeasibilityConfig(action_low=[-1.0, -1.0], action_high=[1.0, 1.0])
    FeasibilityConfig(action_bounds=True, action_low=[-1.0, -1.0], action_high=[1.0, 1.0])
