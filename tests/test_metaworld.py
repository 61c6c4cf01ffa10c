"""Meta-World's scripted experts recorded inside LeRobot's own MetaworldEnv (`lerobot-diffuser-collect-metaworld`):
the dataset holds what `lerobot-eval --env.type=metaworld` gives a policy."""

import json

import numpy as np
import torch
from cli_helpers import run_cli, run_in_process

from lerobot_diffuser.data.provenance import training_seeds


def test_two_expert_episodes_in_lerobots_env_load_and_record_their_collection(tmp_path):
    from lerobot.datasets import LeRobotDataset

    out = tmp_path / "reach"
    result = run_cli("lerobot-diffuser-collect-metaworld", "--task=reach-v3", "--repo_id=local/metaworld_reach", f"--root={out}",
                     "--episodes=2", "--max_steps=60", "--seed=100000")
    dataset = LeRobotDataset("local/metaworld_reach", root=out)
    assert dataset.num_episodes == 2 and dataset.meta.video_keys == ["observation.image"]
    assert dataset.features["observation.state"]["shape"] == (4,) and dataset.features["action"]["shape"] == (4,)
    frame = dataset[0]
    assert frame["observation.image"].shape == (3, 480, 480) and frame["task"] == "Reach a goal position"
    record = json.loads((out / "meta" / "collection.json").read_text())
    episodes = [json.loads(line) for line in (out / "meta" / "collection_episodes.jsonl").read_text().splitlines()]
    assert [e["seed"] for e in episodes] == [100000, 100001]
    assert record["expert_success_rate"] == sum(e["success"] for e in episodes) / 2 >= 0.5  # reach takes ~40 steps
    last_frames = [dataset[int(i) - 1]["next.success"].item() for i in dataset.meta.episodes["dataset_to_index"]]
    assert last_frames == [e["success"] for e in episodes]
    assert f"the expert succeeded in {record['expert_success_rate']:.0%}" in (out / "README.md").read_text()
    assert training_seeds(out)[0] == {100000, 100001}  # the evaluation's training-seed guard reads them
    assert "expert success" in result.stdout


def test_a_stored_frame_is_what_lerobots_env_gives_a_policy_at_that_seed(tmp_path):
    from lerobot.datasets import LeRobotDataset
    from lerobot.envs.metaworld import MetaworldEnv

    out = tmp_path / "exact"
    run_cli("lerobot-diffuser-collect-metaworld", "--task=drawer-open-v3", "--repo_id=local/metaworld_drawer", f"--root={out}",
            "--episodes=1", "--max_steps=3", "--seed=100007", "--use_videos=false")
    stored = LeRobotDataset("local/metaworld_drawer", root=out)[0]
    env = MetaworldEnv("drawer-open-v3", obs_type="pixels_agent_pos")
    try:
        observation, _ = env.reset(seed=100007)
    finally:
        env.close()
    evaluated = torch.from_numpy(observation["pixels"].copy()).permute(2, 0, 1).float() / 255  # as LeRobot's preprocessing
    assert torch.allclose(stored["observation.image"], evaluated, atol=1 / 255 + 1e-6)
    assert np.allclose(stored["observation.state"].numpy(), observation["agent_pos"], atol=1e-6)


def test_a_task_that_is_not_meta_worlds_is_one_line(tmp_path):
    result = run_in_process("lerobot-diffuser-collect-metaworld", "--task=push-v2", "--repo_id=local/x", f"--root={tmp_path / 'x'}")
    assert result.returncode == 2, result.stderr[-3000:]
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith("error: --task=push-v2: not a Meta-World task of this LeRobot; expected one of its 50 names")
    assert not (tmp_path / "x").exists()
