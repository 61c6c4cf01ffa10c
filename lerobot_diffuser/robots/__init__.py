"""A simulated robot and its scripted operator for LeRobot's robot commands.

`--robot.type=robosuite_panda` (`RobosuitePanda`) and `--teleop.type=robosuite_expert`
(`RobosuiteExpert`). LeRobot builds a robot or teleoperator of a plugin by finding the class named
like its config (without "Config") in the config's package: this one."""

from lerobot_diffuser.robots.config_robosuite_panda import RobosuiteExpertConfig, RobosuitePandaConfig
from lerobot_diffuser.robots.robosuite_expert import RobosuiteExpert
from lerobot_diffuser.robots.robosuite_panda import RobosuitePanda

__all__ = ["RobosuiteExpert", "RobosuiteExpertConfig", "RobosuitePanda", "RobosuitePandaConfig"]
