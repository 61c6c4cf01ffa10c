"""Build a planner policy and a processed training batch from a dataset, the way lerobot-train does."""

from pathlib import Path

import torch
from lerobot.datasets import (
    LeRobotDataset,
    LeRobotDatasetMetadata,
    resolve_delta_timestamps,
)
from lerobot.policies.factory import make_policy, make_pre_post_processors

from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import (
    DecisionDiffuserConfig,
)
from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig

REPO_ID = "local/pusht_scripted"
TINY = dict(
    device="cpu", down_dims=(16, 32), horizon=8, n_action_steps=4, diffusion_step_embed_dim=16,
    spatial_softmax_num_keypoints=8, inverse_dynamics_hidden_dim=32,
)


def make_config(policy_type: str, **overrides):
    config_class = {"diffuser": DiffuserConfig, "decision_diffuser": DecisionDiffuserConfig}[policy_type]
    fields = {**TINY, **overrides}
    if policy_type == "diffuser":
        fields.pop("inverse_dynamics_hidden_dim")
    return config_class(**fields)


def policy_and_batch(policy_type: str, root: Path, batch_size: int = 8, **overrides):
    config = make_config(policy_type, **overrides)
    meta = LeRobotDatasetMetadata(REPO_ID, root=root)
    policy = make_policy(config, ds_meta=meta)
    preprocessor, postprocessor = make_pre_post_processors(config, dataset_stats=meta.stats)
    dataset = LeRobotDataset(REPO_ID, root=root, delta_timestamps=resolve_delta_timestamps(config, meta))
    raw = next(iter(torch.utils.data.DataLoader(dataset, batch_size=batch_size, shuffle=False)))
    return policy, preprocessor(raw), preprocessor, postprocessor, dataset
