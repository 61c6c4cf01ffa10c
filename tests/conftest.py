import os
from pathlib import Path

import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("WANDB_MODE", "disabled")

@pytest.fixture(scope="session")
def pusht_image_dataset(tmp_path_factory) -> Path:
    """A tiny real LeRobotDataset from LeRobot's pusht simulator: camera, state, action, reward, done,
    success, labelled with returns-to-go by lerobot-diffuser-label-returns."""
    from lerobot_diffuser.pusht_data import collect_and_label_pusht

    root = tmp_path_factory.mktemp("data") / "pusht_image"
    collect_and_label_pusht(root, episodes=3, max_steps=24, with_images=True)
    return root


@pytest.fixture(scope="session")
def pusht_state_dataset(tmp_path_factory) -> Path:
    """The same, state-only (agent position + environment state, no camera): the papers' setting."""
    from lerobot_diffuser.pusht_data import collect_and_label_pusht

    root = tmp_path_factory.mktemp("data") / "pusht_state"
    collect_and_label_pusht(root, episodes=3, max_steps=24, with_images=False)
    return root
