"""The synthetic-frames run of this folder's README: synthesize from the 20-demonstration Diffuser, replay every
synthetic episode in the simulator, merge 1x and 4x with the 20 demonstrations, label, train 6 policies, one
evaluation artifact. Needs `2026-12-24-small-data`'s run first (its `expert_20` data and checkpoints).

Each step is skipped where its output is complete, as in the small-data run (whose commands it imports).

    python experiments/2026-12-24-synthetic-frames/run.py [--small_data outputs/small_data] [--output_dir outputs/synthetic_frames]
"""

import argparse
import importlib.util
import json
import shutil
from pathlib import Path

import numpy as np

_spec = importlib.util.spec_from_file_location("small_data_run", Path(__file__).parents[1] / "2026-12-24-small-data" / "run.py")
small = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(small)

SYNTHESIZED = 120
EPISODE_LENGTH = 80
HOLD_STEPS = 4  # the collection's --hold_steps (make demo's)
SIZES = {"synthetic_1x": 1, "synthetic_4x": 4}
POLICIES = ("diffusion", "diffuser", "decision_diffuser")


class ReplayActions:
    """Stands in for the scripted expert in the collector's `run_episode`: hands out one synthetic episode's
    actions in order, after success too (the recorded hold steps continue the synthetic actions)."""

    after_success = "the synthetic actions going on"

    def __init__(self, actions: np.ndarray):
        self.actions, self.t = actions, 0

    def reset(self, scene_info, rng) -> str:
        self.t = 0
        return "replay"

    def act(self, state) -> np.ndarray:
        self.t += 1
        return self.actions[self.t - 1]

    hold = act


def replay(synthetic_root: Path, seeds: list[int], episodes: list[int], out: Path, repo_id: str) -> list[dict]:
    """Replays `episodes` of the synthetic dataset open-loop, each from the env seed of its start episode, into a
    new dataset at `out` (a collection's features and columns, `meta/collection_episodes.jsonl` with the seeds);
    returns one record per episode, with what its synthetic states claimed and how far the replay drifted."""
    from lerobot.datasets import LeRobotDataset
    from lerobot.datasets.video_utils import VideoEncodingManager

    from lerobot_diffuser.data.collect import CollectConfig, collection_record, dataset_features, run_episode
    from lerobot_diffuser.data.provenance import COLLECTION_FILE, EPISODES_FILE
    from lerobot_diffuser.envs import RobosuiteEnvConfig, make_robosuite_env

    provenance = json.loads((synthetic_root / "meta" / "synthesis.json").read_text())
    table = LeRobotDataset("local/synthetic", root=synthetic_root).hf_dataset.with_format("numpy")
    index, states, env_states, actions = (np.asarray(table[k]) for k in
                                          ("episode_index", "observation.state", "observation.environment_state", "action"))
    env_cfg = RobosuiteEnvConfig(task="ObstacleReach", obs_type="state", episode_length=EPISODE_LENGTH)
    cfg = CollectConfig(env=env_cfg, episodes=len(episodes), repo_id=repo_id, root=out, seed=0, hold_steps=HOLD_STEPS)
    features = dataset_features(env_cfg, use_videos=False)
    dataset = LeRobotDataset.create(repo_id, fps=env_cfg.fps, features=features, root=out, robot_type="panda", use_videos=False)
    record = collection_record(cfg, features)
    record.update(tool="experiments/2026-12-24-synthetic-frames/run.py (replay of synthetic actions)",
                  synthesis=provenance, command=None)
    (out / COLLECTION_FILE).write_text(json.dumps(record, indent=2))
    env = make_robosuite_env(env_cfg)
    records = []
    with VideoEncodingManager(dataset), (out / EPISODES_FILE).open("w") as log:
        for new_index, episode in enumerate(episodes):
            rows = index == episode
            seed = seeds[provenance["source"]["start_episodes"][episode]]
            start, _ = env.reset(seed=seed)
            start_gap = float(np.abs(start["agent_pos"] - states[rows][0]).max())
            result = run_episode(env, ReplayActions(actions[rows]), dataset, seed, np.random.default_rng(0), HOLD_STEPS)
            dataset.save_episode()
            # What the synthetic episode itself claims: its grip site within ObstacleReach's 3 cm of the target.
            claimed = bool((np.linalg.norm(states[rows][:, :3] - env_states[rows][:, :3], axis=1) < 0.03).any())
            entry = {"episode_index": new_index, "synthetic_episode": episode, **result, "claimed": claimed,
                     "start_gap": start_gap}
            log.write(json.dumps(entry) + "\n")
            records.append(entry)
    env.close()
    return records


def drift(synthetic_root: Path, replay_root: Path, episodes: list[int]) -> float:
    """Mean distance (m) between the replayed and the synthetic grip site over the frames both have."""
    from lerobot.datasets import LeRobotDataset

    columns = []
    for root in (synthetic_root, replay_root):
        table = LeRobotDataset("local/x", root=root).hf_dataset.with_format("numpy")
        columns.append((np.asarray(table["episode_index"]), np.asarray(table["observation.state"])))
    gaps = []
    for new_index, episode in enumerate(episodes):
        synthetic = columns[0][1][columns[0][0] == episode][:, :3]
        replayed = columns[1][1][columns[1][0] == new_index][:, :3]
        n = min(len(synthetic), len(replayed))
        gaps.append(np.linalg.norm(synthetic[:n] - replayed[:n], axis=1).mean())
    return float(np.mean(gaps))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--small_data", default="outputs/small_data")
    parser.add_argument("--output_dir", default="outputs/synthetic_frames")
    args = parser.parse_args()
    source, out = Path(args.small_data).resolve(), Path(args.output_dir).resolve()
    data, logs = out / "data", out / "logs"
    logs.mkdir(parents=True, exist_ok=True)
    step = small.make_step(out, logs)
    expert_20, expert_20_rtg = source / "data" / "expert_20", source / "data" / "expert_20_rtg"
    generator = source / "train" / "diffuser_expert_20" / "checkpoints" / "last" / "pretrained_model"
    if not (generator / "config.json").is_file():
        raise SystemExit(f"{generator} is missing: run experiments/2026-12-24-small-data/run.py first.")

    synthetic = data / "synthetic_raw"
    step("synthesize", synthetic, [str(small.BIN / "lerobot-diffuser-synthesize"), f"--policy_path={generator}",
                                   "--repo_id=local/synthetic_raw", f"--root={synthetic}", f"--episodes={SYNTHESIZED}",
                                   f"--episode_length={EPISODE_LENGTH}", f"--dataset_root={expert_20_rtg}", "--seed=0"])
    seeds = json.loads((expert_20_rtg / "meta" / "returns.json").read_text())["source"]["collection"]["episode_seeds"]
    written = json.loads((synthetic / "meta" / "synthesis.json").read_text())["counts"]["written"]

    check = out / "replay_check.json"
    if not check.exists():
        shutil.rmtree(data / "replay_all", ignore_errors=True)
        records = replay(synthetic, seeds, list(range(written)), data / "replay_all", "local/replay_all")
        summary = {
            "synthesized": written,
            "claim_reached_target": sum(r["claimed"] for r in records),
            "replay_reached_target": sum(r["success"] for r in records),
            "replay_touched_wall": sum(r["n_collisions"] > 0 for r in records),
            "mean_drift_m": drift(synthetic, data / "replay_all", list(range(written))),
            "max_start_gap": max(r["start_gap"] for r in records),
            "lengths": [r["length"] for r in records],
        }
        check.write_text(json.dumps(summary, indent=2))
    summary = json.loads(check.read_text())
    print({k: v for k, v in summary.items() if k != "lengths"}, flush=True)
    target = json.loads((expert_20 / "meta" / "info.json").read_text())["total_frames"]

    policies = {f"{policy}_expert_20": source / "train" / f"{policy}_expert_20" / "checkpoints" / "last" / "pretrained_model"
                for policy in POLICIES}
    for size, factor in SIZES.items():
        count = int(np.searchsorted(np.cumsum(summary["lengths"]), factor * target) + 1)
        if count > len(summary["lengths"]):
            raise SystemExit(f"{written} replayed episodes hold fewer than {factor * target} frames; synthesize more.")
        marker = out / "done" / f"replay_{size}"
        if not marker.exists():
            shutil.rmtree(data / size, ignore_errors=True)
            replay(synthetic, seeds, list(range(count)), data / size, f"local/{size}")
            marker.parent.mkdir(exist_ok=True)
            marker.touch()
        merged, labelled = f"expert_20_{size}", f"expert_20_{size}_rtg"
        step(f"merge_{size}", data / merged, [str(small.BIN / "lerobot-edit-dataset"), "--operation.type=merge",
                                              f"--new_repo_id=local/{merged}", f"--new_root={data / merged}",
                                              f"--operation.repo_ids=[local/expert_20,local/{size}]",
                                              f"--operation.roots=[{expert_20},{data / size}]"])
        step(f"label_{size}", data / labelled, [str(small.BIN / "lerobot-diffuser-label-returns"),
                                                f"--repo_id=local/{merged}", f"--root={data / merged}",
                                                f"--output_repo_id=local/{labelled}", f"--output_root={data / labelled}",
                                                *small.LABELS])
        for policy in POLICIES:
            name = f"{policy}_{size}"
            train_dir = out / "train" / name
            step(f"train_{name}", train_dir, *small.train_command(policy, data / (merged if policy == "diffusion" else labelled), train_dir))
            policies[name] = train_dir / "checkpoints" / "last" / "pretrained_model"

    eval_dir = out / "eval"
    rows = ", ".join(f"{name}: {path}" for name, path in policies.items())
    step("eval", eval_dir, [str(small.BIN / "lerobot-diffuser-eval"), *small.TASK, *small.ENV, f"--policies={{{rows}}}",
                            f"--seeds={small.SEEDS}", f"--perturbations={small.PERTURBATIONS}", f"--output_dir={eval_dir}"])
    metrics = json.loads((eval_dir / "metrics.json").read_text())["rows"]
    (out / "table.md").write_text(small.table(metrics, ["expert_20", *SIZES]))
    print((out / "table.md").read_text())


if __name__ == "__main__":
    main()
