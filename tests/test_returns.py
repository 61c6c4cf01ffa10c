"""Return labelling on tiny real LeRobotDatasets: what `lerobot-diffuser-label-returns` promises."""

import hashlib
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from cli_helpers import run_in_process
from lerobot.datasets import LeRobotDataset
from lerobot.utils.constants import ACTION, OBS_STATE, REWARD, SUCCESS

from lerobot_diffuser.returns import (
    EPISODE_RETURN_FEATURE,
    EPISODE_RETURN_KEY,
    LABELLED_REWARD_KEY,
    RETURN_TO_GO_KEY,
    load_return_metadata,
)
from lerobot_diffuser.returns.label import (
    LabelReturnsConfig,
    discounted_return_to_go,
    label_returns,
)
from lerobot_diffuser.returns.specs import (
    CompositeReward,
    DatasetReward,
    EpisodeFrames,
    MissingColumnError,
    ReturnLabellingError,
    SparseSuccessReward,
)

COLLISION = "next.collision"
SCALAR = {"dtype": "float32", "shape": (1,), "names": None}


def make_dataset(root: Path, rewards: list[list[float]], success=None, collision=None, with_reward=True):
    """A state-only LeRobotDataset with one episode per list in `rewards` (rewards[e][t])."""
    features = {
        OBS_STATE: {"dtype": "float32", "shape": (3,), "names": None},
        ACTION: {"dtype": "float32", "shape": (2,), "names": None},
    }
    if with_reward:
        features[REWARD] = SCALAR
    if success is not None:
        features[SUCCESS] = {"dtype": "bool", "shape": (1,), "names": None}
    if collision is not None:
        features[COLLISION] = {"dtype": "bool", "shape": (1,), "names": None}
    dataset = LeRobotDataset.create("local/source", fps=10, features=features, root=root, use_videos=False)
    rng = np.random.default_rng(0)
    for e, episode_rewards in enumerate(rewards):
        for t, reward in enumerate(episode_rewards):
            frame = {
                OBS_STATE: rng.normal(size=3).astype(np.float32),
                ACTION: rng.normal(size=2).astype(np.float32),
                "task": "reach",
            }
            if with_reward:
                frame[REWARD] = np.array([reward], dtype=np.float32)
            if success is not None:
                frame[SUCCESS] = np.array([success[e][t]], dtype=bool)
            if collision is not None:
                frame[COLLISION] = np.array([collision[e][t]], dtype=bool)
            dataset.add_frame(frame)
        dataset.save_episode()
    dataset.finalize()
    return root


def label(source: Path, output: Path, reward, discount=0.99, overwrite=False):
    cfg = LabelReturnsConfig(
        repo_id="local/source", root=str(source), output_repo_id="local/labelled", output_root=str(output),
        reward=reward, discount=discount, overwrite=overwrite,
    )
    return label_returns(cfg, progress=False)


def tree_digest(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(root.rglob("*")) if p.is_file()}


def column(dataset: LeRobotDataset, key: str) -> np.ndarray:
    return np.asarray(dataset.hf_dataset.with_format("numpy")[key], dtype=np.float64).reshape(-1)


REWARDS = [[1.0, 0.0, 2.0, -1.0], [0.5, 0.5, 0.5]]


@pytest.fixture(scope="module")
def source(tmp_path_factory) -> Path:
    return make_dataset(tmp_path_factory.mktemp("src") / "source", REWARDS)


def test_return_to_go_matches_hand_computation():
    rewards = np.array([1.0, 0.0, 2.0, -1.0])
    # R_t = r_t + gamma * R_{t+1}, by hand
    np.testing.assert_allclose(discounted_return_to_go(rewards, 0.5), [1.375, 0.75, 1.5, -1.0])
    np.testing.assert_allclose(discounted_return_to_go(rewards, 1.0), [2.0, 1.0, 1.0, -1.0])
    long_episode = np.random.default_rng(0).normal(size=5000)  # no gamma^-t blow-up on long episodes
    expected, running = np.empty_like(long_episode), 0.0
    for t in range(len(long_episode) - 1, -1, -1):
        running = long_episode[t] + 0.99 * running
        expected[t] = running
    np.testing.assert_allclose(discounted_return_to_go(long_episode, 0.99), expected, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("discount", [0.5, 1.0])
def test_labelled_dataset_loads_with_columns_stats_and_metadata(source, tmp_path, discount):
    before = tree_digest(source)
    result = label(source, tmp_path / "out", DatasetReward(), discount=discount)
    assert tree_digest(source) == before, "the source dataset was modified"

    raw = np.concatenate([discounted_return_to_go(np.array(r), discount) for r in REWARDS])
    labelled = LeRobotDataset("local/labelled", root=tmp_path / "out")
    np.testing.assert_allclose(column(labelled, LABELLED_REWARD_KEY), np.concatenate(REWARDS))
    np.testing.assert_allclose(column(labelled, RETURN_TO_GO_KEY), (raw - raw.min()) / (raw.max() - raw.min()), atol=1e-6)
    original = LeRobotDataset("local/source", root=source)
    for key in [OBS_STATE, ACTION, REWARD, "episode_index", "frame_index", "index"]:
        np.testing.assert_array_equal(
            np.asarray(labelled.hf_dataset.with_format("numpy")[key]),
            np.asarray(original.hf_dataset.with_format("numpy")[key]),
        )
    item = labelled[2]  # LeRobot hands shape-(1,) features out as 0-d tensors, like next.reward
    assert item[RETURN_TO_GO_KEY].shape == item[REWARD].shape == item[LABELLED_REWARD_KEY].shape
    assert item[RETURN_TO_GO_KEY].item() == pytest.approx(column(labelled, RETURN_TO_GO_KEY)[2])
    for key in (RETURN_TO_GO_KEY, LABELLED_REWARD_KEY):
        assert labelled.meta.features[key]["dtype"] == "float32"
        assert key in labelled.meta.stats
    assert labelled.meta.stats[RETURN_TO_GO_KEY]["min"][0] == 0.0
    assert labelled.meta.stats[RETURN_TO_GO_KEY]["max"][0] == pytest.approx(1.0)
    assert labelled.meta.stats[LABELLED_REWARD_KEY]["count"][0] == 7
    np.testing.assert_array_equal(labelled.meta.stats[OBS_STATE]["mean"], original.meta.stats[OBS_STATE]["mean"])

    metadata = load_return_metadata(tmp_path / "out")
    assert metadata == result.metadata | {"episode_returns": {0: 2.0, 1: 1.5}}
    assert metadata["return_key"] == RETURN_TO_GO_KEY and metadata["reward_key"] == LABELLED_REWARD_KEY
    assert metadata["reward_spec"] == {"type": "dataset", "reward_key": REWARD}
    assert metadata["discount"] == discount
    # the episode-level condition: the same at every frame of an episode, 1.0 for the best episode (return 2.0)
    np.testing.assert_allclose(column(labelled, EPISODE_RETURN_FEATURE), [1.0] * 4 + [0.0] * 3)
    assert metadata["episode_return_feature"] == EPISODE_RETURN_FEATURE
    assert metadata["episode_return_normalisation"] | {"formula": None} == {
        "method": "min_max", "range": [0.0, 1.0], "raw_min": 1.5, "raw_max": 2.0, "formula": None}
    assert labelled.meta.stats[EPISODE_RETURN_FEATURE]["max"][0] == pytest.approx(1.0)
    assert metadata["normalisation"]["range"] == [0.0, 1.0]
    assert metadata["normalisation"]["raw_min"] == pytest.approx(raw.min())
    assert metadata["normalisation"]["raw_max"] == pytest.approx(raw.max())
    assert list(labelled.meta.episodes[EPISODE_RETURN_KEY]) == [2.0, 1.5]
    card = (tmp_path / "out" / "README.md").read_text()
    assert card.startswith("---\n") and "return-to-go" in card and '"type": "dataset"' in card
    assert f"**Discount:** {discount}" in card
    assert load_return_metadata(source) is None


def test_image_dataset_keeps_its_images(tmp_path):
    camera = "observation.images.cam"
    features = {
        OBS_STATE: {"dtype": "float32", "shape": (2,), "names": None},
        ACTION: {"dtype": "float32", "shape": (2,), "names": None},
        camera: {"dtype": "image", "shape": (8, 8, 3), "names": ["height", "width", "channels"]},
        REWARD: SCALAR,
    }
    dataset = LeRobotDataset.create("local/source", fps=10, features=features, root=tmp_path / "source", use_videos=False)
    for t in range(4):
        dataset.add_frame({
            OBS_STATE: np.zeros(2, np.float32), ACTION: np.zeros(2, np.float32), "task": "reach",
            camera: np.full((8, 8, 3), 40 * t, np.uint8), REWARD: np.array([t], np.float32),
        })
    dataset.save_episode()
    dataset.finalize()
    before = tree_digest(tmp_path / "source")
    label(tmp_path / "source", tmp_path / "out", DatasetReward(), discount=1.0)
    assert tree_digest(tmp_path / "source") == before
    labelled = LeRobotDataset("local/labelled", root=tmp_path / "out")
    assert labelled[3][camera].mean().item() == pytest.approx(120 / 255, abs=1e-6)
    assert labelled[3][RETURN_TO_GO_KEY].item() == 0.0 and labelled[0][RETURN_TO_GO_KEY].item() == 1.0
    assert camera in labelled.meta.stats


def test_composite_terms_add_up():
    spec = CompositeReward(success_bonus=2.0, time_penalty=0.1, collision_penalty=0.5, dataset_reward_weight=3.0)
    frames = EpisodeFrames(
        0,
        {COLLISION: np.array([0.0, 1.0, 0.0]), REWARD: np.array([0.5, 0.0, 1.0])},
        success=np.array([0.0, 0.0, 1.0]),
    )
    np.testing.assert_allclose(spec.episode_rewards(frames), [-0.1 + 1.5, -0.1 - 0.5, 2.0 - 0.1 + 3.0])
    assert set(CompositeReward(collision_penalty=0.0).frame_keys()) == set()
    np.testing.assert_allclose(SparseSuccessReward(success_bonus=2.0).episode_rewards(frames), [0, 0, 2.0])


def test_composite_on_a_dataset_with_success_and_collision_flags(tmp_path):
    success = [[False, False, True], [False, False]]
    collision = [[False, True, False], [True, True]]
    source = make_dataset(tmp_path / "source", [[0.0] * 3, [0.0] * 2], success=success, collision=collision)
    label(source, tmp_path / "out", CompositeReward(success_bonus=1.0, time_penalty=0.01, collision_penalty=0.5), 0.9)
    expected = [-0.01, -0.51, 0.99, -0.51, -0.51]
    labelled = LeRobotDataset("local/labelled", root=tmp_path / "out")
    np.testing.assert_allclose(column(labelled, LABELLED_REWARD_KEY), expected, atol=1e-6)
    assert load_return_metadata(tmp_path / "out")["episode_returns"] == pytest.approx({0: 0.47, 1: -1.02})


def test_success_from_episode_column_and_from_explicit_list(tmp_path):
    source = make_dataset(tmp_path / "source", [[0.0] * 3, [0.0] * 2, [0.0] * 2])
    label(source, tmp_path / "explicit", SparseSuccessReward(success_bonus=1.0, successful_episodes=[1]), 1.0)
    assert column(LeRobotDataset("x", root=tmp_path / "explicit"), LABELLED_REWARD_KEY).tolist() == [0, 0, 0, 0, 1, 0, 0]

    # an episode-level flag written into meta/episodes, e.g. by a collector that knows the outcome
    episodes_file = next((source / "meta/episodes").glob("*/*.parquet"))
    episodes = pd.read_parquet(episodes_file)
    episodes["success"] = [True, False, True]
    episodes.to_parquet(episodes_file)
    result = label(source, tmp_path / "from_meta", SparseSuccessReward(success_bonus=1.0), 1.0)
    assert column(LeRobotDataset("x", root=tmp_path / "from_meta"), LABELLED_REWARD_KEY).tolist() == [0, 0, 1, 0, 0, 0, 1]
    assert "meta/episodes" in result.metadata["success_source"]


@pytest.mark.parametrize(
    ("reward", "discount", "message"),
    [
        (DatasetReward(), 0.0, "--discount=0.0: expected a discount in (0, 1]"),
        (DatasetReward(), 1.5, "--discount=1.5: expected a discount in (0, 1]"),
        (DatasetReward(), float("nan"), "expected a discount in (0, 1]"),
        (CompositeReward(success_bonus=0.0), 0.99, f"needs the per-frame column '{COLLISION}'"),
        (CompositeReward(success_bonus=0.0, time_penalty=-1.0), 0.99, "--reward.time_penalty=-1.0"),
        (SparseSuccessReward(), 0.99, f"no per-frame column '{SUCCESS}'"),
        (SparseSuccessReward(successful_episodes=[7]), 0.99, "lists episodes [7]"),
    ],
)
def test_bad_input_names_the_input_and_writes_nothing(source, tmp_path, reward, discount, message):
    with pytest.raises(ReturnLabellingError) as error:
        label(source, tmp_path / "out", reward, discount)
    assert message in str(error.value)
    assert not (tmp_path / "out").exists()


def test_missing_column_error_suggests_a_spec_that_works(tmp_path):
    source = make_dataset(tmp_path / "source", [[0.0, 1.0]], success=[[False, True]], with_reward=False)
    with pytest.raises(MissingColumnError, match=rf"'{REWARD}'.*--reward.type=sparse_success"):
        label(source, tmp_path / "out", DatasetReward())
    assert not (tmp_path / "out").exists()


def test_nan_rewards_list_the_episodes(tmp_path):
    source = make_dataset(tmp_path / "source", [[0.0, 1.0], [float("nan"), 1.0], [1.0], [1.0, float("nan")]])
    with pytest.raises(ReturnLabellingError, match=r"episodes \[1, 3\]"):
        label(source, tmp_path / "out", DatasetReward())
    assert not (tmp_path / "out").exists()


def test_existing_output_is_refused_unless_overwrite(source, tmp_path):
    label(source, tmp_path / "out", DatasetReward(), discount=1.0)
    before = tree_digest(tmp_path / "out")
    with pytest.raises(ReturnLabellingError, match="already exists.*--overwrite=true"):
        label(source, tmp_path / "out", DatasetReward(), discount=0.5)
    assert tree_digest(tmp_path / "out") == before
    label(source, tmp_path / "out", DatasetReward(), discount=0.5, overwrite=True)
    assert load_return_metadata(tmp_path / "out")["discount"] == 0.5
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # the replaced copy is gone
    (tmp_path / "not_a_dataset").mkdir()
    (tmp_path / "not_a_dataset" / "notes.txt").write_text("keep me")
    with pytest.raises(ReturnLabellingError, match="not a LeRobotDataset"):
        label(source, tmp_path / "not_a_dataset", DatasetReward(), overwrite=True)
    with pytest.raises(ReturnLabellingError, match="overlaps the source"):
        label(source, source / "labelled", DatasetReward())


def test_a_failed_write_leaves_no_partial_output(source, tmp_path, monkeypatch):
    import lerobot_diffuser.returns.label as label_module

    def fail(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(label_module, "write_card", fail)  # the last step of writing
    with pytest.raises(OSError, match="disk full"):
        label(source, tmp_path / "out", DatasetReward())
    assert not (tmp_path / "out").exists()
    monkeypatch.undo()
    label(source, tmp_path / "out", DatasetReward(), discount=1.0)
    before = tree_digest(tmp_path / "out")
    monkeypatch.setattr(label_module, "write_card", fail)
    with pytest.raises(OSError, match="disk full"):
        label(source, tmp_path / "out", DatasetReward(), discount=0.5, overwrite=True)
    assert tree_digest(tmp_path / "out") == before, "--overwrite must put the old output back on failure"
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


COMMAND = "lerobot-diffuser-label-returns"


def test_command_line_flags(source, tmp_path):
    """The command's main() as the installed script runs it (in this process: `run_in_process` puts back
    the root logger LeRobot's init_logging replaces, whose handler would write to this test's closed
    capture in later tests)."""
    args = [
        "--repo_id=local/source", f"--root={source}",
        f"--output_root={tmp_path / 'out'}", "--reward.type=composite", "--reward.success_bonus=0",
        "--reward.time_penalty=0.25", "--reward.collision_penalty=0", "--reward.dataset_reward_weight=2.0",
        "--discount=1.0",
    ]
    result = run_in_process(COMMAND, *args)
    assert result.returncode == 0, result.stderr[-3000:]
    assert "wrote local/source_rtg to" in result.stdout
    metadata = load_return_metadata(tmp_path / "out")
    assert metadata["reward_spec"]["type"] == "composite" and metadata["reward_spec"]["time_penalty"] == 0.25
    assert metadata["episode_returns"] == pytest.approx({0: 2 * 2.0 - 4 * 0.25, 1: 2 * 1.5 - 3 * 0.25})

    result = run_in_process(COMMAND, *args[:2], f"--output_root={tmp_path / 'out2'}", "--reward.type=dataset", "--discount=2")
    assert result.returncode == 2
    assert "error: --discount=2.0" in result.stderr
    assert not (tmp_path / "out2").exists()


def test_decision_diffuser_trains_on_the_output_through_lerobot_train(tmp_path):
    from cli_helpers import run_cli, train_args

    rng = np.random.default_rng(0)
    source = make_dataset(tmp_path / "source", [rng.normal(size=12).tolist() for _ in range(3)])
    label(source, tmp_path / "labelled", DatasetReward())
    run_cli("lerobot-train", *train_args("decision_diffuser", tmp_path / "labelled", tmp_path / "train", 2, repo_id="local/labelled"))
    # the checkpoint knows what its target_return means: the spec and scale of meta/returns.json
    config = json.loads((tmp_path / "train/checkpoints/last/pretrained_model/config.json").read_text())
    metadata = load_return_metadata(tmp_path / "labelled")
    # the default condition is the episode return; both labels are conditions, neither an observation
    assert config["return_key"] == EPISODE_RETURN_FEATURE
    assert {RETURN_TO_GO_KEY, EPISODE_RETURN_FEATURE} <= set(config["condition_features"])
    assert not {RETURN_TO_GO_KEY, EPISODE_RETURN_FEATURE} & set(config["input_features"])
    assert config["return_spec"] == metadata["reward_spec"]
    assert config["return_discount"] == metadata["discount"]
    assert config["return_normalisation"] == metadata["episode_return_normalisation"]


def test_episode_outcomes_are_labelled_as_separate_conditions(tmp_path):
    """observation.episode_success and observation.episode_no_contact: the same at every frame of an
    episode, from the success signal and the collision flags (Decision Diffuser composes them)."""
    from lerobot_diffuser.returns import EPISODE_NO_CONTACT_FEATURE, EPISODE_SUCCESS_FEATURE

    success = [[False, False, True], [False, False], [False, True]]
    collision = [[False, True, False], [False, False], [False, False]]
    source = make_dataset(tmp_path / "source", [[0.0] * 3, [0.0] * 2, [0.0] * 2], success=success, collision=collision)
    result = label(source, tmp_path / "out", CompositeReward(success_bonus=1.0, time_penalty=0.1, collision_penalty=0.5))
    labelled = LeRobotDataset("local/labelled", root=tmp_path / "out")
    np.testing.assert_array_equal(column(labelled, EPISODE_SUCCESS_FEATURE), [1, 1, 1, 0, 0, 1, 1])
    np.testing.assert_array_equal(column(labelled, EPISODE_NO_CONTACT_FEATURE), [0, 0, 0, 1, 1, 1, 1])
    assert set(result.metadata["episode_outcome_features"]) == {EPISODE_SUCCESS_FEATURE, EPISODE_NO_CONTACT_FEATURE}
    assert f"`{EPISODE_NO_CONTACT_FEATURE}`" in (tmp_path / "out" / "README.md").read_text()
    # Without a collision column there is no "no contact" to say; without success, no success label.
    plain = label(make_dataset(tmp_path / "plain", REWARDS), tmp_path / "plain_out", DatasetReward())
    assert plain.metadata["episode_outcome_features"] == {}
