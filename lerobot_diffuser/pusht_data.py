"""Small real PushT datasets for the demo and the tests, written with LeRobot's own dataset API.

The data comes from LeRobot's `pusht` simulator (gym-pusht) driven by a scripted pusher: walk to
the side of the T opposite the goal, then push it towards the goal, with Gaussian action noise.
It is not an expert that solves PushT; it gives real, reproducible, pusht-shaped episodes
(image 96x96, agent position, 2-d position actions) that `lerobot-eval --env.type=pusht` can
close the loop on. `collect_and_label_pusht` then labels it with the project's own return labeller
(`lerobot-diffuser-label-returns`, reward spec `dataset`: PushT's coverage reward), which adds
`observation.return_to_go` and `observation.episode_return` (the condition Decision Diffuser reads by
default), and `meta/returns.json`.
"""

from pathlib import Path

import gym_pusht  # noqa: F401  (registers gym_pusht/PushT-v0)
import gymnasium as gym
import numpy as np
from lerobot.datasets.lerobot_dataset import LeRobotDataset
from lerobot.utils.constants import ACTION, OBS_ENV_STATE, OBS_IMAGE, OBS_STATE

from lerobot_diffuser.returns.label import LabelReturnsConfig, label_returns
from lerobot_diffuser.returns.specs import DatasetReward

GOAL_XY = np.array([256.0, 256.0])


def _features(with_images: bool) -> dict:
    features = {
        OBS_STATE: {"dtype": "float32", "shape": (2,), "names": ["x", "y"]},
        ACTION: {"dtype": "float32", "shape": (2,), "names": ["x", "y"]},
        "next.reward": {"dtype": "float32", "shape": (1,), "names": None},
        "next.done": {"dtype": "bool", "shape": (1,), "names": None},
        "next.success": {"dtype": "bool", "shape": (1,), "names": None},
    }
    if with_images:
        features[OBS_IMAGE] = {"dtype": "image", "shape": (96, 96, 3), "names": ["height", "width", "channels"]}
    else:
        features[OBS_ENV_STATE] = {"dtype": "float32", "shape": (16,), "names": None}
    return features


def scripted_push_action(agent_xy: np.ndarray, block_xy: np.ndarray, rng: np.random.Generator, noise: float) -> np.ndarray:
    to_goal = GOAL_XY - block_xy
    direction = to_goal / (np.linalg.norm(to_goal) + 1e-6)
    behind = block_xy - 60.0 * direction
    target = behind if np.linalg.norm(agent_xy - behind) > 20.0 else block_xy + 40.0 * direction
    step = target - agent_xy
    step = step / max(1.0, np.linalg.norm(step) / 40.0)  # at most 40 px per step
    return np.clip(agent_xy + step + rng.normal(0.0, noise, 2), 0.0, 512.0).astype(np.float32)


def collect_pusht(
    root: str | Path,
    repo_id: str = "local/pusht_scripted",
    episodes: int = 4,
    max_steps: int = 40,
    seed: int = 0,
    with_images: bool = True,
    action_noise: float = 8.0,
) -> LeRobotDataset:
    obs_type = "pixels_agent_pos" if with_images else "environment_state_agent_pos"
    env = gym.make("gym_pusht/PushT-v0", obs_type=obs_type, render_mode="rgb_array", max_episode_steps=max_steps)
    dataset = LeRobotDataset.create(repo_id, fps=10, features=_features(with_images), root=root, use_videos=False)
    rng = np.random.default_rng(seed)
    for episode in range(episodes):
        observation, info = env.reset(seed=seed + episode)
        for _ in range(max_steps):
            action = scripted_push_action(observation["agent_pos"], info["block_pose"][:2], rng, action_noise)
            next_observation, reward, terminated, truncated, info = env.step(action)
            frame = {OBS_STATE: observation["agent_pos"].astype(np.float32), ACTION: action}
            if with_images:
                frame[OBS_IMAGE] = observation["pixels"]
            else:
                frame[OBS_ENV_STATE] = observation["environment_state"].astype(np.float32)
            frame["next.reward"] = np.array([reward], dtype=np.float32)
            frame["next.done"] = np.array([terminated or truncated])
            frame["next.success"] = np.array([bool(info["is_success"])])
            dataset.add_frame({**frame, "task": "Push the T-shaped block onto the target."})
            observation = next_observation
            if terminated or truncated:
                break
        dataset.save_episode()
    dataset.finalize()
    env.close()
    return dataset


def collect_and_label_pusht(root: str | Path, repo_id: str = "local/pusht_scripted", discount: float = 0.99, **collect_kwargs) -> Path:
    """Collect raw episodes into `<root>_raw`, then write the labelled dataset to `root` (returned)."""
    root = Path(root)
    collect_pusht(root.parent / f"{root.name}_raw", repo_id=f"{repo_id}_raw", **collect_kwargs)
    label_returns(
        LabelReturnsConfig(
            repo_id=f"{repo_id}_raw",
            root=str(root.parent / f"{root.name}_raw"),
            output_repo_id=repo_id,
            output_root=str(root),
            reward=DatasetReward(),
            discount=discount,
        ),
        progress=False,
    )
    return root
