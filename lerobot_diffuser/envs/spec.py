"""Names and choices shared by the robosuite tasks, importable without importing robosuite or MuJoCo.

`configs.py` (imported by LeRobot's plugin discovery for every command) depends only on this and
on `tasks.py`, so registering `--env.type=robosuite` does not pay for, or print the warnings of, a
robosuite import. What differs between tasks is on each task's class in `tasks.py`.
"""

from lerobot_diffuser.envs.tasks import TASKS as _REGISTRY

TASKS = tuple(sorted(_REGISTRY))
STATE_NAMES = ["eef_x", "eef_y", "eef_z", "eef_qx", "eef_qy", "eef_qz", "eef_qw", "gripper_opening"]
ACTION_NAMES = {
    "OSC_POSITION": ["dx", "dy", "dz", "gripper"],
    "OSC_POSE": ["dx", "dy", "dz", "dax", "day", "daz", "gripper"],
}
OBS_TYPES = ("pixels_agent_pos", "state")
RENDER_QUALITIES = ("fast", "full")
