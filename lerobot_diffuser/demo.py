"""`make demo`: from nothing to two trained planners evaluated in closed loop, offline, on a CPU.

The source document's scenario: reach a target behind an obstacle (robosuite ObstacleReach);
the straight path clips the obstacle, the safe paths go over or around it.

1. `lerobot-diffuser-collect`: scripted multimodal demonstrations into a LeRobotDataset.
2. `lerobot-diffuser-label-returns`: sparse success, time penalty and collision penalty.
3. `lerobot-train` of `diffuser` and `decision_diffuser` on the labelled dataset.
4. `lerobot-eval --env.type=robosuite --env.task=ObstacleReach` of both.

Everything goes under `outputs/demo/` (or --output_dir), with each command's log. The sizes fit
a 2-core CPU in minutes: the point is the pipeline, not the score (a few hundred training steps
do not make a good planner).

    python -m lerobot_diffuser.demo [--output_dir outputs/demo] [--episodes 16] [--steps 150]
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

BIN = Path(sys.executable).parent
TASK = ["--env.type=robosuite", "--env.task=ObstacleReach"]


def run(command: list[str], log: Path) -> None:
    print(f"$ {' '.join([Path(command[0]).name, *command[1:]])}", flush=True)
    with log.open("w") as f:
        result = subprocess.run(command, stdout=f, stderr=subprocess.STDOUT, env={**os.environ, "HF_HUB_OFFLINE": "1"})
    if result.returncode != 0:
        raise SystemExit(f"demo step failed ({Path(command[0]).name} exited {result.returncode}); log: {log}\n{log.read_text()[-3000:]}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--output_dir", default="outputs/demo")
    parser.add_argument("--episodes", type=int, default=16)
    parser.add_argument("--steps", type=int, default=150)
    parser.add_argument("--eval_episodes", type=int, default=2)
    args = parser.parse_args()

    out = Path(args.output_dir).resolve()
    if out.exists():
        shutil.rmtree(out)  # the demo's own folder: every run starts clean
    out.mkdir(parents=True)
    start = time.time()
    raw, labelled = out / "obstacle_reach", out / "obstacle_reach_rtg"

    print(f"[1/4] collecting {args.episodes} ObstacleReach demonstrations", flush=True)
    run([str(BIN / "lerobot-diffuser-collect"), *TASK, f"--episodes={args.episodes}",
         "--repo_id=local/obstacle_reach", f"--root={raw}"], out / "collect.log")
    print("[2/4] labelling returns: success bonus, time penalty, collision penalty", flush=True)
    run([str(BIN / "lerobot-diffuser-label-returns"), "--repo_id=local/obstacle_reach", f"--root={raw}",
         "--output_repo_id=local/obstacle_reach_rtg", f"--output_root={labelled}", "--reward.type=composite",
         "--reward.success_bonus=1.0", "--reward.time_penalty=0.01", "--reward.collision_penalty=0.5",
         "--discount=0.99"], out / "label.log")

    results = {}
    for policy_type in ("diffuser", "decision_diffuser"):
        train_dir = out / f"train_{policy_type}"
        print(f"[3/4] lerobot-train --policy.type={policy_type} ({args.steps} steps)", flush=True)
        run([str(BIN / "lerobot-train"), f"--policy.type={policy_type}", "--dataset.repo_id=local/obstacle_reach_rtg",
             f"--dataset.root={labelled}", "--policy.push_to_hub=false", "--policy.device=cpu",
             "--policy.down_dims=[32,64]", "--policy.horizon=8", "--policy.n_action_steps=4",
             "--policy.spatial_softmax_num_keypoints=16", "--policy.num_candidates=4", f"--steps={args.steps}",
             "--batch_size=8", "--num_workers=0", f"--save_freq={args.steps}", "--log_freq=50",
             "--wandb.enable=false", f"--output_dir={train_dir}"], out / f"train_{policy_type}.log")
        eval_dir = out / f"eval_{policy_type}"
        print(f"[4/4] lerobot-eval --env.task=ObstacleReach ({args.eval_episodes} episodes)", flush=True)
        run([str(BIN / "lerobot-eval"), f"--policy.path={train_dir / 'checkpoints' / 'last' / 'pretrained_model'}",
             *TASK, "--env.episode_length=80", f"--eval.n_episodes={args.eval_episodes}", "--eval.batch_size=1",
             "--policy.device=cpu", f"--output_dir={eval_dir}"], out / f"eval_{policy_type}.log")
        results[policy_type] = json.loads((eval_dir / "eval_info.json").read_text())["overall"]

    print(f"\ndemo finished in {time.time() - start:.0f}s; everything is in {out}/")
    print(f"{'policy':20s} {'episodes':>8s} {'success %':>10s} {'avg sum reward':>15s}  video")
    for policy_type, overall in results.items():
        videos = overall.get("video_paths") or ["-"]
        print(f"{policy_type:20s} {overall['n_episodes']:8d} {overall['pc_success']:10.1f} {overall['avg_sum_reward']:15.3f}  {videos[0]}")


if __name__ == "__main__":
    main()
