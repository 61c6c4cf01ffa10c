"""The task's scripted expert as a LeRobot `Teleoperator` of a simulated `robosuite_panda`.

A teleoperator reads a leader arm; this one reads the simulated scene instead (the expert of
`lerobot-diffuser-collect`, with the same noise and modes), so `lerobot-record` records our
tasks through LeRobot's own recorder. It must run in the process of the robot it operates (it finds
it by `--teleop.robot_id`, which is the robot's `--robot.id`). In each new scene it draws a mode and
a speed; once the scene's task has succeeded it holds, as `lerobot-diffuser-collect --hold_steps` does.
"""

from __future__ import annotations

import numpy as np
from lerobot.teleoperators.teleoperator import Teleoperator

from lerobot_diffuser.robots import robosuite_panda
from lerobot_diffuser.robots.config_robosuite_panda import ACTION_KEYS, RobosuiteExpertConfig


class RobosuiteExpert(Teleoperator):
    config_class = RobosuiteExpertConfig
    name = "robosuite_expert"

    def __init__(self, config: RobosuiteExpertConfig):
        super().__init__(config)
        self.config = config
        self._connected = False
        self._robot = None
        self._expert = None
        self._scene = None
        self.modes: list[str] = []

    @property
    def action_features(self) -> dict:
        return dict.fromkeys(ACTION_KEYS, float)

    @property
    def feedback_features(self) -> dict:
        return {}

    @property
    def is_connected(self) -> bool:
        return self._connected

    @property
    def is_calibrated(self) -> bool:
        return True

    def connect(self, calibrate: bool = True) -> None:
        # lerobot-record connects the teleoperator before the robot: the robot is looked up at the first action.
        self._connected = True

    def calibrate(self) -> None:
        """Nothing to calibrate."""

    def configure(self) -> None:
        """Nothing to configure."""

    def _find_robot(self):
        robots = robosuite_panda.CONNECTED
        if self.config.robot_id is not None or len(robots) == 1:
            robot = robots.get(self.config.robot_id) if self.config.robot_id is not None else next(iter(robots.values()))
            if robot is not None:
                return robot
        ids = sorted(map(str, robots)) or ["none connected"]
        raise RuntimeError(
            f"--teleop.type=robosuite_expert found no robosuite_panda with --robot.id={self.config.robot_id!r} in this "
            f"process (connected: {', '.join(ids)}); run it with --robot.type=robosuite_panda and pass --teleop.robot_id "
            "to pick one of several."
        )

    def get_action(self) -> dict:
        if not self._connected:
            raise RuntimeError(f"{self} is not connected; call connect() first.")
        from lerobot_diffuser.data.experts import make_expert

        robot = self._find_robot()
        if self._expert is None or robot is not self._robot:
            self._robot, self._scene = robot, None
            self._expert = make_expert(robot.config.task, self.config.expert)
        if robot.scene_index != self._scene:
            self._scene = robot.scene_index
            rng = np.random.default_rng([self.config.seed, self._scene])
            self.modes.append(self._expert.reset(robot.scene_info(), rng))
        observation = robot.expert_observation()
        action = self._expert.hold(observation) if robot.scene_succeeded else self._expert.act(observation)
        return dict(zip(ACTION_KEYS, np.asarray(action, dtype=float).tolist(), strict=True))

    def send_feedback(self, feedback: dict) -> None:
        """A simulated operator needs no force feedback."""

    def disconnect(self) -> None:
        self._connected = False
        self._robot = None
