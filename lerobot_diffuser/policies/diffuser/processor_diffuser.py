"""LeRobot's factory resolves `make_diffuser_pre_post_processors` in this module by name."""

from lerobot_diffuser.policies.common.processor import make_planner_pre_post_processors

make_diffuser_pre_post_processors = make_planner_pre_post_processors
