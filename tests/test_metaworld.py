"""Meta-World's scripted experts recorded inside LeRobot's own MetaworldEnv (`lerobot-diffuser-collect-metaworld`):
the dataset holds what `lerobot-eval --env.type=metaworld` gives a policy."""

import hashlib
import json
import os

import numpy as np
import torch
from cli_helpers import run_cli, run_in_process

from lerobot_diffuser.data.provenance import training_seeds


def test_two_expert_episodes_in_lerobots_env_load_and_record_their_collection(tmp_path):
    from lerobot.datasets import LeRobotDataset

    out = tmp_path / "reach"
    scheduling = os.sched_getscheduler(0), os.sched_getparam(0)
    result = run_cli("lerobot-diffuser-collect-metaworld", "--task=reach-v3", "--repo_id=local/metaworld_reach", f"--root={out}",
                     "--episodes=2", "--max_steps=60", "--seed=100000")
    # Encoding the camera (libsvtav1, as root) must not leave this process at real-time priority.
    assert (os.sched_getscheduler(0), os.sched_getparam(0)) == scheduling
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
    # The digest is that of the stored actions, in order (what the runner's --join compares).
    actions = np.stack([dataset.hf_dataset[i]["action"].numpy() for i in range(len(dataset))]).astype(np.float32)
    assert record["actions_sha256"] == hashlib.sha256(actions.tobytes()).hexdigest()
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


def test_the_evaluation_env_gives_lerobots_observation_and_records_each_episode(tmp_path):
    import lerobot_diffuser  # noqa: F401  (registers --env.type=metaworld_eval, as LeRobot's plugin discovery does)
    from lerobot.envs.configs import EnvConfig
    from lerobot.envs.factory import make_env
    from lerobot.envs.metaworld import MetaworldEnv

    stock = MetaworldEnv("pick-place-v3", obs_type="pixels_agent_pos")
    try:
        expected, _ = stock.reset(seed=1003)
    finally:
        stock.close()
    config_class = EnvConfig.get_choice_class("metaworld_eval")
    log = tmp_path / "episodes.jsonl"
    frames = []
    for noise in (0.0, 8.0, 8.0):
        envs = make_env(config_class(task="pick-place-v3", episode_length=3, pixel_noise=noise, episode_log=str(log)), n_envs=1)
        env = envs["metaworld_eval"][0]
        try:
            assert env.call("_max_episode_steps") == (3,)
            observation, _ = env.reset(seed=[1003])
            frames.append(observation["pixels"][0])
            assert np.allclose(observation["agent_pos"][0], expected["agent_pos"], atol=1e-6)
            stepped, *_ = env.step(np.zeros((1, 4), np.float32))
            # render() (lerobot-eval's videos) gives the frame the policy was just given, before the noise
            assert np.array_equal(env.call("render")[0], stepped["pixels"][0]) == (noise == 0)
            for _ in range(2):
                _, _, terminated, truncated, _ = env.step(np.zeros((1, 4), np.float32))
            assert truncated[0] and not terminated[0]
        finally:
            env.close()
    clean, noisy, again = frames
    assert np.array_equal(clean, expected["pixels"])  # at the defaults, LeRobot's own frame
    difference = noisy.astype(float) - clean
    assert 7.0 < difference[(clean > 30) & (clean < 225)].std() < 9.0 and np.array_equal(noisy, again)  # seeded by the episode
    records = [json.loads(line) for line in log.read_text().splitlines()]
    assert [(r["task"], r["seed"], r["steps"], r["success"]) for r in records] == [("pick-place-v3", 1003, 3, False)] * 3
    assert records[0]["closest_distance"] <= records[0]["first_distance"]


def test_the_runner_collects_labels_trains_and_evaluates_a_task_at_toy_size(tmp_path):
    out = tmp_path / "run"
    tiny = ["--steps=2", "--batch_size=2", "--save_freq=2", "--log_freq=1", "--seed=1000", "--wandb.enable=false",
            "--policy.push_to_hub=false", "--policy.device=cpu", "--policy.horizon=8", "--policy.n_action_steps=4",
            "--policy.n_obs_steps=1", "--policy.down_dims=[16,32]", "--policy.diffusion_step_embed_dim=16",
            "--policy.spatial_softmax_num_keypoints=8", "--policy.resize_shape=[64,64]", "--policy.crop_ratio=0.875",
            "--policy.pretrained_backbone_weights=null"]
    args = ["--task=reach-v3", f"--output_dir={out}", "--demonstrations=2", "--collect_max_steps=60", "--eval_episodes=2",
            "--episode_length=8", f"--train_args={json.dumps(tiny)}",
            "--policies={diffusion: [--policy.type=diffusion], decision_diffuser: [--policy.type=decision_diffuser]}"]
    result = run_cli("lerobot-diffuser-metaworld", *args)
    assert result.stdout.count("$ lerobot-train") == 2 and result.stdout.count("$ lerobot-eval") == 4
    results = json.loads((out / "results.json").read_text())
    assert [(r["policy"], r["row"]) for r in results["rows"]] == [
        (p, row) for p in ("diffusion", "decision_diffuser") for row in ("none", "pixel_noise=52")]
    for row in results["rows"]:
        assert row["n"] == 2 and row["pc_success"] == 100 * row["successes"] / 2
        assert sum(row["failures"].values()) == 2 - row["successes"] and row["train_s"] > 0 and row["eval_s"] > 0
    assert "| decision_diffuser | pixel_noise=52 |" in (out / "results.md").read_text()
    # The same command again keeps every finished step; other settings on the same folder are refused.
    again = run_cli("lerobot-diffuser-metaworld", *args)
    assert "$ lerobot" not in again.stdout and again.stdout.count("kept ") == 6
    # A rerun may choose its rows: one of the policies, no perturbation row. An evaluation stopped after
    # lerobot-eval but before its timing file was written is run again from an empty folder.
    (out / "timing" / "eval_decision_diffuser_none.json").unlink()
    subset = run_cli("lerobot-diffuser-metaworld", *args[:-1], "--policies={decision_diffuser: [--policy.type=decision_diffuser]}",
                     "--pixel_noise=0")
    assert subset.stdout.count("$ lerobot-eval") == 1 and "$ lerobot-train" not in subset.stdout
    assert "removing the unfinished evaluation" in subset.stdout and subset.stdout.count("kept ") == 1
    assert len((out / "eval" / "decision_diffuser" / "none" / "episodes.jsonl").read_text().splitlines()) == 2
    assert [(r["policy"], r["row"]) for r in json.loads((out / "results.json").read_text())["rows"]] == [("decision_diffuser", "none")]
    # A table measured in parts: --join keeps an earlier run's rows, of a policy this run does not train and of one
    # it trains to the same weights (not evaluated again). The earlier run here is this folder's first table.
    earlier = tmp_path / "earlier.json"
    earlier.write_text(json.dumps(results))
    subset_args = [*args[:-1], "--policies={decision_diffuser: [--policy.type=decision_diffuser]}", f"--join={earlier}"]
    joined_run = run_cli("lerobot-diffuser-metaworld", *subset_args)
    assert "$ lerobot-eval" not in joined_run.stdout and joined_run.stdout.count("joined decision_diffuser") == 2
    joined = json.loads((out / "results.json").read_text())
    assert joined["rows"] == results["rows"] and joined["joined"]["rows"] == [f"{p} {row}" for p, row in (
        ("diffusion", "none"), ("diffusion", "pixel_noise=52"), ("decision_diffuser", "none"), ("decision_diffuser", "pixel_noise=52"))]
    assert set(joined["config"]["policies"]) == {"diffusion", "decision_diffuser"}
    assert f"are those of {earlier}" in (out / "results.md").read_text()
    # Other weights: the rows of that policy are measured here (this folder's finished evaluations), not joined.
    earlier.write_text(json.dumps({**results, "rows": [{**r, "checkpoint_sha256": "0" * 64} for r in results["rows"]]}))
    other_weights = run_cli("lerobot-diffuser-metaworld", *subset_args)
    assert "its rows are measured again here" in other_weights.stdout
    assert json.loads((out / "results.json").read_text())["joined"]["rows"] == ["diffusion none", "diffusion pixel_noise=52"]
    # Rows of other data (another recorded action) or other settings do not join.
    earlier.write_text(json.dumps({**results, "data": {"actions_sha256": "0" * 64}}))
    other_data = run_in_process("lerobot-diffuser-metaworld", *subset_args)
    assert other_data.returncode == 2 and "differs from this one in the recorded actions" in other_data.stderr
    earlier.write_text(json.dumps({**results, "config": {**results["config"], "discount": 0.9}}))
    other_settings = run_in_process("lerobot-diffuser-metaworld", *subset_args)
    assert other_settings.returncode == 2 and "differs from this one in discount;" in other_settings.stderr
    other_flags = run_in_process("lerobot-diffuser-metaworld", *args[:-1],
                                 "--policies={decision_diffuser: [--policy.type=decision_diffuser, --policy.guidance_weight=2.0]}")
    assert other_flags.returncode == 2 and "holds a run with other settings (policies.decision_diffuser)" in other_flags.stderr
    refused = run_in_process("lerobot-diffuser-metaworld", *args, "--eval_episodes=3")
    assert refused.returncode == 2
    assert refused.stderr.strip().splitlines()[-1] == (
        f"error: --output_dir={out} holds a run with other settings (eval_episodes); pass a new --output_dir, "
        "or the same settings to go on with it.")
