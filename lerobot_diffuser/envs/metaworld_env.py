"""LeRobot's `MetaworldEnv` (the env of `lerobot-eval --env.type=metaworld`) with what an evaluation panel
needs, for `--env.type=metaworld_eval` (envs/configs.py):

- one JSON line per finished episode in `episode_log` (seed, steps, success, and Meta-World's own
  `obj_to_target` distance after the first step, at its closest and at the end), which the failure labels
  of `lerobot-diffuser-metaworld` read: lerobot-eval keeps only the return and success of an episode;
- `pixel_noise`: Gaussian camera noise in uint8 levels, drawn from the episode's seed (the perturbation row);
- `render()` returns the frame the policy was just given (before the noise) instead of drawing the same
  camera again: lerobot-eval renders its first episodes for videos, and on a CPU the drawing is most of a
  step's cost (the physics about 1 ms).

The observation, camera, action and success are LeRobot's: nothing else is changed.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from lerobot.envs.metaworld import TASK_DESCRIPTIONS, MetaworldEnv


def check_task(task: str, flag: str = "--task") -> str:
    """The task's description; a name that is not one of Meta-World's tasks in one line."""
    if task not in TASK_DESCRIPTIONS:
        names = sorted(TASK_DESCRIPTIONS)
        raise ValueError(
            f"{flag}={task}: not a Meta-World task of this LeRobot; expected one of its {len(names)} names, e.g. "
            f"{', '.join(names[:3])} (lerobot/envs/metaworld_config.json lists them)."
        )
    return TASK_DESCRIPTIONS[task]


class MetaworldEvalEnv(MetaworldEnv):
    def __init__(self, task: str, pixel_noise: float = 0.0, episode_log: str = "", episode_length: int = 500):
        super().__init__(task, obs_type="pixels_agent_pos")
        self._pixel_noise = float(pixel_noise)
        self._episode_log = Path(episode_log) if episode_log else None
        self._episode_length = int(episode_length)
        self._rng = np.random.default_rng()
        self._frame = None
        self._record = None

    def _observe(self, observation: dict) -> dict:
        self._frame = observation["pixels"]
        if self._pixel_noise > 0:
            noisy = observation["pixels"].astype(np.float32) + self._rng.normal(0.0, self._pixel_noise, observation["pixels"].shape)
            observation = {**observation, "pixels": np.clip(np.rint(noisy), 0, 255).astype(np.uint8)}
        return observation

    def reset(self, seed: int | None = None, **kwargs):
        observation, info = super().reset(seed=seed, **kwargs)
        if seed is not None:  # a new episode of the panel (LeRobot's env also resets itself, unseeded, on success)
            self._rng = np.random.default_rng(seed)
            self._record = {"task": self.task, "seed": int(seed), "steps": 0, "success": False}
        return self._observe(observation), info

    def step(self, action: np.ndarray):
        observation, reward, terminated, truncated, info = super().step(action)
        record = self._record
        if record is not None:
            record["steps"] += 1
            record["success"] = record["success"] or bool(info["is_success"])
            distance = float(info["obj_to_target"])
            record.setdefault("first_distance", distance)
            record["closest_distance"] = min(record.get("closest_distance", distance), distance)
            record["final_distance"] = distance
            if terminated or truncated or record["steps"] >= self._episode_length:
                self._finish(record)
        return self._observe(observation), reward, terminated, truncated, info

    def _finish(self, record: dict) -> None:
        self._record = None
        if self._episode_log is not None:
            with self._episode_log.open("a") as log:  # one short line per write: workers append whole lines
                log.write(json.dumps(record) + "\n")

    def render(self) -> np.ndarray:
        return super().render() if self._frame is None else self._frame.copy()
