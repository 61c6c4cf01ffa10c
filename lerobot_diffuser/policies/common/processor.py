from typing import Any

import torch
from lerobot.processor import (
    PolicyAction,
    PolicyProcessorPipeline,
    make_default_pre_post_processors,
)

from lerobot_diffuser.policies.common.configuration_planner import PlannerConfig


def make_planner_pre_post_processors(
    config: PlannerConfig, dataset_stats: dict[str, dict[str, torch.Tensor]] | None = None
) -> tuple[PolicyProcessorPipeline[dict[str, Any], dict[str, Any]], PolicyProcessorPipeline[PolicyAction, PolicyAction]]:
    """LeRobot's default pipelines, as Diffusion Policy uses: rename, normalise, batch, device on the
    way in; unnormalise the action on the way out. The returns-to-go label is not in
    `input_features` (it is a condition, see `PlannerConfig.take_condition_feature`), so it passes
    through unnormalised."""
    return make_default_pre_post_processors(config, dataset_stats)
