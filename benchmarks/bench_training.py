"""End-to-end training throughput through `lerobot-train`: LeRobot's data loading and training loop,
the planners next to LeRobot's Diffusion Policy on the same dataset, one run after another.

Each row is a real `lerobot-train` run of `--steps` steps; the numbers are the `updt_s` and `data_s`
LeRobot logs over the last `--steps / 2` steps (the first half is warm-up). Diffusion Policy trains
on the unlabelled dataset (it has no use for return labels), the planners on the labelled one.
Importing `lerobot_diffuser` changes two things in LeRobot's data path, for our planners only:
per-feature windows (`compat/training_windows.py`, LeRobot issue 2794) and one-column windowed
queries (`compat/dataset_queries.py`). Diffusion Policy's second row opts in to the one-column
queries (`LEROBOT_DIFFUSER_FAST_QUERIES=1`: its same data path); rows marked "as shipped" undo both
in that run: Diffusion Policy's first row, the planners with `--as_shipped`.

    python benchmarks/bench_training.py --unlabelled_root=outputs/data/obstacle_reach_state_25k \
        --labelled_root=outputs/data/obstacle_reach_state_25k_rtg [--steps 40] [--num_workers 4 0] \
        [--as_shipped] [--rounds 2] [--json out.json] [--policy_arg NAME=VALUE ...]

`--num_workers` takes one or more values (default 4, LeRobot's own: spawned DataLoader workers);
every row runs at each, so `--num_workers 0 4` compares one process with LeRobot's default.
The per-step times are LeRobot's, after its warm-up: the workers' start (each imports LeRobot
again) is not in them; `startup_s` (the run's wall time less its logged steps) shows it.

From the camera (EdgeGrasp, two 84x84 cameras; README "Speed"), the planners' camera settings:

    python benchmarks/bench_training.py --unlabelled_root=outputs/data/edge_grasp \
        --labelled_root=outputs/data/edge_grasp_rtg --batch_size 32 --steps 20 --rounds 1 \
        --policy_arg n_obs_steps=1 --policy_arg crop_shape=[76,76]
"""

import argparse
import json
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from lerobot_diffuser.compat.dataset_queries import OPT_IN

# Runs lerobot-train in this interpreter; "as shipped": without the plugin's two data-path changes.
TRAIN = """
import sys
import lerobot_diffuser
from lerobot.datasets import factory
from lerobot.datasets.dataset_reader import DatasetReader
if {as_shipped}:
    factory.resolve_delta_timestamps = factory.resolve_delta_timestamps.__wrapped__
    DatasetReader.__init__ = DatasetReader.__init__.__wrapped__
from lerobot.scripts.lerobot_train import main
sys.argv = ["lerobot-train"] + sys.argv[1:]
main()
"""

LOG_LINE = re.compile(r"step:(\S+) .*updt_s:([\d.]+) data_s:([\d.]+)")


DEFAULT_POLICY_ARGS = {"horizon": "16", "n_obs_steps": "2", "n_action_steps": "8",
                       "down_dims": "[64,128,256]", "pretrained_backbone_weights": "null"}


def policy_args(args) -> dict[str, str]:
    """The policy fields every row trains with: the defaults above, then each `--policy_arg NAME=VALUE`."""
    fields = dict(DEFAULT_POLICY_ARGS)
    for item in args.policy_arg:
        name, sep, value = item.partition("=")
        if not sep or not name:
            raise SystemExit(f"error: --policy_arg {item!r}: expected NAME=VALUE, e.g. --policy_arg n_obs_steps=1")
        fields[name.removeprefix("--policy.")] = value
    return fields


def train(policy_type: str, root: str, args, as_shipped: bool, num_workers: int, output_dir: Path) -> dict:
    repo_id = f"local/{Path(root).name}"
    command = [
        sys.executable, "-c", TRAIN.format(as_shipped=as_shipped),
        f"--policy.type={policy_type}", "--policy.device=cpu", "--policy.push_to_hub=false",
        *(f"--policy.{name}={value}" for name, value in policy_args(args).items()),
        f"--dataset.repo_id={repo_id}", f"--dataset.root={root}",
        f"--batch_size={args.batch_size}", f"--steps={args.steps}", f"--log_freq={args.steps // 2}",
        f"--num_workers={num_workers}", f"--save_freq={10 * args.steps}", "--save_checkpoint=false",
        "--wandb.enable=false", f"--output_dir={output_dir}", "--seed=0",
    ]
    if policy_type == "diffusion":
        command.append("--policy.noise_scheduler_type=DDIM")
    env = {**os.environ, "HF_HUB_OFFLINE": "1"}
    if policy_type == "diffusion" and not as_shipped:
        env[OPT_IN] = "1"  # Diffusion Policy on the same (opt-in) data path as the planners
    started = time.perf_counter()
    result = subprocess.run(command, capture_output=True, text=True, env=env, check=False)
    wall_s = time.perf_counter() - started
    lines = LOG_LINE.findall(result.stdout + result.stderr)
    if result.returncode != 0 or not lines:
        raise SystemExit(f"lerobot-train --policy.type={policy_type} failed:\n{result.stderr[-3000:]}")
    _, update_s, data_s = lines[-1]
    update_s, data_s = float(update_s), float(data_s)
    return {"update_s": update_s, "data_s": data_s, "samples_per_s": args.batch_size / (update_s + data_s), "wall_s": wall_s}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--unlabelled_root", required=True)
    parser.add_argument("--labelled_root", required=True)
    parser.add_argument("--steps", type=int, default=40)
    parser.add_argument("--batch_size", type=int, default=64)
    parser.add_argument("--num_workers", type=int, nargs="+", default=[4])
    parser.add_argument("--as_shipped", action="store_true")
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--json", default=None)
    # Policy fields for every row, e.g. --policy_arg n_obs_steps=1 --policy_arg crop_shape=[76,76].
    parser.add_argument("--policy_arg", action="append", default=[])
    args = parser.parse_args()

    policies = [("diffusion", args.unlabelled_root, True), ("diffusion", args.unlabelled_root, False),
                ("diffuser", args.labelled_root, False), ("decision_diffuser", args.labelled_root, False)]
    if args.as_shipped:
        policies += [("diffuser", args.labelled_root, True), ("decision_diffuser", args.labelled_root, True)]
    runs = [(*policy, workers) for workers in args.num_workers for policy in policies]
    # Every run `--rounds` times, in forward then reverse order, each row the fastest of its rounds
    # (the least disturbed): load that comes and goes on a shared machine then hits every row alike.
    order = [run for r in range(args.rounds) for run in (runs if r % 2 == 0 else runs[::-1])]
    measured = {run: [] for run in runs}
    with tempfile.TemporaryDirectory() as tmp:
        for i, run in enumerate(order):
            policy_type, root, as_shipped, workers = run
            measured[run].append(train(policy_type, root, args, as_shipped, workers, Path(tmp) / str(i)))
            print(f"{policy_type}{' (as shipped)' if as_shipped else ''}, {workers} workers: {measured[run][-1]}", flush=True)
    rows = []
    for (policy_type, _, as_shipped, workers), results in measured.items():
        best = max(results, key=lambda r: r["samples_per_s"])
        rows.append({"policy": policy_type, "as_shipped": as_shipped, "num_workers": workers, **best,
                     "startup_s": best["wall_s"] - args.steps * (best["update_s"] + best["data_s"]),
                     "rounds_samples_per_s": [r["samples_per_s"] for r in results]})
    for row in rows:  # each against Diffusion Policy at the same number of workers
        same_workers = [r for r in rows if r["num_workers"] == row["num_workers"] and r["policy"] == "diffusion"]
        shipped, plugin = same_workers[0]["samples_per_s"], same_workers[1]["samples_per_s"]
        row["vs_diffusion_policy_as_shipped"] = row["samples_per_s"] / shipped
        row["vs_diffusion_policy_same_data_path"] = row["samples_per_s"] / (shipped if row["as_shipped"] else plugin)
        name = row["policy"] + (" (as shipped)" if row["as_shipped"] else "") + f", {row['num_workers']} workers"
        print(f"{name:45s} start {row['startup_s']:5.1f} s  update {row['update_s']:.3f} s  data {row['data_s']:.3f} s  "
              f"{row['samples_per_s']:6.1f} samples/s  x{row['vs_diffusion_policy_same_data_path']:.2f} vs DP "
              f"on the same data path, x{row['vs_diffusion_policy_as_shipped']:.2f} vs DP as shipped", flush=True)
    machine = f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores"
    print(f"machine: {machine}; batch {args.batch_size}, num_workers {args.num_workers}, {args.steps} steps; "
          f"policy {policy_args(args)}")
    if args.json:
        Path(args.json).write_text(json.dumps({"machine": machine, "args": vars(args), "rows": rows}, indent=2))


if __name__ == "__main__":
    main()
