from typing import Any

import torch
from lerobot.processor import PolicyAction, PolicyProcessorPipeline, make_default_pre_post_processors

from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig


def make_diffuser_pre_post_processors(
    config: DiffuserConfig, dataset_stats: dict[str, dict[str, torch.Tensor]] | None = None
) -> tuple[PolicyProcessorPipeline[dict[str, Any], dict[str, Any]], PolicyProcessorPipeline[PolicyAction, PolicyAction]]:
    """LeRobot's default pipelines (rename, normalise, batch, device / unnormalise the action), as
    Diffusion Policy uses. The returns-to-go label is not in `input_features` (it is a condition),
    so it passes through unnormalised."""
    return make_default_pre_post_processors(config, dataset_stats)
