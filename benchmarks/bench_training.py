"""End-to-end training throughput through `lerobot-train`: LeRobot's data loading and training loop,
the planners next to LeRobot's Diffusion Policy on the same dataset, one run after another.

Each row is a real `lerobot-train` run of `--steps` steps; the numbers are the `updt_s` and `data_s`
LeRobot logs over the last `--steps / 2` steps (the first half is warm-up). Diffusion Policy trains
on the unlabelled dataset (it has no use for return labels), the planners on the labelled one.
`--lerobot_windows` adds each planner once more with LeRobot's own delta timestamps (every
`observation.*` key over the whole window: LeRobot issue 2794), i.e. without
`lerobot_diffuser.policies.common.delta_timestamps`.

    python benchmarks/bench_training.py --unlabelled_root=outputs/data/obstacle_reach_state_25k \
        --labelled_root=outputs/data/obstacle_reach_state_25k_rtg [--steps 40] [--num_workers 0] \
        [--lerobot_windows] [--json out.json]
"""

import argparse
import json
import os
import platform
import re
import subprocess
import sys
import tempfile
from pathlib import Path

# Runs lerobot-train in this interpreter; with --lerobot_windows, LeRobot's own delta timestamps.
TRAIN = """
import sys
import lerobot_diffuser
from lerobot.datasets import factory
if {lerobot_windows}:
    factory.resolve_delta_timestamps = factory.resolve_delta_timestamps.__wrapped__
from lerobot.scripts.lerobot_train import main
sys.argv = ["lerobot-train"] + sys.argv[1:]
main()
"""

LOG_LINE = re.compile(r"step:(\S+) .*updt_s:([\d.]+) data_s:([\d.]+)")


def train(policy_type: str, root: str, args, lerobot_windows: bool, output_dir: Path) -> dict:
    repo_id = f"local/{Path(root).name}"
    command = [
        sys.executable, "-c", TRAIN.format(lerobot_windows=lerobot_windows),
        f"--policy.type={policy_type}", "--policy.device=cpu", "--policy.push_to_hub=false",
        "--policy.horizon=16", "--policy.n_obs_steps=2", "--policy.n_action_steps=8",
        "--policy.down_dims=[64,128,256]", f"--dataset.repo_id={repo_id}", f"--dataset.root={root}",
        f"--batch_size={args.batch_size}", f"--steps={args.steps}", f"--log_freq={args.steps // 2}",
        f"--num_workers={args.num_workers}", f"--save_freq={10 * args.steps}", "--save_checkpoint=false",
        "--wandb.enable=false", f"--output_dir={output_dir}", "--seed=0",
    ]
    if policy_type == "diffusion":
        command.append("--policy.noise_scheduler_type=DDIM")
    env = {**os.environ, "HF_HUB_OFFLINE": "1"}
    result = subprocess.run(command, capture_output=True, text=True, env=env, check=False)
    lines = LOG_LINE.findall(result.stdout + result.stderr)
    if result.returncode != 0 or not lines:
        raise SystemExit(f"lerobot-train --policy.type={policy_type} failed:\n{result.stderr[-3000:]}")
    _, update_s, data_s = lines[-1]
    update_s, data_s = float(update_s), float(data_s)
    return {"update_s": update_s, "data_s": data_s, "samples_per_s": args.batch_size / (update_s + data_s)}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--unlabelled_root", required=True)
    parser.add_argument("--labelled_root", required=True)
    parser.add_argument("--steps", type=int, default=40)
    parser.add_argument("--batch_size", type=int, default=64)
    parser.add_argument("--num_workers", type=int, default=0)
    parser.add_argument("--lerobot_windows", action="store_true")
    parser.add_argument("--json", default=None)
    args = parser.parse_args()

    runs = [("diffusion", args.unlabelled_root, False), ("diffuser", args.labelled_root, False),
            ("decision_diffuser", args.labelled_root, False)]
    if args.lerobot_windows:
        runs += [("diffuser", args.labelled_root, True), ("decision_diffuser", args.labelled_root, True)]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, (policy_type, root, lerobot_windows) in enumerate(runs):
            row = {"policy": policy_type, "lerobot_windows": lerobot_windows,
                   **train(policy_type, root, args, lerobot_windows, Path(tmp) / str(i))}
            rows.append(row)
            print(f"{policy_type}{' (LeRobot windows)' if lerobot_windows else ''}: {row}", flush=True)
    baseline = rows[0]["samples_per_s"]
    for row in rows:
        row["vs_diffusion_policy"] = row["samples_per_s"] / baseline
        name = row["policy"] + (" (LeRobot's windows)" if row["lerobot_windows"] else "")
        print(f"{name:40s} update {row['update_s']:.3f} s  data {row['data_s']:.3f} s  "
              f"{row['samples_per_s']:6.1f} samples/s  x{row['vs_diffusion_policy']:.2f}", flush=True)
    machine = f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores"
    print(f"machine: {machine}; batch {args.batch_size}, num_workers {args.num_workers}, {args.steps} steps")
    if args.json:
        Path(args.json).write_text(json.dumps({"machine": machine, "args": vars(args), "rows": rows}, indent=2))


if __name__ == "__main__":
    main()
