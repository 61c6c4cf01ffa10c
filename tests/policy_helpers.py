"""Build a planner policy and a processed training batch from a dataset, the way lerobot-train does."""

from pathlib import Path

import torch
from lerobot.datasets import LeRobotDataset, LeRobotDatasetMetadata
from lerobot.policies.factory import make_policy, make_pre_post_processors

from lerobot_diffuser.compat.training_windows import resolve_delta_timestamps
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


def current_observation(batch: dict, n_obs_steps: int = 2) -> dict:
    """The current frame of a training batch, as an env observation after the preprocessor.

    Windowed keys (those with a padding mask) start with the history; the others (return labels,
    which lerobot-train loads unwindowed for a planner) are the current frame already."""
    keys = [k for k in batch if k.startswith("observation.") and not k.endswith("_is_pad")]
    return {k: batch[k][:, n_obs_steps - 1] if f"{k}_is_pad" in batch else batch[k] for k in keys}
