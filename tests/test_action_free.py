"""Episodes recorded without actions: the labeller marks them (`--action_free_episodes`), the planners'
state diffusion learns from every frame and their action losses (Decision Diffuser's inverse dynamics,
Diffuser's action channels) only from the frames whose action was recorded."""

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch
from cli_helpers import run_cli, run_in_process, train_args
from policy_helpers import policy_and_batch

from lerobot_diffuser.returns import ACTION_VALIDITY_FEATURE
from lerobot_diffuser.returns.label import LabelReturnsConfig, ReturnLabellingError, label_returns
from lerobot_diffuser.returns.specs import DatasetReward

ACTION_FREE = [1]


def _label(source: Path, out: Path, action_free: list[int] | None):
    return label_returns(LabelReturnsConfig(
        repo_id="local/pusht_scripted_raw", root=str(source), output_repo_id="local/pusht_scripted", output_root=str(out),
        reward=DatasetReward(), action_free_episodes=action_free,
    ), progress=False)


@pytest.fixture(scope="module")
def marked(pusht_state_dataset, tmp_path_factory) -> Path:
    """The PuSHT state collection (3 episodes) labelled with episode 1 marked as recorded without actions."""
    out = tmp_path_factory.mktemp("action_free") / "marked"
    _label(pusht_state_dataset.parent / f"{pusht_state_dataset.name}_raw", out, ACTION_FREE)
    return out


def _frames(root: Path) -> pd.DataFrame:
    return pd.concat([pd.read_parquet(path) for path in sorted((root / "data").glob("*/*.parquet"))])


def test_the_labeller_marks_the_action_free_episodes_and_takes_action_stats_from_the_others(marked, pusht_state_dataset):
    frames = _frames(marked)
    has_action = np.asarray(frames[ACTION_VALIDITY_FEATURE].tolist(), dtype=float).ravel()
    assert set(has_action[frames["episode_index"].to_numpy() == 1]) == {0.0}
    assert set(has_action[frames["episode_index"].to_numpy() != 1]) == {1.0}
    recorded = np.stack(frames["action"][frames["episode_index"] != 1].to_numpy())
    stats = json.loads((marked / "meta" / "stats.json").read_text())
    assert np.allclose(stats["action"]["min"], recorded.min(axis=0)) and np.allclose(stats["action"]["max"], recorded.max(axis=0))
    assert np.allclose(stats["action"]["mean"], recorded.mean(axis=0), atol=1e-5)
    returns = json.loads((marked / "meta" / "returns.json").read_text())
    assert returns["action_validity"] == {"feature": ACTION_VALIDITY_FEATURE, "action_free_episodes": ACTION_FREE}
    assert ACTION_VALIDITY_FEATURE not in json.loads((pusht_state_dataset / "meta" / "info.json").read_text())["features"]


def test_bad_action_free_episodes_are_refused_with_the_fix(pusht_state_dataset, tmp_path):
    raw = pusht_state_dataset.parent / f"{pusht_state_dataset.name}_raw"
    with pytest.raises(ReturnLabellingError, match=r"has no episode \[7\] \(its episodes are 0 to 2\)"):
        _label(raw, tmp_path / "a", [1, 7])
    with pytest.raises(ReturnLabellingError, match="names every episode"):
        _label(raw, tmp_path / "b", [0, 1, 2])
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def _loss(policy, batch) -> dict:
    torch.manual_seed(0)  # the same noise and timesteps for every batch compared
    return policy.model.compute_loss(batch)[1]


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_the_action_loss_skips_frames_without_actions_and_the_states_train_on_all(policy_type, marked):
    policy, batch, *_ = policy_and_batch(policy_type, marked, batch_size=64)
    assert policy.config.action_validity_feature == ACTION_VALIDITY_FEATURE
    assert ACTION_VALIDITY_FEATURE not in policy.config.input_features  # never asked of an env or a robot
    recorded = batch[ACTION_VALIDITY_FEATURE].reshape(64, -1)
    assert recorded.shape[1] == policy.config.horizon  # one flag per action of the window
    action_free = ~(recorded > 0.5).any(dim=1)  # samples of episode 1 (none of its actions recorded)
    assert 0 < action_free.sum() < 64

    def changed(key: str, rows) -> dict:
        other = {k: v.clone() if isinstance(v, torch.Tensor) else v for k, v in batch.items()}
        other[key][rows] = other[key][rows] + 3.0
        return _loss(policy, other)

    base = _loss(policy, batch)
    action_loss = "inverse_dynamics_loss" if policy_type == "decision_diffuser" else "diffusion_loss"
    # Placeholder actions of the action-free frames: no loss sees them.
    assert changed("action", action_free)[action_loss] == pytest.approx(base[action_loss], rel=1e-6)
    # Actions of recorded frames are learned from.
    assert changed("action", ~action_free)[action_loss] != pytest.approx(base[action_loss], rel=1e-3)
    # The states of the action-free frames are learned from (the planner sees every episode).
    assert changed("observation.state", action_free)["diffusion_loss"] != pytest.approx(base["diffusion_loss"], rel=1e-3)


def test_lerobot_train_on_a_marked_dataset_and_a_missing_validity_column(marked, pusht_state_dataset, tmp_path):
    run_cli("lerobot-train", *train_args("decision_diffuser", marked, tmp_path / "marked", 2))
    config = json.loads((tmp_path / "marked" / "checkpoints" / "last" / "pretrained_model" / "config.json").read_text())
    assert ACTION_VALIDITY_FEATURE in config["condition_features"] and ACTION_VALIDITY_FEATURE not in config["input_features"]

    result = run_in_process("lerobot-train", *train_args(
        "diffuser", pusht_state_dataset, tmp_path / "unmarked", 2, f"--policy.action_validity_key={ACTION_VALIDITY_FEATURE}"))
    assert result.returncode == 2, result.stderr[-3000:]
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith(f"error: --policy.action_validity_key={ACTION_VALIDITY_FEATURE}: the dataset has no such column")
    assert "lerobot-diffuser-label-returns --action_free_episodes=[...]" in last
    assert "Traceback" not in result.stderr


def test_a_camera_dataset_with_action_free_episodes_trains_and_records_the_mask(pusht_image_dataset, tmp_path):
    # The masking is per frame and does not look at the observation: the same labeller flag and the same
    # `lerobot-train` command serve a camera dataset (frames recorded by cameras and encoders, no actions).
    marked = tmp_path / "marked"
    _label(pusht_image_dataset.parent / f"{pusht_image_dataset.name}_raw", marked, ACTION_FREE)
    frames = _frames(marked)
    assert set(np.asarray(frames[ACTION_VALIDITY_FEATURE].tolist(), dtype=float).ravel()[frames["episode_index"].to_numpy() == 1]) == {0.0}
    run_cli("lerobot-train", *train_args("decision_diffuser", marked, tmp_path / "train", 2))
    config = json.loads((tmp_path / "train" / "checkpoints" / "last" / "pretrained_model" / "config.json").read_text())
    assert ACTION_VALIDITY_FEATURE in config["condition_features"] and ACTION_VALIDITY_FEATURE not in config["input_features"]
    assert any(key.startswith("observation.image") for key in config["input_features"])
