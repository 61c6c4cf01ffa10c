"""`make demo`: from nothing to two trained planners evaluated in closed loop, offline, on a CPU.

1. Collect a small real PushT dataset in LeRobot's `pusht` simulator (scripted pusher) with
   LeRobot's dataset API, and label it with returns-to-go (`lerobot-diffuser-label-returns`).
2. Train `diffuser` and `decision_diffuser` on it with `lerobot-train`.
3. Evaluate both with `lerobot-eval --env.type=pusht` and print one line each.

Everything goes under `outputs/demo/` (or --output_dir). Sizes are for a 2-core CPU in minutes;
the point is the pipeline, not the score (a few hundred steps do not solve PushT).

    python -m lerobot_diffuser.demo [--output_dir outputs/demo] [--steps 150] [--episodes 12]
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

from lerobot_diffuser.pusht_data import collect_and_label_pusht

BIN = Path(sys.executable).parent
REPO_ID = "local/pusht_scripted"


def run(command: list[str], log: Path) -> None:
    print(f"$ {' '.join(command)}", flush=True)
    with log.open("w") as f:
        result = subprocess.run(command, stdout=f, stderr=subprocess.STDOUT, env={**os.environ, "HF_HUB_OFFLINE": "1"})
    if result.returncode != 0:
        tail = log.read_text()[-3000:]
        raise SystemExit(f"demo step failed ({command[0]} exited {result.returncode}); log: {log}\n{tail}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--output_dir", default="outputs/demo")
    parser.add_argument("--episodes", type=int, default=12)
    parser.add_argument("--steps", type=int, default=150)
    parser.add_argument("--eval_episodes", type=int, default=2)
    args = parser.parse_args()

    out = Path(args.output_dir)
    if out.exists():
        shutil.rmtree(out)  # the demo's own folder: every run starts clean
    out.mkdir(parents=True)
    start = time.time()

    dataset_root = out / "pusht_scripted"
    print(f"[1/3] collecting {args.episodes} PushT episodes and labelling returns -> {dataset_root}", flush=True)
    collect_and_label_pusht(dataset_root, repo_id=REPO_ID, episodes=args.episodes, max_steps=40, with_images=True)

    results = {}
    for policy_type in ("diffuser", "decision_diffuser"):
        train_dir = out / f"train_{policy_type}"
        print(f"[2/3] lerobot-train --policy.type={policy_type} ({args.steps} steps)", flush=True)
        run(
            [
                str(BIN / "lerobot-train"),
                f"--policy.type={policy_type}",
                f"--dataset.repo_id={REPO_ID}",
                f"--dataset.root={dataset_root}",
                "--policy.push_to_hub=false",
                "--policy.device=cpu",
                "--policy.down_dims=[32,64]",
                "--policy.horizon=8",
                "--policy.n_action_steps=4",
                "--policy.spatial_softmax_num_keypoints=16",
                f"--steps={args.steps}",
                "--batch_size=8",
                "--num_workers=0",
                f"--save_freq={args.steps}",
                "--log_freq=50",
                "--wandb.enable=false",
                f"--output_dir={train_dir}",
            ],
            out / f"train_{policy_type}.log",
        )
        eval_dir = out / f"eval_{policy_type}"
        print(f"[3/3] lerobot-eval --env.type=pusht ({args.eval_episodes} episodes)", flush=True)
        run(
            [
                str(BIN / "lerobot-eval"),
                f"--policy.path={train_dir / 'checkpoints' / 'last' / 'pretrained_model'}",
                "--env.type=pusht",
                "--env.episode_length=100",
                f"--eval.n_episodes={args.eval_episodes}",
                "--eval.batch_size=1",
                "--policy.device=cpu",
                f"--output_dir={eval_dir}",
            ],
            out / f"eval_{policy_type}.log",
        )
        results[policy_type] = json.loads((eval_dir / "eval_info.json").read_text())["overall"]

    print(f"\ndemo finished in {time.time() - start:.0f}s; everything is in {out}/")
    print(f"{'policy':20s} {'episodes':>8s} {'success %':>10s} {'avg max reward':>15s}  videos")
    for policy_type, overall in results.items():
        videos = overall.get("video_paths") or ["-"]
        print(
            f"{policy_type:20s} {overall['n_episodes']:8d} {overall['pc_success']:10.1f} "
            f"{overall['avg_max_reward']:15.3f}  {videos[0]}"
        )


if __name__ == "__main__":
    main()
