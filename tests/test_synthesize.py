"""`lerobot-diffuser-synthesize`: episodes sampled from a tiny trained planner, written as a new
LeRobotDataset with its provenance; infeasible episodes counted, never written."""

import json

import pytest
from cli_helpers import run_cli, run_in_process, train_args

from lerobot_diffuser.data.provenance import training_seeds


@pytest.fixture(scope="module")
def checkpoints(pusht_state_dataset, tmp_path_factory) -> dict:
    base = tmp_path_factory.mktemp("synthesize")
    for policy_type in ("diffuser", "decision_diffuser"):
        run_cli("lerobot-train", *train_args(policy_type, pusht_state_dataset, base / policy_type, 2))
    return {policy_type: base / policy_type / "checkpoints" / "last" / "pretrained_model" for policy_type in ("diffuser", "decision_diffuser")}


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_synthesized_episodes_load_with_lerobot_and_say_where_they_came_from(policy_type, checkpoints, pusht_state_dataset, tmp_path):
    from lerobot.datasets import LeRobotDataset

    out = tmp_path / "synthetic"
    result = run_cli("lerobot-diffuser-synthesize", f"--policy_path={checkpoints[policy_type]}", "--repo_id=local/synthetic",
                     f"--root={out}", "--episodes=3", "--episode_length=6", "--seed=1")
    assert "synthesized 3 of 3 episodes (rejected: none)" in result.stdout
    dataset = LeRobotDataset("local/synthetic", root=out)
    assert (dataset.num_episodes, dataset.num_frames) == (3, 18)
    assert set(dataset.features) >= {"observation.state", "observation.environment_state", "action"}
    assert not any(ft["dtype"] in ("image", "video") for ft in dataset.features.values())
    assert list(dataset.meta.episodes["synthetic"]) == [True, True, True]
    frame = dataset[0]
    assert frame["action"].shape == (2,) and frame["observation.state"].shape == (2,)

    provenance = json.loads((out / "meta" / "synthesis.json").read_text())
    assert provenance["synthetic"] is True and provenance["seed"] == 1
    assert provenance["generator"] == {"checkpoint": str(checkpoints[policy_type].resolve()), "type": policy_type}
    assert provenance["source"]["root"] == str(pusht_state_dataset.resolve())
    assert len(provenance["source"]["start_episodes"]) == 3
    assert provenance["counts"] == {"drawn": 3, "written": 3, "rejected": {}}
    assert "lerobot-diffuser-synthesize" in (out / "README.md").read_text()
    # PushT's collection records no env seeds: the guard says where it looked, through the synthetic copy.
    seeds, how = training_seeds(out)
    assert seeds is None and "synthesis.json" in how


def test_infeasible_episodes_are_counted_by_filter_and_never_written(checkpoints, tmp_path):
    out = tmp_path / "none"
    result = run_in_process(
        "lerobot-diffuser-synthesize", f"--policy_path={checkpoints['decision_diffuser']}", "--repo_id=local/none",
        f"--root={out}", "--episodes=2", "--episode_length=6",
        "--feasibility.action_bounds=true", "--feasibility.action_low=[1000,1000]", "--feasibility.action_high=[1001,1001]",
    )
    assert result.returncode == 2, result.stderr[-3000:]
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith("error: every one of the 2 episodes was rejected ({'action_bounds': 2}): nothing written.")
    assert not out.exists()


def test_the_training_seed_guard_follows_a_synthetic_dataset_to_its_start_states(tmp_path):
    (tmp_path / "meta").mkdir()
    (tmp_path / "meta" / "synthesis.json").write_text(json.dumps({"synthetic": True, "source": {"episode_seeds": [5, 6]}}))
    seeds, how = training_seeds(tmp_path)
    assert seeds == {5, 6} and "synthesis.json" in how


def test_a_camera_checkpoint_is_refused_in_one_line(pusht_image_dataset, tmp_path):
    run_cli("lerobot-train", *train_args("decision_diffuser", pusht_image_dataset, tmp_path / "camera", 2))
    result = run_in_process("lerobot-diffuser-synthesize", f"--policy_path={tmp_path / 'camera/checkpoints/last/pretrained_model'}",
                            "--repo_id=local/x", f"--root={tmp_path / 'x'}")
    assert result.returncode == 2, result.stderr[-3000:]
    last = result.stderr.strip().splitlines()[-1]
    assert "observes cameras (observation.image)" in last and "generate states, not images" in last
    assert not (tmp_path / "x").exists()
