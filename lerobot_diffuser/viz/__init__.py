"""Rerun visualisation of rollouts and plan records (`rerun_log`)."""

from lerobot_diffuser.viz.rerun_log import RolloutLogger, candidate_verdicts, log_plan_record

__all__ = ["RolloutLogger", "candidate_verdicts", "log_plan_record"]
