"""Data loading per training sample: the planners against Diffusion Policy, before and after the
per-feature windows that fix LeRobot issue 2794 for them, and with LeRobot's windowed query or the
one-column views of `lerobot_diffuser.compat.dataset_queries`.

LeRobot gives every `observation.*` key the same delta indices, so with LeRobot's own windows a
planner (history + horizon) loaded horizon + n_obs_steps - 1 camera frames per sample where
Diffusion Policy loads n_obs_steps, and queried both return labels over the whole window.
`lerobot_diffuser.compat.training_windows` gives cameras their history only and the
labels their current frame (what `lerobot-train` now does for a planner).

Writes small real PushT datasets (LeRobot's pusht simulator; images stored as PNG in the parquet
files, as our collectors do for small datasets), labels them with returns, and times
`LeRobotDataset.__getitem__` with each policy's delta timestamps, one process.

    python benchmarks/bench_data_loading.py [--samples 300]
"""

import argparse
import os
import platform
import tempfile
import time
from pathlib import Path

import torch
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.datasets import LeRobotDataset, LeRobotDatasetMetadata
from lerobot.policies.diffusion.configuration_diffusion import DiffusionConfig

from lerobot_diffuser.compat import dataset_queries, training_windows
from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import (
    DecisionDiffuserConfig,
)
from lerobot_diffuser.pusht_data import collect_and_label_pusht

REPO_ID = "local/pusht_bench"


def samples_per_s(dataset: LeRobotDataset, samples: int) -> float:
    indices = [i % len(dataset) for i in range(0, samples * 7, 7)]
    dataset[indices[0]]
    start = time.perf_counter()
    for i in indices:
        dataset[i]
    return samples / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=300)
    args = parser.parse_args()
    torch.set_num_threads(1)
    common = dict(device="cpu", horizon=16, n_obs_steps=2, n_action_steps=8)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for with_images in (True, False):
            root = Path(tmp) / f"pusht_{'image' if with_images else 'state'}"
            collect_and_label_pusht(root, repo_id=REPO_ID, episodes=10, max_steps=60, with_images=with_images)
            meta = LeRobotDatasetMetadata(REPO_ID, root=root)
            diffusion = DiffusionConfig(**common, pretrained_backbone_weights=None)
            planner = DecisionDiffuserConfig(**common)
            if with_images:
                diffusion.input_features = {"observation.image": PolicyFeature(type=FeatureType.VISUAL, shape=(3, 96, 96))}
            lerobot_windows = training_windows._lerobot_resolve_delta_timestamps
            planner_windows = training_windows.resolve_delta_timestamps(planner, meta)
            variants = {  # name: (delta timestamps, LeRobot's own windowed query)
                "diffusion_policy, as shipped": (lerobot_windows(diffusion, meta), True),
                "planner, as shipped (issue 2794)": (lerobot_windows(planner, meta), True),
                "planner, per-feature windows": (planner_windows, True),
                "diffusion_policy, one-column queries": (lerobot_windows(diffusion, meta), False),
                "planner, per-feature windows + one-column queries": (planner_windows, False),
            }
            for name, (deltas, shipped_query) in variants.items():
                # A plain dict takes LeRobot's query; the opt-in gives any dataset the one-column one.
                os.environ[dataset_queries.OPT_IN] = "0" if shipped_query else "1"
                dataset = LeRobotDataset(REPO_ID, root=root, delta_timestamps=dict(deltas))
                frames = {key: len(value) for key, value in deltas.items()}
                rows.append((with_images, name, samples_per_s(dataset, args.samples), frames))
            os.environ.pop(dataset_queries.OPT_IN)
    for with_images, name, rate, frames in rows:
        print(f"{'camera' if with_images else 'state-only':10s} {name:50s} {rate:7.1f} samples/s  frames per key {frames}")
    print(f"machine: {platform.processor() or platform.machine()}, one process, torch {torch.__version__}")


if __name__ == "__main__":
    main()
