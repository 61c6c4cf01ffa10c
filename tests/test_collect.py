"""What a user does with lerobot-diffuser-collect: collect, load, visualise, resume, refuse to
clobber, then lerobot-train a planner on it and lerobot-eval it in the same simulator."""

import json
import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from cli_helpers import built_once, eval_args, run_cli, train_args

from lerobot_diffuser.data.collect import CollectConfig, CollectionError, collect
from lerobot_diffuser.data.experts import ExpertConfig, make_expert
from lerobot_diffuser.envs.tasks import get_task
from lerobot_diffuser.envs import RobosuiteEnvConfig, make_robosuite_env

REPO_ID = "local/obstacle_reach"
EXPECTED_FEATURES = {
    "observation.images.agentview": ("image", (84, 84, 3)),
    "observation.state": ("float32", (8,)),
    "observation.environment_state": ("float32", (6,)),
    "action": ("float32", (4,)),
    "next.reward": ("float32", (1,)),
    "next.done": ("bool", (1,)),
    "next.success": ("bool", (1,)),
    "next.collision": ("bool", (1,)),
}


@pytest.fixture(scope="module")
def obstacle_reach_dataset(tmp_path_factory) -> Path:
    def build(base):
        run_cli(
            "lerobot-diffuser-collect",
            "--env.type=robosuite",
            "--env.task=ObstacleReach",
            "--env.episode_length=40",
            "--episodes=2",
            f"--repo_id={REPO_ID}",
            f"--root={base / 'obstacle_reach'}",
            "--seed=0",
        )

    return built_once(tmp_path_factory, "obstacle_reach_dataset", build) / "obstacle_reach"


def _frames(root: Path) -> pd.DataFrame:
    return pd.concat([pd.read_parquet(p) for p in sorted((root / "data").rglob("*.parquet"))], ignore_index=True)


def test_collection_is_a_lerobot_dataset(obstacle_reach_dataset):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    dataset = LeRobotDataset(REPO_ID, root=obstacle_reach_dataset)
    assert dataset.num_episodes == 2
    features = {k: (v["dtype"], tuple(v["shape"])) for k, v in dataset.meta.features.items()}
    assert {k: features[k] for k in EXPECTED_FEATURES} == EXPECTED_FEATURES
    item = dataset[0]
    assert tuple(item["observation.images.agentview"].shape) == (3, 84, 84)
    assert "obstacle" in item["task"]

    frames = _frames(obstacle_reach_dataset)
    records = [json.loads(line) for line in (obstacle_reach_dataset / "meta/collection_episodes.jsonl").open()]
    assert [r["episode_index"] for r in records] == [0, 1]
    assert len(frames) == dataset.num_frames == sum(r["length"] for r in records)
    for record in records:
        episode = frames[frames["episode_index"] == record["episode_index"]]
        done = np.stack(episode["next.done"]).ravel()
        assert done[-1] and not done[:-1].any()
        assert np.stack(episode["next.collision"]).sum() == record["n_collisions"]
        assert np.stack(episode["next.success"]).ravel()[-1] == record["success"]
        assert np.stack(episode["next.reward"]).sum() == pytest.approx(record["return"], abs=1e-4)
        assert record["mode"] in get_task("ObstacleReach").default_proportions

    card = (obstacle_reach_dataset / "README.md").read_text()
    assert card.startswith("---") and "license: apache-2.0" in card and "- LeRobot" in card
    assert "lerobot-diffuser-collect --env.type=robosuite --env.task=ObstacleReach --episodes=2" in card
    assert "--env.episode_length=40" in card and "| graze | 0.15 |" in card


def test_lerobot_dataset_viz_writes_an_rrd(obstacle_reach_dataset, tmp_path):
    run_cli(
        "lerobot-dataset-viz",
        "--repo-id", REPO_ID,
        "--root", str(obstacle_reach_dataset),
        "--episode-index", "0",
        "--save", "1",
        "--output-dir", str(tmp_path),
        "--num-workers", "0",
    )
    rrd = list(tmp_path.glob("*.rrd"))
    assert rrd and rrd[0].stat().st_size > 10_000


def _state_only(root: Path, episodes: int, **overrides) -> CollectConfig:
    env = RobosuiteEnvConfig(task="ObstacleReach", obs_type="state", episode_length=6)
    return CollectConfig(env=env, episodes=episodes, repo_id="local/tiny", root=root, **overrides)


class _CtrlCAfter:
    """Stands in for the dataset during one episode and presses Ctrl-C after `frames` frames."""

    def __init__(self, dataset, frames: int):
        self.dataset, self.frames = dataset, frames

    def add_frame(self, frame):
        if self.frames == 0:
            raise KeyboardInterrupt
        self.frames -= 1
        self.dataset.add_frame(frame)


def test_ctrl_c_then_resume_equals_an_uninterrupted_run_and_nothing_is_clobbered(tmp_path, monkeypatch):
    import lerobot_diffuser.data.collect as collect_module

    interrupted, straight = tmp_path / "interrupted", tmp_path / "straight"
    real_run_episode = collect_module.run_episode

    def ctrl_c_in_second_episode(env, expert, dataset, seed, rng, hold_steps):
        return real_run_episode(env, expert, _CtrlCAfter(dataset, 3) if seed == 1 else dataset, seed, rng, hold_steps)

    monkeypatch.setattr(collect_module, "run_episode", ctrl_c_in_second_episode)
    with pytest.raises(SystemExit, match=r"holds 1 complete episodes.*--resume=true"):
        collect(_state_only(interrupted, 3))
    monkeypatch.setattr(collect_module, "run_episode", real_run_episode)
    assert len(_frames(interrupted)) == 6  # the half-recorded episode was dropped

    with pytest.raises(CollectionError, match=r"--overwrite=true.*--resume=true"):
        collect(_state_only(interrupted, 2))
    with pytest.raises(ValueError, match=r"\['seed'\]"):
        collect(_state_only(interrupted, 2, resume=True, seed=5))
    collect(_state_only(interrupted, 2, resume=True))
    collect(_state_only(straight, 2))

    a, b = _frames(interrupted), _frames(straight)
    assert len(a) == len(b) == 12
    for key in ("observation.state", "observation.environment_state", "action", "next.reward", "episode_index"):
        np.testing.assert_array_equal(np.stack(a[key]), np.stack(b[key]))

    collect(_state_only(straight, 1, overwrite=True))
    assert len(_frames(straight)) == 6
    (tmp_path / "not_a_dataset").mkdir()
    (tmp_path / "not_a_dataset" / "notes.txt").write_text("mine")
    with pytest.raises(CollectionError, match="not a LeRobot dataset"):
        collect(_state_only(tmp_path / "not_a_dataset", 1, overwrite=True))


def test_hold_steps_record_states_inside_the_success_region(tmp_path):
    """Without --hold_steps no recorded state meets the success check (an episode ends with the
    observation before its successful action); with it, the same episodes go on holding at the target."""
    from lerobot_diffuser.envs.obstacle_reach import ObstacleReachLayout

    radius = ObstacleReachLayout().success_radius
    env = RobosuiteEnvConfig(task="ObstacleReach", obs_type="state", episode_length=120)
    collect(CollectConfig(env=env, episodes=2, repo_id="local/plain", root=tmp_path / "plain"))
    collect(CollectConfig(env=env, episodes=2, repo_id="local/held", root=tmp_path / "held", hold_steps=3))
    plain, held = _frames(tmp_path / "plain"), _frames(tmp_path / "held")
    records = [json.loads(line) for line in (tmp_path / "held/meta/collection_episodes.jsonl").open()]
    for record in records:
        p = plain[plain["episode_index"] == record["episode_index"]]
        h = held[held["episode_index"] == record["episode_index"]]
        assert record["success"] and record["held_steps"] == 3 and len(h) == len(p) + 3 == record["length"]
        for key in ("observation.state", "action"):
            np.testing.assert_array_equal(np.stack(h[key])[: len(p)], np.stack(p[key]))
        distance = lambda frames: np.linalg.norm(  # noqa: E731
            np.stack(frames["observation.state"])[:, :3] - np.stack(frames["observation.environment_state"])[:, :3], axis=1
        )
        assert (distance(p) >= radius).all()
        assert (distance(h)[len(p) :] < radius).all()
        np.testing.assert_array_equal(np.stack(h["next.success"]).ravel()[len(p) - 1 :], True)
        done = np.stack(h["next.done"]).ravel()
        assert done[-1] and not done[:-1].any()
    card = (tmp_path / "held/README.md").read_text()
    assert "--hold_steps=3" in card and "goes on for 3 frames after success, the expert holding at the target" in card

    # A collection made before the flag existed resumes as hold_steps=0; other values are refused.
    stored_path = tmp_path / "plain/meta/collection.json"
    stored = json.loads(stored_path.read_text())
    del stored["settings"]["hold_steps"]
    stored_path.write_text(json.dumps(stored))
    with pytest.raises(CollectionError, match=r"\['hold_steps'\]"):
        collect(CollectConfig(env=env, episodes=3, repo_id="local/plain", root=tmp_path / "plain", resume=True, hold_steps=3))
    collect(CollectConfig(env=env, episodes=3, repo_id="local/plain", root=tmp_path / "plain", resume=True))
    with pytest.raises(ValueError, match="--hold_steps=-1 must be 0 or more"):
        CollectConfig(hold_steps=-1)


def test_bad_input_names_the_flag_and_the_choices():
    with pytest.raises(ValueError, match=r"sideways.*valid modes: \['around_left'"):
        CollectConfig(expert=ExpertConfig(proportions={"sideways": 1.0}))
    from lerobot.envs.configs import PushtEnv

    with pytest.raises(ValueError, match="--env.type='pusht' has no scripted expert"):
        CollectConfig(env=PushtEnv())
    with pytest.raises(ValueError, match="--expert.noise_std"):
        ExpertConfig(noise_std=-1.0)


@pytest.mark.parametrize("task", ["ObstacleReach", "Lift", "EdgeGrasp"])
def test_expert_succeeds_on_most_seeds(task):
    env = make_robosuite_env(RobosuiteEnvConfig(task=task, obs_type="state", episode_length=120))
    expert = make_expert(task, ExpertConfig())
    successes, modes = [], set()
    try:
        for seed in range(4):
            obs, _ = env.reset(seed=seed)
            modes.add(expert.reset(env.unwrapped.scene_info(), np.random.default_rng([seed, 1])))
            while True:
                obs, _, terminated, truncated, info = env.step(expert.act(obs))
                if terminated or truncated:
                    break
            successes.append(info["is_success"])
    finally:
        env.close()
    assert sum(successes) >= 3, successes
    assert len(modes) >= 2, "the expert should not demonstrate one mode only"


@pytest.mark.parametrize("task", ["ObstacleReach", "Lift", "EdgeGrasp"])
def test_modes_follow_the_documented_proportions(task):
    env = make_robosuite_env(RobosuiteEnvConfig(task=task, obs_type="state"))
    try:
        env.reset(seed=0)
        scene = env.unwrapped.scene_info()
    finally:
        env.close()
    expert = make_expert(task, ExpertConfig())
    rng = np.random.default_rng(0)
    draws = [expert.reset(scene, rng) for _ in range(4000)]
    for mode, proportion in get_task(task).default_proportions.items():
        assert abs(draws.count(mode) / len(draws) - proportion) < 0.025, mode


def test_lerobot_train_diffuser_then_lerobot_eval_obstacle_reach(obstacle_reach_dataset, tmp_path):
    out = tmp_path / "train"
    run_cli("lerobot-train", *train_args("diffuser", obstacle_reach_dataset, out, 2, repo_id=REPO_ID))
    checkpoint = out / "checkpoints" / "last" / "pretrained_model"
    config = json.loads((checkpoint / "config.json").read_text())
    assert "observation.images.agentview" in config["input_features"]

    eval_dir = tmp_path / "eval"
    run_cli("lerobot-eval", *eval_args(checkpoint, eval_dir, "--env.type=robosuite", "--env.task=ObstacleReach"))
    info = json.loads((eval_dir / "eval_info.json").read_text())
    assert info["overall"]["n_episodes"] == 1
    assert list((eval_dir / "videos").rglob("*.mp4"))


def test_pixels_only_collection_has_cameras_and_proprioception_only(tmp_path):
    """--env.privileged_state=false: the dataset, and what lerobot-eval feeds a policy, hold robomimic's
    two cameras and the robot's state, never the scene state; the scripted expert still reads the
    scene from the simulator (EdgeGrasp's expert needs the cube and the platform) and succeeds."""
    from lerobot.datasets import LeRobotDataset
    from lerobot.envs.factory import make_env
    from lerobot.envs.utils import env_to_policy_features, preprocess_observation

    cameras = "agentview,robot0_eye_in_hand"
    flags = ["--env.type=robosuite", "--env.task=EdgeGrasp", "--env.privileged_state=false", f"--env.camera_name={cameras}",
             "--env.observation_height=32", "--env.observation_width=32", "--env.episode_length=120"]
    root = tmp_path / "edge_grasp_pixels"
    scheduling = os.sched_getscheduler(0), os.sched_getparam(0)
    run_cli("lerobot-diffuser-collect", *flags, "--episodes=1", "--repo_id=local/edge_grasp_pixels", f"--root={root}")
    # Encoding the cameras (libsvtav1, as root) must not leave this process, and the training below, at real-time priority.
    assert (os.sched_getscheduler(0), os.sched_getparam(0)) == scheduling
    dataset = LeRobotDataset("local/edge_grasp_pixels", root=root)
    observed = {k for k in dataset.meta.features if k.startswith("observation.")}
    assert observed == {"observation.images.agentview", "observation.images.robot0_eye_in_hand", "observation.state"}
    assert bool(_frames(root)["next.success"].any()), "the expert must still grasp with the scene read from the simulator"

    cfg = RobosuiteEnvConfig(task="EdgeGrasp", privileged_state=False, camera_name=cameras,
                             observation_height=32, observation_width=32, episode_length=5)
    assert set(env_to_policy_features(cfg)) == observed | {"action"}
    vec = make_env(cfg, n_envs=1)["robosuite"][0]
    try:
        obs, _ = vec.reset(seed=[3])
        assert set(preprocess_observation(obs)) == observed
    finally:
        vec.close()

    # A planner trained on it runs from the cameras alone, next to the expert, which reads the scene.
    checkpoint = tmp_path / "train"
    run_cli("lerobot-train", *train_args("diffuser", root, checkpoint, 2, repo_id="local/edge_grasp_pixels"))
    out = tmp_path / "eval"
    run_cli("lerobot-diffuser-eval", *flags, "--env.obs_type=pixels_agent_pos",
            f"--policies={{diffuser: {checkpoint}/checkpoints/last/pretrained_model, expert: builtin}}",
            "--seeds=[7]", "--max_steps=6", "--perturbations=[none, platform_raise=0.02]", f"--output_dir={out}")
    config = json.loads((out / "config.json").read_text())
    assert config["config"]["env"]["privileged_state"] is False
    assert "environment_state" not in config["config"]["env"]["features"]
    episodes = pd.read_parquet(out / "episodes.parquet")
    assert sorted(episodes["policy"].unique()) == ["diffuser", "expert"]
    assert set(episodes["perturbation"]) == {"none", "platform_raise=0.02"}


def test_pixels_only_needs_cameras():
    with pytest.raises(ValueError, match=r"--env.privileged_state=false.*--env.obs_type=pixels_agent_pos"):
        RobosuiteEnvConfig(obs_type="state", privileged_state=False)
