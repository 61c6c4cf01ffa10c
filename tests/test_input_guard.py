"""A state dimension that never varies in the data (ObstacleReach's obstacle x and z) must not turn
a perturbation into a 1e6 input: the planners see its training value, clamp the rest to the
training range, and say in the plan record what they changed."""

import logging
from pathlib import Path

import numpy as np
import pytest
import torch
from lerobot.datasets import LeRobotDataset, LeRobotDatasetMetadata
from lerobot.policies.factory import make_policy, make_pre_post_processors
from lerobot.utils.constants import ACTION, OBS_ENV_STATE, OBS_STATE
from policy_helpers import make_config

from lerobot_diffuser.returns import EPISODE_RETURN_FEATURE

REPO_ID = "local/constant_dim"
CONSTANT = 0.86  # the obstacle's height in ObstacleReach: the same in every episode


@pytest.fixture(scope="module")
def constant_dim_dataset(tmp_path_factory) -> Path:
    """Robot state (3), environment state (2: a target that varies, an obstacle height that does not), action (2)."""
    root = tmp_path_factory.mktemp("data") / "constant_dim"
    vector = lambda n: {"dtype": "float32", "shape": (n,), "names": None}  # noqa: E731
    # With a return label, as lerobot-diffuser-label-returns writes it, for Decision Diffuser to condition on.
    features = {OBS_STATE: vector(3), OBS_ENV_STATE: vector(2), ACTION: vector(2), EPISODE_RETURN_FEATURE: vector(1)}
    dataset = LeRobotDataset.create(REPO_ID, fps=10, features=features, root=root, use_videos=False)
    rng = np.random.default_rng(0)
    for episode in range(3):
        target = rng.uniform(-0.2, 0.2)
        position = rng.uniform(-0.1, 0.1, size=3)
        for _ in range(20):
            step = rng.uniform(-0.01, 0.01, size=2)
            position[:2] += step
            dataset.add_frame({
                OBS_STATE: position.astype(np.float32),
                OBS_ENV_STATE: np.array([target, CONSTANT], np.float32),
                ACTION: step.astype(np.float32),
                EPISODE_RETURN_FEATURE: np.array([episode / 2], np.float32),
                "task": "reach",
            })
        dataset.save_episode()
    dataset.finalize()
    return root


def _policy(policy_type, root, **overrides):
    config = make_config(policy_type, **overrides)
    meta = LeRobotDatasetMetadata(REPO_ID, root=root)
    policy = make_policy(config, ds_meta=meta).eval()
    preprocessor, _ = make_pre_post_processors(config, dataset_stats=meta.stats)
    return policy, preprocessor


def _observation(env_state, state=(0.0, 0.0, 0.0)):
    return {OBS_STATE: torch.tensor([state], dtype=torch.float32), OBS_ENV_STATE: torch.tensor([env_state], dtype=torch.float32)}


def _plan(policy, batch):
    policy.reset()
    return policy.plan(batch, generator=torch.Generator().manual_seed(0))


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_a_perturbed_constant_dimension_changes_nothing(policy_type, constant_dim_dataset, caplog):
    with caplog.at_level(logging.WARNING):
        policy, preprocessor = _policy(policy_type, constant_dim_dataset)
    assert f"{OBS_ENV_STATE} dims [1] have no range in the training data" in caplog.text

    clean = preprocessor(_observation([0.05, CONSTANT]))
    perturbed = preprocessor(_observation([0.05, CONSTANT + 0.02]))
    # LeRobot's normaliser on its own: a 2 cm change on a constant dimension is a ~4e6 input.
    assert perturbed[OBS_ENV_STATE][0, 1].abs() > 1e5

    guarded, changed = policy.state_guard.apply(perturbed)
    assert torch.isfinite(guarded[OBS_ENV_STATE]).all() and guarded[OBS_ENV_STATE].abs().max() <= 2.0
    assert changed == {OBS_ENV_STATE: [1]}

    expected, record = _plan(policy, clean), _plan(policy, perturbed)
    np.testing.assert_allclose(record.candidate_states, expected.candidate_states, atol=1e-5)
    np.testing.assert_allclose(record.candidate_actions, expected.candidate_actions, atol=1e-5)
    assert expected.input_corrections == {} and record.input_corrections == {OBS_ENV_STATE: [1]}
    # An operator hears it on the console, once (policy.notices: operator_notices.py).
    assert policy.notices.said == [
        f"{policy_type}: {OBS_ENV_STATE} dims [1] were constant in the training data and are observed elsewhere; "
        "the planner sees their training value"
    ]


def test_far_out_of_range_states_are_clamped_and_recorded(constant_dim_dataset):
    policy, preprocessor = _policy("diffuser", constant_dim_dataset, state_clamp_margin=0.5)
    far = preprocessor(_observation([5.0, CONSTANT], state=(3.0, 0.0, 0.0)))  # metres outside the data
    guarded, changed = policy.state_guard.apply(far)
    assert changed == {OBS_STATE: [0], OBS_ENV_STATE: [0]}
    # Clamped to the training range widened by half of it on each side: 2.0 in MIN_MAX units.
    assert guarded[OBS_STATE][0, 0].item() == pytest.approx(2.0) and guarded[OBS_ENV_STATE][0, 0].item() == pytest.approx(2.0)
    assert _plan(policy, far).input_corrections == {OBS_STATE: [0], OBS_ENV_STATE: [0]}
    assert [m.split(" observed")[0] for m in policy.notices.said] == [f"diffuser: {OBS_ENV_STATE} dims [0]", f"diffuser: {OBS_STATE} dims [0]"]

    unclamped, _ = _policy("diffuser", constant_dim_dataset, state_clamp_margin=None)
    guarded, changed = unclamped.state_guard.apply(far)
    assert changed == {} and guarded[OBS_STATE][0, 0].item() > 2.0


def test_the_guard_survives_save_and_load(constant_dim_dataset, tmp_path):
    policy, preprocessor = _policy("decision_diffuser", constant_dim_dataset)
    policy.save_pretrained(tmp_path)
    loaded = type(policy).from_pretrained(tmp_path).eval()  # as lerobot-eval loads it: no dataset stats passed
    assert loaded.state_guard.constant_dims(OBS_ENV_STATE) == [1]
    perturbed = preprocessor(_observation([0.05, CONSTANT - 0.3]))
    assert _plan(loaded, perturbed).input_corrections == {OBS_ENV_STATE: [1]}


def test_a_policy_without_dataset_stats_is_not_guarded():
    """Random-weight policies (benchmarks) have no stats to guard with: inputs pass unchanged."""
    from lerobot.configs import FeatureType, PolicyFeature

    config = make_config("diffuser")
    config.input_features = {OBS_STATE: PolicyFeature(type=FeatureType.STATE, shape=(3,))}
    config.output_features = {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(2,))}
    from lerobot_diffuser.policies.diffuser.modeling_diffuser import DiffuserPolicy

    policy = DiffuserPolicy(config)
    batch = {OBS_STATE: torch.tensor([[5.0, -7.0, 0.5]])}
    guarded, changed = policy.state_guard.apply(batch)
    assert changed == {} and torch.equal(guarded[OBS_STATE], batch[OBS_STATE])


def test_bad_guard_settings_are_refused():
    with pytest.raises(ValueError, match="constant_state_floor"):
        make_config("diffuser", constant_state_floor=-1.0)
    with pytest.raises(ValueError, match="state_clamp_margin"):
        make_config("diffuser", state_clamp_margin=-0.1)
