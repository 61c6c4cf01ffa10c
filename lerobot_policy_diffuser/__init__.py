"""Discovery shim: LeRobot imports this module by the distribution's name and it registers everything."""

import lerobot_diffuser  # noqa: F401
