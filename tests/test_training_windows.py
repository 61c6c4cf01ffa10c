"""What `lerobot-train` loads per training sample for a planner (LeRobot issue 2794 fixed here).

Built through LeRobot's own `make_dataset(TrainPipelineConfig)`, the call `lerobot-train` makes.
"""

import pytest
import torch
from lerobot.configs.default import DatasetConfig
from lerobot.configs.train import TrainPipelineConfig
from lerobot.datasets import factory
from lerobot.policies.diffusion.configuration_diffusion import DiffusionConfig
from policy_helpers import REPO_ID, make_config, policy_and_batch

import lerobot_diffuser  # noqa: F401  (installs the per-feature windows, as LeRobot's plugin discovery does)

H, O = 8, 2  # policy_helpers.TINY: horizon 8, n_obs_steps 2


def train_sample_at(root, policy_config, index: int) -> dict:
    cfg = TrainPipelineConfig(dataset=DatasetConfig(repo_id=REPO_ID, root=str(root)), policy=policy_config)
    return factory.make_dataset(cfg)[index]


def train_sample(root, policy_config) -> dict:
    return train_sample_at(root, policy_config, 5)


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_a_planner_loads_camera_history_full_state_window_and_current_labels(pusht_image_dataset, policy_type):
    sample = train_sample(pusht_image_dataset, make_config(policy_type))
    assert sample["observation.image"].shape[0] == O  # not H + O - 1: the encoder reads the history only
    assert sample["observation.state"].shape[0] == H + O - 1
    assert sample["action"].shape[0] == H
    assert sample["observation.return_to_go"].numel() == 1  # the current frame, unwindowed
    assert sample["observation.episode_return"].numel() == 1
    assert "observation.image_is_pad" in sample and "observation.return_to_go_is_pad" not in sample


def test_a_planner_loads_the_environment_state_over_its_whole_window(pusht_state_dataset):
    sample = train_sample(pusht_state_dataset, make_config("decision_diffuser"))
    assert sample["observation.environment_state"].shape[0] == H + O - 1
    assert sample["observation.episode_return"].numel() == 1


def test_other_policies_keep_lerobots_windows(pusht_image_dataset):
    config = DiffusionConfig(device="cpu", horizon=8, n_obs_steps=2, n_action_steps=4, pretrained_backbone_weights=None)
    sample = train_sample(pusht_image_dataset, config)
    assert sample["observation.image"].shape[0] == O
    assert sample["observation.return_to_go"].shape[0] == O  # LeRobot windows every observation key


def test_the_current_label_is_the_one_a_full_window_gives_at_the_current_frame(pusht_image_dataset):
    sample = train_sample(pusht_image_dataset, make_config("decision_diffuser"))
    legacy = train_sample(pusht_image_dataset, DiffusionConfig(device="cpu", horizon=8, n_obs_steps=2, n_action_steps=4))
    torch.testing.assert_close(sample["observation.return_to_go"], legacy["observation.return_to_go"][O - 1])
    torch.testing.assert_close(sample["observation.image"], legacy["observation.image"])


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_the_losses_read_a_windowed_and_an_unwindowed_label_alike(pusht_image_dataset, policy_type):
    policy, batch, *_ = policy_and_batch(policy_type, pusht_image_dataset)
    assert batch["observation.return_to_go"].numel() == batch["action"].shape[0]
    labels = ("observation.return_to_go", "observation.episode_return")
    torch.manual_seed(0)
    loss, _ = policy.forward(batch)
    for shape in [(-1, O + H - 1), (-1, O + H - 1, 1)]:  # LeRobot's windows: a scalar or a (1,) per frame
        windowed = {**batch, **{key: batch[key].reshape(-1, 1, 1).expand(-1, O + H - 1, 1).reshape(shape) for key in labels}}
        torch.manual_seed(0)
        loss_windowed, _ = policy.forward(windowed)
        torch.testing.assert_close(loss, loss_windowed)


@pytest.mark.parametrize("dataset", ["pusht_image_dataset", "pusht_state_dataset"])
def test_one_column_queries_give_lerobots_own_samples(dataset, request, monkeypatch):
    """compat/dataset_queries.py reads a planner's window one column at a time; the samples are
    LeRobot's, bit for bit, and the one-column path is the one that ran."""
    from lerobot_diffuser.compat import dataset_queries

    root = request.getfixturevalue(dataset)
    monkeypatch.setattr(dataset_queries, "QUERY_COUNTS", {"one_column": 0, "fallback": 0})
    fast = [train_sample_at(root, make_config("decision_diffuser"), i) for i in (0, 5, 23, 40)]
    assert dataset_queries.QUERY_COUNTS == {"one_column": 4, "fallback": 0}
    # LeRobot's own query: the same windows as a plain dict, which is not marked as a planner's.
    monkeypatch.setattr(dataset_queries, "PlannerWindows", type("Unused", (), {}))
    shipped = [train_sample_at(root, make_config("decision_diffuser"), i) for i in (0, 5, 23, 40)]
    assert dataset_queries.QUERY_COUNTS["one_column"] == 4
    for a, b in zip(fast, shipped):
        assert a.keys() == b.keys()
        for key in a:
            if isinstance(a[key], torch.Tensor):
                assert torch.equal(a[key], b[key]), key
            else:
                assert a[key] == b[key], key


def test_other_policies_keep_lerobots_query_unless_they_opt_in(pusht_state_dataset, monkeypatch):
    from lerobot_diffuser.compat import dataset_queries

    config = DiffusionConfig(device="cpu", horizon=8, n_obs_steps=2, n_action_steps=4, pretrained_backbone_weights=None)
    monkeypatch.setattr(dataset_queries, "QUERY_COUNTS", {"one_column": 0, "fallback": 0})
    monkeypatch.delenv(dataset_queries.OPT_IN, raising=False)
    shipped = train_sample_at(pusht_state_dataset, config, 7)
    assert dataset_queries.QUERY_COUNTS["one_column"] == 0
    monkeypatch.setenv(dataset_queries.OPT_IN, "1")
    opted_in = train_sample_at(pusht_state_dataset, config, 7)
    assert dataset_queries.QUERY_COUNTS == {"one_column": 1, "fallback": 0}
    for key in shipped:
        if isinstance(shipped[key], torch.Tensor):
            assert torch.equal(shipped[key], opted_in[key]), key
