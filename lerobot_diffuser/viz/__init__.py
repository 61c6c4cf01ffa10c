"""Rerun visualisation of rollouts and plan records (`rerun_log`)."""

from lerobot_diffuser.viz.rerun_log import RolloutLogger, log_plan_record

__all__ = ["RolloutLogger", "log_plan_record"]
