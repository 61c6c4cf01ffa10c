"""Small real PushT datasets for the demo and the tests, written with LeRobot's own dataset API.

The data comes from LeRobot's `pusht` simulator (gym-pusht) driven by a scripted pusher: walk to
the side of the T opposite the goal, then push it towards the goal, with Gaussian action noise.
It is not an expert that solves PushT; it gives real, reproducible, pusht-shaped episodes
(image 96x96, agent position, 2-d position actions) that `lerobot-eval --env.type=pusht` can
close the loop on. Each frame also carries a discounted return-to-go of the env's coverage reward,
normalised to [0, 1] over the dataset, under `observation.return_to_go` (the key Decision Diffuser
reads; see `lerobot-diffuser-label-returns` for labelling arbitrary datasets).
"""

from pathlib import Path

import gym_pusht  # noqa: F401  (registers gym_pusht/PushT-v0)
import gymnasium as gym
import numpy as np
from lerobot.datasets.lerobot_dataset import LeRobotDataset
from lerobot.utils.constants import ACTION, OBS_ENV_STATE, OBS_IMAGE, OBS_STATE

RETURN_KEY = "observation.return_to_go"
GOAL_XY = np.array([256.0, 256.0])


def _features(with_images: bool, label_returns: bool) -> dict:
    features = {
        OBS_STATE: {"dtype": "float32", "shape": (2,), "names": ["x", "y"]},
        ACTION: {"dtype": "float32", "shape": (2,), "names": ["x", "y"]},
        "next.reward": {"dtype": "float32", "shape": (1,), "names": None},
        "next.done": {"dtype": "bool", "shape": (1,), "names": None},
        "next.success": {"dtype": "bool", "shape": (1,), "names": None},
    }
    if label_returns:
        features[RETURN_KEY] = {"dtype": "float32", "shape": (1,), "names": None}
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
    discount: float = 0.99,
    action_noise: float = 8.0,
    label_returns: bool = True,
) -> LeRobotDataset:
    obs_type = "pixels_agent_pos" if with_images else "environment_state_agent_pos"
    env = gym.make("gym_pusht/PushT-v0", obs_type=obs_type, render_mode="rgb_array", max_episode_steps=max_steps)
    dataset = LeRobotDataset.create(repo_id, fps=10, features=_features(with_images, label_returns), root=root, use_videos=False)
    rng = np.random.default_rng(seed)
    episode_frames, raw_returns = [], []
    for episode in range(episodes):
        observation, info = env.reset(seed=seed + episode)
        frames, rewards = [], []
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
            frames.append(frame)
            rewards.append(reward)
            observation = next_observation
            if terminated or truncated:
                break
        # Discounted return-to-go, R_t = r_t + discount * R_{t+1}.
        returns = np.zeros(len(rewards), dtype=np.float64)
        running = 0.0
        for t in reversed(range(len(rewards))):
            running = rewards[t] + discount * running
            returns[t] = running
        episode_frames.append(frames)
        raw_returns.append(returns)
    low = min(r.min() for r in raw_returns)
    high = max(r.max() for r in raw_returns)
    for frames, returns in zip(episode_frames, raw_returns, strict=True):
        for frame, value in zip(frames, returns, strict=True):
            if label_returns:
                frame[RETURN_KEY] = np.array([(value - low) / max(high - low, 1e-8)], dtype=np.float32)
            dataset.add_frame({**frame, "task": "Push the T-shaped block onto the target."})
        dataset.save_episode()
    dataset.finalize()
    env.close()
    return dataset
