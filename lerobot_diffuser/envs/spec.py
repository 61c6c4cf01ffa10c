"""Names and choices of the robosuite tasks, importable without importing robosuite or MuJoCo.

`configs.py` (imported by LeRobot's plugin discovery for every command) depends only on this, so
registering `--env.type=robosuite` does not pay for, or print the warnings of, a robosuite import.
"""

TASKS = ("Lift", "ObstacleReach")
TASK_DESCRIPTIONS = {
    "Lift": "Lift the red cube off the table.",
    "ObstacleReach": "Bring the gripper to the green target behind the obstacle without touching the obstacle.",
}
STATE_NAMES = ["eef_x", "eef_y", "eef_z", "eef_qx", "eef_qy", "eef_qz", "eef_qw", "gripper_opening"]
ENV_STATE_NAMES = {
    "Lift": ["cube_x", "cube_y", "cube_z", "cube_qx", "cube_qy", "cube_qz", "cube_qw"],
    "ObstacleReach": ["target_x", "target_y", "target_z", "obstacle_x", "obstacle_y", "obstacle_z"],
}
ACTION_NAMES = {
    "OSC_POSITION": ["dx", "dy", "dz", "gripper"],
    "OSC_POSE": ["dx", "dy", "dz", "dax", "day", "daz", "gripper"],
}
OBS_TYPES = ("pixels_agent_pos", "state")
RENDER_QUALITIES = ("fast", "full")
