"""`lerobot-diffuser-collect-metaworld`: Meta-World's scripted experts recorded inside LeRobot's own
`MetaworldEnv` (the env of `lerobot-eval --env.type=metaworld`), so that the data holds exactly what an
evaluation observes: the env's `corner2` camera at its 480x480 as `observation.image` and its 4-d
`agent_pos` (hand xyz, gripper opening) as `observation.state`, as LeRobot's `preprocess_observation` names
them. The expert acts on Meta-World's full 39-d observation (object and goal positions included), which the
recorded frames do not hold: the data's state is what a policy sees, not what the expert read.

Episode i resets with seed `--seed` + i (lerobot-eval seeds its episodes 1000, 1001, ...: the default first
seed is far from them) and ends at the first success or after `--max_steps`. The expert's actions get
Gaussian noise (`--action_noise`, clipped to [-1, 1]). The dataset records its collection like
`lerobot-diffuser-collect` does (`meta/collection.json`, `meta/collection_episodes.jsonl`: seeds, success,
steps; `actions_sha256`, a digest of every recorded action, tells two collections apart), and its card states the
expert's success rate. Label it with `lerobot-diffuser-label-returns
--reward.type=sparse_success` (the per-frame `next.success`).
"""

import hashlib
import json
import shutil
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import draccus
import numpy as np

from lerobot_diffuser.cli import check_config_file, exit_on_user_error
from lerobot_diffuser.compat.lerobot_internals import metaworld_full_observation
from lerobot_diffuser.config_checks import check_finite
from lerobot_diffuser.data.provenance import COLLECTION_FILE, EPISODES_FILE
from lerobot_diffuser.data.scheduling import keep_scheduling
from lerobot_diffuser.errors import UserInputError

FPS = 80  # MetaworldEnv.metadata["render_fps"]


class MetaworldCollectionError(UserInputError, ValueError):
    """A Meta-World collection request that cannot be served as asked."""


@dataclass
class MetaworldCollectConfig:
    """Which Meta-World task, how many expert episodes, and where the dataset goes."""

    # A Meta-World task, one of its 50 `-v3` names, e.g. reach-v3, drawer-open-v3, pick-place-v3.
    task: str
    # The new dataset's id, e.g. local/metaworld_reach.
    repo_id: str
    # The new dataset's folder (must not exist).
    root: str
    # Episodes recorded.
    episodes: int = 50
    # Env seed of the first episode; episode i resets with seed + i.
    seed: int = 100000
    # Std of the Gaussian noise added to each expert action (clipped to [-1, 1]); 0 = the expert as it is.
    action_noise: float = 0.1
    # Steps an episode may take (Meta-World's own limit is 500); it ends at the first success.
    max_steps: int = 500
    # Store the camera as video (LeRobot's default for recordings); false = lossless images (larger).
    use_videos: bool = True

    def __post_init__(self):
        check_finite(self)
        for name in ("episodes", "max_steps"):
            if getattr(self, name) < 1:
                raise MetaworldCollectionError(f"--{name}={getattr(self, name)}: expected a positive number.")
        if self.action_noise < 0:
            raise MetaworldCollectionError(f"--action_noise={self.action_noise}: expected a standard deviation >= 0.")


def _make_env(task: str):
    try:
        from lerobot.envs.metaworld import MetaworldEnv

        from lerobot_diffuser.envs.metaworld_env import check_task
    except ImportError as error:  # metaworld is a dependency of this package; a broken install says so
        raise MetaworldCollectionError(f"Meta-World is not importable ({error}); pip install metaworld==3.0.0.") from None
    try:
        description = check_task(task)
    except ValueError as error:
        raise MetaworldCollectionError(str(error)) from None
    return MetaworldEnv(task, obs_type="pixels_agent_pos"), description


def _features(use_videos: bool) -> dict:
    return {
        "observation.image": {"dtype": "video" if use_videos else "image", "shape": (480, 480, 3),
                              "names": ["height", "width", "channels"]},
        "observation.state": {"dtype": "float32", "shape": (4,), "names": ["hand_x", "hand_y", "hand_z", "gripper"]},
        "action": {"dtype": "float32", "shape": (4,), "names": ["dx", "dy", "dz", "grip"]},
        "next.reward": {"dtype": "float32", "shape": (1,), "names": None},
        "next.success": {"dtype": "bool", "shape": (1,), "names": None},
        "next.done": {"dtype": "bool", "shape": (1,), "names": None},
    }


def collect_metaworld(cfg: MetaworldCollectConfig) -> dict:
    """Record the episodes; returns the collection record written to meta/collection.json."""
    from lerobot.datasets import LeRobotDataset

    out = Path(cfg.root)
    if out.exists():
        raise MetaworldCollectionError(f"--root={out} already exists; choose a new folder.")
    env, description = _make_env(cfg.task)
    rng = np.random.default_rng(cfg.seed)
    episodes = []
    # The digest of every recorded action in order: two collections with the same flags give the same data only if
    # they agree (the runner checks it before it joins rows of runs on two machines).
    digest = hashlib.sha256()
    try:
        dataset = LeRobotDataset.create(cfg.repo_id, fps=FPS, features=_features(cfg.use_videos), root=out,
                                        use_videos=cfg.use_videos)
        for index in range(cfg.episodes):
            seed = cfg.seed + index
            observation, _ = env.reset(seed=seed)
            success = False
            for step in range(cfg.max_steps):
                # Meta-World's expert reads the full observation of the env LeRobot wraps.
                action = env.expert_policy.get_action(metaworld_full_observation(env))
                action = np.clip(action + cfg.action_noise * rng.standard_normal(action.shape), -1.0, 1.0).astype(np.float32)
                digest.update(action.tobytes())
                following, reward, terminated, truncated, info = env.step(action)
                success = bool(info["is_success"])
                last = terminated or truncated or step == cfg.max_steps - 1
                dataset.add_frame({
                    "observation.image": observation["pixels"], "observation.state": observation["agent_pos"].astype(np.float32),
                    "action": action, "next.reward": np.array([reward], np.float32), "next.success": np.array([success]),
                    "next.done": np.array([last]), "task": description,
                })
                observation = following
                if last:
                    break
            # LeRobot's AV1 encoder leaves this thread at real-time priority when run as root (data/scheduling.py).
            with keep_scheduling():
                dataset.save_episode()
            episodes.append({"episode_index": index, "seed": seed, "success": success, "steps": step + 1})
        with keep_scheduling():
            dataset.finalize()
        rate = sum(e["success"] for e in episodes) / len(episodes)
        record = {"env": "metaworld", "task": cfg.task, **asdict(cfg), "expert": "Meta-World's scripted policy",
                  "expert_success_rate": rate, "actions_sha256": digest.hexdigest()}
        (out / COLLECTION_FILE).write_text(json.dumps(record, indent=2))
        (out / EPISODES_FILE).write_text("".join(json.dumps(e) + "\n" for e in episodes))
        _write_card(out, cfg, rate, description)
    except BaseException:
        shutil.rmtree(out, ignore_errors=True)
        raise
    finally:
        env.close()
    return record


def _write_card(root: Path, cfg: MetaworldCollectConfig, rate: float, description: str) -> None:
    from lerobot.datasets.io_utils import load_info
    from lerobot.datasets.utils import create_lerobot_dataset_card

    text = (
        f"Meta-World `{cfg.task}` ({description}) recorded by lerobot-diffuser-collect-metaworld inside LeRobot's "
        f"MetaworldEnv: {cfg.episodes} episodes of Meta-World's scripted expert with action noise {cfg.action_noise}, "
        f"env seeds {cfg.seed} to {cfg.seed + cfg.episodes - 1}; the expert succeeded in {rate:.0%} of them. "
        f"Observations are what `lerobot-eval --env.type=metaworld --env.task={cfg.task}` gives a policy."
    )
    card = create_lerobot_dataset_card(dataset_info=load_info(root), repo_id=cfg.repo_id,
                                       tags=["LeRobot", "lerobot-diffuser", "metaworld"], dataset_description=text)
    card.save(root / "README.md")


@exit_on_user_error
def main() -> None:
    check_config_file(sys.argv[1:])
    cfg = draccus.parse(MetaworldCollectConfig)
    record = collect_metaworld(cfg)
    print(f"collected {cfg.episodes} {cfg.task} episodes (expert success {record['expert_success_rate']:.0%}); "
          f"wrote {cfg.repo_id} to {cfg.root}")


if __name__ == "__main__":
    main()
