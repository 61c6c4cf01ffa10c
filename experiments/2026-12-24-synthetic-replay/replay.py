"""Synthetic episodes replayed open-loop in the simulator (issue: data Diffusion Policy cannot use, item 3's
replay check): how often does what a planner's own chained plans claim hold in the physics?

For each checkpoint: `lerobot-diffuser-synthesize` writes N episodes from start states of its training
dataset (a `lerobot-diffuser-collect` ObstacleReach collection, so each start frame has its env seed); each
episode's actions are then replayed open-loop in robosuite from that seed's reset, and the script reports how
often the replay reaches the target, how often it touches the wall, and how far the replayed end effector
drifts from the synthetic one.

    python experiments/2026-12-24-synthetic-replay/replay.py --checkpoints outputs/demo/train_diffuser/... \
        outputs/demo/train_decision_diffuser/... --dataset outputs/demo/obstacle_reach_rtg --episodes 20
"""

import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--checkpoints", nargs="+", required=True)
    parser.add_argument("--dataset", required=True, help="the checkpoints' training dataset (a labelled collection)")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--episode_length", type=int, default=80)
    parser.add_argument("--out", default="outputs/synthetic_replay")
    args = parser.parse_args()

    from lerobot.datasets import LeRobotDataset

    from lerobot_diffuser.envs import RobosuiteEnvConfig, make_robosuite_env

    returns = json.loads((Path(args.dataset) / "meta" / "returns.json").read_text())
    episode_seeds = returns["source"]["collection"]["episode_seeds"]
    rows = {}
    for checkpoint in args.checkpoints:
        name = json.loads((Path(checkpoint) / "config.json").read_text())["type"]
        out = Path(args.out) / name
        subprocess.run([str(Path(sys.executable).parent / "lerobot-diffuser-synthesize"), f"--policy_path={checkpoint}",
                        f"--repo_id=local/synthetic_{name}", f"--root={out}", f"--episodes={args.episodes}",
                        f"--episode_length={args.episode_length}", f"--dataset_root={args.dataset}", "--seed=0"], check=True)
        provenance = json.loads((out / "meta" / "synthesis.json").read_text())
        synthetic = LeRobotDataset(f"local/synthetic_{name}", root=out)
        env = make_robosuite_env(RobosuiteEnvConfig(task="ObstacleReach", obs_type="state"))
        outcomes = []
        for index, source_episode in enumerate(provenance["source"]["start_episodes"]):
            start, stop = synthetic.meta.episodes["dataset_from_index"][index], synthetic.meta.episodes["dataset_to_index"][index]
            frames = [synthetic[i] for i in range(start, stop)]
            observation, _ = env.reset(seed=episode_seeds[source_episode])
            start_gap = float(np.abs(observation["agent_pos"] - frames[0]["observation.state"].numpy()).max())
            success = collision = False
            drift = []
            for t, frame in enumerate(frames):
                observation, _, terminated, truncated, info = env.step(frame["action"].numpy())
                success, collision = success or info["is_success"], collision or info["collision"]
                if t + 1 < len(frames):
                    drift.append(float(np.linalg.norm(observation["agent_pos"][:3] - frames[t + 1]["observation.state"].numpy()[:3])))
                if terminated or truncated:
                    break
            # What the synthetic episode itself claims: its grip site within ObstacleReach's 3 cm of the target.
            claimed = any(float(np.linalg.norm(f["observation.state"].numpy()[:3] - f["observation.environment_state"].numpy()[:3])) < 0.03
                          for f in frames)
            outcomes.append({"success": bool(success), "collision": bool(collision), "start_gap": start_gap, "claimed": claimed,
                             "mean_drift_m": float(np.mean(drift)) if drift else 0.0})
        env.close()
        rows[name] = {
            "synthesized": provenance["counts"],
            "replayed": len(outcomes),
            "claim_reached_target": sum(o["claimed"] for o in outcomes),
            "reached_target": sum(o["success"] for o in outcomes),
            "touched_wall": sum(o["collision"] for o in outcomes),
            "mean_drift_m": float(np.mean([o["mean_drift_m"] for o in outcomes])),
            "max_start_gap": float(max(o["start_gap"] for o in outcomes)),
        }
        print(name, rows[name], flush=True)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    (Path(args.out) / "replay.json").write_text(json.dumps(rows, indent=2))  # copied to docs/results/synthetic_replay.json


if __name__ == "__main__":
    main()
