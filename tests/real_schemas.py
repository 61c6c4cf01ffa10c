"""Tiny LeRobotDatasets, written with LeRobot's own API, whose schemas copy public LeRobot datasets'
`meta/info.json` (keys, dtypes, shapes, names, fps, video or image storage). The values are smooth
random walks and synthetic frames: what matters here is the schema a user's dataset arrives with.

| schema | copied from | state / action | cameras | fps | reward / success |
|---|---|---|---|---|---|
| so101 | a `lerobot-record` SO-101 follower recording (e.g. lerobot/svla_so101_pickplace) | 6 joints (`shoulder_pan.pos` ...) | `up`, `side`: video 480x640 | 30 | none |
| aloha | lerobot/aloha_static_* (ALOHA, bimanual) | 14 joints (`left_waist` ...) | `cam_high`, `cam_low`, `cam_left_wrist`, `cam_right_wrist`: video 480x640 | 50 | none |
| pusht | lerobot/pusht | 2 (`motor_0`, `motor_1`) | `observation.image`: video 96x96 | 10 | `next.reward`, `next.done`, `next.success` |
| libero | LIBERO in LeRobot's layout (e.g. HuggingFaceVLA/libero) | state 8, action 7 | `image`, `wrist_image`: image 256x256 | 10 | `next.done`; one language task per episode |
"""

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from lerobot.datasets.lerobot_dataset import LeRobotDataset

SO101_JOINTS = ["shoulder_pan.pos", "shoulder_lift.pos", "elbow_flex.pos", "wrist_flex.pos", "wrist_roll.pos", "gripper.pos"]
ALOHA_ARM = ["waist", "shoulder", "elbow", "forearm_roll", "wrist_angle", "wrist_rotate", "gripper"]
ALOHA_JOINTS = [f"{side}_{joint}" for side in ("left", "right") for joint in ALOHA_ARM]


def _vector(names: list[str] | int) -> dict:
    n = names if isinstance(names, int) else len(names)
    return {"dtype": "float32", "shape": (n,), "names": None if isinstance(names, int) else names}


def _camera(dtype: str, height: int, width: int) -> dict:
    return {"dtype": dtype, "shape": (height, width, 3), "names": ["height", "width", "channels"]}


def _flag() -> dict:
    return {"dtype": "bool", "shape": (1,), "names": None}


@dataclass
class Schema:
    name: str
    repo_id: str
    fps: int
    state: list[str] | int
    action: list[str] | int
    cameras: dict[str, tuple[str, int, int]]  # feature key -> (dtype, height, width)
    extra: dict[str, dict] = field(default_factory=dict)  # reward / done / success columns
    tasks: tuple[str, ...] = ("Pick the cube and place it in the box.",)
    # What lerobot-diffuser-label-returns needs on this data (flags after --repo_id/--root/--output_*).
    label_flags: tuple[str, ...] = ()

    @property
    def features(self) -> dict:
        features = {"observation.state": _vector(self.state), "action": _vector(self.action)}
        features.update({key: _camera(*spec) for key, spec in self.cameras.items()})
        return {**features, **self.extra}

    @property
    def action_dim(self) -> int:
        return self.features["action"]["shape"][0]


SCHEMAS = {
    "so101": Schema(
        "so101", "you/so101_pick_place", 30, SO101_JOINTS, SO101_JOINTS,
        {"observation.images.up": ("video", 480, 640), "observation.images.side": ("video", 480, 640)},
        # No reward and no success column: a recording declares which episodes succeeded.
        label_flags=("--reward.type=sparse_success", "--reward.successful_episodes=[0,1]"),
    ),
    "aloha": Schema(
        "aloha", "you/aloha_insertion", 50, ALOHA_JOINTS, ALOHA_JOINTS,
        {f"observation.images.{cam}": ("video", 480, 640) for cam in ("cam_high", "cam_low", "cam_left_wrist", "cam_right_wrist")},
        label_flags=("--reward.type=composite", "--reward.successful_episodes=[1]", "--reward.collision_penalty=0"),
    ),
    "pusht": Schema(
        "pusht", "you/pusht", 10, ["motor_0", "motor_1"], ["motor_0", "motor_1"],
        {"observation.image": ("video", 96, 96)},
        extra={"next.reward": {"dtype": "float32", "shape": (1,), "names": None}, "next.done": _flag(), "next.success": _flag()},
        tasks=("Push the T-shaped block onto the T-shaped target.",),
        label_flags=("--reward.type=dataset",),
    ),
    "libero": Schema(
        "libero", "you/libero_spatial", 10, 8, 7,
        {"observation.images.image": ("image", 256, 256), "observation.images.wrist_image": ("image", 256, 256)},
        extra={"next.done": _flag()},
        tasks=("pick up the black bowl and place it on the plate", "open the top drawer of the cabinet"),
        label_flags=("--reward.type=sparse_success", "--reward.successful_episodes=[0,1]"),
    ),
}


def build(schema: Schema, root: Path, episodes: int = 2, frames: int = 20, seed: int = 0) -> Path:
    """Write `episodes` episodes of `frames` frames with LeRobot's dataset API; returns `root`."""
    rng = np.random.default_rng(seed)
    has_video = any(dtype == "video" for dtype, *_ in schema.cameras.values())
    dataset = LeRobotDataset.create(schema.repo_id, fps=schema.fps, features=schema.features, root=root, use_videos=has_video)
    state_dim, action_dim = schema.features["observation.state"]["shape"][0], schema.action_dim
    for episode in range(episodes):
        state = rng.uniform(-1.0, 1.0, state_dim).astype(np.float32)
        for t in range(frames):
            action = state[:action_dim] + rng.normal(0, 0.05, action_dim)  # every schema here has action_dim <= state_dim
            frame = {"observation.state": state.copy(), "action": action.astype(np.float32)}
            for key, (_, height, width) in schema.cameras.items():
                shade = int(255 * (t + 1) / frames)
                image = np.full((height, width, 3), shade, dtype=np.uint8)
                image[: height // 2, : width // 2] = rng.integers(0, 255, 3, dtype=np.uint8)
                frame[key] = image
            last = t == frames - 1
            if "next.reward" in schema.extra:
                frame["next.reward"] = np.array([1.0 if last else 0.0], dtype=np.float32)
            if "next.done" in schema.extra:
                frame["next.done"] = np.array([last])
            if "next.success" in schema.extra:
                frame["next.success"] = np.array([last and episode == 0])
            dataset.add_frame({**frame, "task": schema.tasks[episode % len(schema.tasks)]})
            state = state + rng.normal(0, 0.05, state_dim).astype(np.float32)
        dataset.save_episode()
    dataset.finalize()
    return root
