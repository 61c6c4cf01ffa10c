"""What LeRobot issue 2794 costs a planner: every `observation.*` key gets the same delta indices,
so a planner's window (history + horizon) loads horizon + n_obs_steps - 1 camera frames per sample
where Diffusion Policy loads n_obs_steps.

Writes a small real PushT image dataset (LeRobot's pusht simulator, images stored as PNG in the
parquet files, as our collectors do for small datasets) and times `LeRobotDataset.__getitem__`
with each policy's delta timestamps.

    python benchmarks/bench_data_loading.py [--samples 200]
"""

import argparse
import tempfile
import time
from pathlib import Path

from lerobot.configs import FeatureType, PolicyFeature
from lerobot.datasets import (
    LeRobotDataset,
    LeRobotDatasetMetadata,
    resolve_delta_timestamps,
)
from lerobot.policies.diffusion.configuration_diffusion import DiffusionConfig

from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig
from lerobot_diffuser.pusht_data import collect_pusht

REPO_ID = "local/pusht_bench"


def samples_per_s(config, root: Path, samples: int) -> float:
    meta = LeRobotDatasetMetadata(REPO_ID, root=root)
    dataset = LeRobotDataset(REPO_ID, root=root, delta_timestamps=resolve_delta_timestamps(config, meta))
    indices = [i % len(dataset) for i in range(0, samples * 7, 7)]
    dataset[indices[0]]
    start = time.perf_counter()
    for i in indices:
        dataset[i]
    return samples / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=200)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp) / "pusht"
        collect_pusht(root, repo_id=REPO_ID, episodes=10, max_steps=60, with_images=True)
        common = dict(device="cpu", horizon=16, n_obs_steps=2, n_action_steps=8)
        configs = {
            "diffusion_policy (2 frames)": DiffusionConfig(**common, pretrained_backbone_weights=None),
            "diffuser / decision_diffuser (17 frames)": DiffuserConfig(**common),
        }
        for config in configs.values():
            config.input_features = {"observation.image": PolicyFeature(type=FeatureType.VISUAL, shape=(3, 96, 96))}
        rates = {name: samples_per_s(config, root, args.samples) for name, config in configs.items()}
    for name, rate in rates.items():
        print(f"{name:42s} {rate:7.1f} samples/s")


if __name__ == "__main__":
    main()
