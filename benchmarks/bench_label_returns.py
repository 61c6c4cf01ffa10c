"""Frames/s of `lerobot-diffuser-label-returns` on a 100k-frame state-only dataset.

    .venv/bin/python benchmarks/bench_label_returns.py [--frames 100000] [--episode_length 200]

Builds the source dataset once (LeRobot's create / add_frame / save_episode; cached under
--workdir), then times the whole labelling (read, label, write the new dataset, stats, card) and,
separately, the label computation alone, to show that reading and writing dominate.
"""

import argparse
import shutil
import time
from pathlib import Path

import numpy as np
from lerobot.datasets import LeRobotDataset
from lerobot.utils.constants import ACTION, OBS_STATE, REWARD, SUCCESS

from lerobot_diffuser.returns.label import (
    LabelReturnsConfig,
    _compute_labels,
    _normalise,
    _read_frame_columns,
    label_returns,
)
from lerobot_diffuser.returns.specs import CompositeReward, SuccessSource

COLLISION = "next.collision"


def build_source(root: Path, frames: int, episode_length: int) -> None:
    scalar = {"shape": (1,), "names": None}
    features = {
        OBS_STATE: {"dtype": "float32", "shape": (10,), "names": None},
        ACTION: {"dtype": "float32", "shape": (4,), "names": None},
        REWARD: {"dtype": "float32", **scalar},
        SUCCESS: {"dtype": "bool", **scalar},
        COLLISION: {"dtype": "bool", **scalar},
    }
    dataset = LeRobotDataset.create("bench/source", fps=20, features=features, root=root, use_videos=False)
    rng = np.random.default_rng(0)
    for _ in range(frames // episode_length):
        states = rng.normal(size=(episode_length, 10)).astype(np.float32)
        actions = rng.normal(size=(episode_length, 4)).astype(np.float32)
        collisions = rng.random(episode_length) < 0.05
        for t in range(episode_length):
            dataset.add_frame({
                OBS_STATE: states[t],
                ACTION: actions[t],
                REWARD: np.array([rng.random()], dtype=np.float32),
                SUCCESS: np.array([t == episode_length - 1]),
                COLLISION: np.array([collisions[t]]),
                "task": "reach",
            })
        dataset.save_episode()
    dataset.finalize()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=100_000)
    parser.add_argument("--episode_length", type=int, default=200)
    parser.add_argument("--workdir", type=Path, default=Path("/tmp/lerobot_diffuser_bench_label_returns"))
    args = parser.parse_args()

    source = args.workdir / f"source_{args.frames}_{args.episode_length}"
    if not (source / "meta" / "info.json").is_file():
        shutil.rmtree(source, ignore_errors=True)
        build_source(source, args.frames, args.episode_length)
    output = args.workdir / "labelled"
    reward = CompositeReward(success_bonus=1.0, time_penalty=0.01, collision_penalty=0.5, dataset_reward_weight=0.1)
    cfg = LabelReturnsConfig(
        repo_id="bench/source", root=str(source), output_root=str(output), reward=reward, overwrite=True
    )

    start = time.perf_counter()
    result = label_returns(cfg, progress=False)
    total = time.perf_counter() - start

    start = time.perf_counter()
    table = _read_frame_columns(source, [REWARD, SUCCESS, COLLISION])
    read = time.perf_counter() - start
    start = time.perf_counter()
    _, raw_rtg, _ = _compute_labels(reward, 0.99, table, SuccessSource("frame", SUCCESS), set(), progress=False)
    _normalise(raw_rtg)
    compute = time.perf_counter() - start

    frames = result.metadata["source"]["total_frames"]
    episodes = result.metadata["source"]["total_episodes"]
    print(
        f"bench_label_returns: {frames} frames / {episodes} episodes, state-only, composite reward: "
        f"{frames / total:,.0f} frames/s end to end ({total:.2f}s; of which reading the label inputs "
        f"{read:.3f}s and computing rewards + returns-to-go {compute:.3f}s = {frames / compute:,.0f} frames/s)"
    )


if __name__ == "__main__":
    main()
