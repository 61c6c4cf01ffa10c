"""The dataset card of a collected dataset (Hub README.md with a YAML header).

It is LeRobot's own card (`create_lerobot_dataset_card`, the one `LeRobotDataset.push_to_hub`
writes) with a description built from `meta/collection.json` and `meta/collection_episodes.jsonl`:
fps, features and shapes, episodes and frames, the expert's modes and proportions, the reward
specification, success and collision rates, and the command that reproduces the dataset. The
collector saves it as `<root>/README.md`; `push_to_hub` regenerates the same card from the same
arguments (`card_kwargs`), so the pushed README says the same thing.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from lerobot.datasets.io_utils import load_info
from lerobot.datasets.utils import create_lerobot_dataset_card

LICENSE = "apache-2.0"


def card_tags(task: str) -> list[str]:
    return ["lerobot-diffuser", "robosuite", "simulation", "scripted-expert", task]


def card_kwargs(collection: dict, episodes: list[dict]) -> dict:
    """Keyword arguments for `LeRobotDataset.push_to_hub` (and `create_lerobot_dataset_card`)."""
    return {
        "tags": card_tags(collection["task"]),
        "license": LICENSE,
        "dataset_description": describe_collection(collection, episodes),
    }


def write_card(root: Path, repo_id: str, collection: dict, episodes: list[dict]) -> Path:
    card = create_lerobot_dataset_card(dataset_info=load_info(root), repo_id=repo_id, **card_kwargs(collection, episodes))
    path = Path(root) / "README.md"
    card.save(path)
    return path


def _pct(x: float) -> str:
    return f"{100.0 * x:.1f}%"


def _episode_end(env: dict, hold_steps: int, after_success: str) -> str:
    if not env["terminate_on_success"]:
        return "runs to the cap"
    if not hold_steps:
        return "ends on success: the last frame is the observation before the successful action"
    return f"goes on for {hold_steps} frames after success, {after_success}"


def describe_collection(collection: dict, episodes: list[dict]) -> str:
    n_episodes = len(episodes)
    n_frames = int(sum(e["length"] for e in episodes))
    success = np.array([e["success"] for e in episodes], dtype=bool)
    collided = np.array([e["n_collisions"] > 0 for e in episodes], dtype=bool)
    collision_frames = int(sum(e["n_collisions"] for e in episodes))
    env, expert, reward = collection["env"], collection["expert"], collection["reward"]
    hold_steps = collection.get("settings", {}).get("hold_steps", 0)
    # Collections recorded before the record named it say only that the expert went on.
    after_success = collection.get("after_success", "the expert acting on")
    lines = [
        f"Scripted-expert demonstrations of the robosuite task **{collection['task']}** "
        f"(Panda, robosuite {collection['versions']['robosuite']}, MuJoCo {collection['versions']['mujoco']}), "
        "written by `lerobot-diffuser-collect` (the lerobot-diffuser plugin) as a LeRobotDataset v3.",
        "",
        f"- **Task string:** \"{collection['task_description']}\"",
        f"- **Episodes:** {n_episodes}  **Frames:** {n_frames}  **fps:** {env['fps']} "
        f"(one frame per control step; episode cap {env['episode_length']} steps, "
        f"{_episode_end(env, hold_steps, after_success)})",
        f"- **Seeds:** episode i resets the env with seed {collection['seed']} + i",
        f"- **Success rate:** {_pct(success.mean()) if n_episodes else 'n/a'} of episodes",
        f"- **Collision rate:** {_pct(collided.mean()) if n_episodes else 'n/a'} of episodes have "
        f"{collection['collision_meaning']} at some step; {_pct(collision_frames / max(n_frames, 1))} of frames",
        f"- **Reproduce:** `{collection['command']}`",
        "",
        "### Features",
        "",
        "| key | dtype | shape | meaning |",
        "|---|---|---|---|",
    ]
    for key, ft in collection["features"].items():
        names = ft.get("names")
        meaning = collection["feature_meanings"].get(key, "")
        if isinstance(names, list) and names and key not in collection["feature_meanings"]:
            meaning = ", ".join(names)
        lines.append(f"| `{key}` | {ft['dtype']} | {tuple(ft['shape'])} | {meaning} |")
    lines += [
        "",
        f"Action space: robosuite `{env['controller']}` delta commands in [-1, 1] "
        "(1 unit = 5 cm of controller goal offset; gripper -1 open, +1 closed).",
        "",
        "### Reward specification (`next.reward`)",
        "",
        f"r_t = {reward['success_reward']:g} * success_t - {reward['time_penalty']:g} "
        f"- {reward['collision_penalty']:g} * collision_t, where success_t is the task's success check "
        f"after step t and collision_t means {collection['collision_meaning']} on any physics sub-step of step t.",
        "",
        "### Expert modes",
        "",
        f"Each episode draws one mode i.i.d. from the proportions below; position commands get Gaussian "
        f"noise with std {expert['noise_std']:g} action units. Modes are described in "
        "`lerobot_diffuser/data/experts.py`; the mode of every episode is in "
        "[meta/collection_episodes.jsonl](meta/collection_episodes.jsonl).",
        "",
        "| mode | proportion | episodes | success | episodes with collision | mean length | mean return |",
        "|---|---|---|---|---|---|---|",
    ]
    for mode, proportion in expert["proportions"].items():
        mine = [e for e in episodes if e["mode"] == mode]
        if mine:
            stats = [
                str(len(mine)),
                _pct(np.mean([e["success"] for e in mine])),
                _pct(np.mean([e["n_collisions"] > 0 for e in mine])),
                f"{np.mean([e['length'] for e in mine]):.1f}",
                f"{np.mean([e['return'] for e in mine]):.3f}",
            ]
        else:
            stats = ["0", "-", "-", "-", "-"]
        lines.append(f"| {mode} | {proportion:.2f} | " + " | ".join(stats) + " |")
    return "\n".join(lines)
