"""Episodes per minute of one checkpoint under `lerobot-eval` and under `lerobot-diffuser-eval`.

    python benchmarks/bench_eval.py [--checkpoint outputs/demo_cameras/train_diffuser/checkpoints/last/pretrained_model]
                                    [--episodes 10] [--episode_length 80] [--repeats 2]

The same checkpoint on the same seeds (1000000, ...), ObstacleReach with the demo's camera, one
env, round-robin so that a busy machine slows all three alike: LeRobot's `lerobot-eval`
(its own `eval_s`, which includes writing the videos of up to 10 episodes), our harness with
traces, metrics, failure labels, report and plots, and the harness with `--rerun=true`. Our
episode times are the harness's per-episode wall time (reset, policy, env, trace, Rerun
logging), summed, plus the final report. Start-up (imports, model loading) is excluded for all.
Run `make demo` first for the default checkpoint.
"""

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

BIN = Path(sys.executable).parent
TASK = ["--env.type=robosuite", "--env.task=ObstacleReach"]


def run(command: list[str]) -> float:
    start = time.perf_counter()
    result = subprocess.run(command, capture_output=True, text=True, env={"MUJOCO_GL": "egl", **os.environ, "HF_HUB_OFFLINE": "1"})
    if result.returncode != 0:
        raise SystemExit(f"{Path(command[0]).name} failed:\n{result.stderr[-3000:]}")
    return time.perf_counter() - start


def lerobot_eval(checkpoint: Path, out: Path, episodes: int, length: int) -> float:
    run([str(BIN / "lerobot-eval"), f"--policy.path={checkpoint}", *TASK, f"--env.episode_length={length}",
         f"--eval.n_episodes={episodes}", "--eval.batch_size=1", "--policy.device=cpu", "--seed=1000000",
         f"--output_dir={out}"])
    return json.loads((out / "eval_info.json").read_text())["overall"]["eval_s"]


def harness(checkpoint: Path, out: Path, episodes: int, length: int, rerun: bool) -> float:
    run([str(BIN / "lerobot-diffuser-eval"), *TASK, f"--env.episode_length={length}",
                f"--policies={{bench: {checkpoint}}}", f"--seeds=1000000:{1000000 + episodes}",
                f"--rerun={str(rerun).lower()}", f"--output_dir={out}"])
    trace = pd.read_parquet(out / "episodes.parquet")
    episodes_s = trace.groupby("seed")["episode_wall_s"].first().sum()
    start = time.perf_counter()
    subprocess.run([str(BIN / "lerobot-diffuser-eval"), f"--replay={out}"], capture_output=True, check=True,
                   env={"MUJOCO_GL": "egl", **os.environ})
    replay_s = time.perf_counter() - start
    # The report is written once at the end of a run; --replay costs the same plus its own start-up,
    # so count a replay minus a bare start-up (measured with --help) as the report's cost.
    start = time.perf_counter()
    subprocess.run([str(BIN / "lerobot-diffuser-eval"), "--help"], capture_output=True, check=True)
    startup_s = time.perf_counter() - start
    return episodes_s + max(0.0, replay_s - startup_s)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--checkpoint", type=Path,
                        default=Path("outputs/demo_cameras/train_diffuser/checkpoints/last/pretrained_model"))
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--episode_length", type=int, default=80)
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    if not (args.checkpoint / "model.safetensors").exists():
        raise SystemExit(f"error: no checkpoint at {args.checkpoint}; run `make demo` first or pass --checkpoint.")
    times = {"lerobot-eval": [], "lerobot-diffuser-eval": [], "lerobot-diffuser-eval --rerun=true": []}
    for _ in range(args.repeats):
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            times["lerobot-eval"].append(lerobot_eval(args.checkpoint, tmp / "a", args.episodes, args.episode_length))
            times["lerobot-diffuser-eval"].append(harness(args.checkpoint, tmp / "b", args.episodes, args.episode_length, False))
            times["lerobot-diffuser-eval --rerun=true"].append(
                harness(args.checkpoint, tmp / "c", args.episodes, args.episode_length, True))
            shutil.rmtree(tmp, ignore_errors=True)
    base = statistics.median(times["lerobot-eval"])
    print(f"{args.episodes} episodes x {args.episode_length} steps, median of {args.repeats}, checkpoint {args.checkpoint}")
    print(f"{'command':40s} {'s':>7s} {'episodes/min':>13s} {'vs lerobot-eval':>16s}")
    for name, values in times.items():
        seconds = statistics.median(values)
        print(f"{name:40s} {seconds:7.1f} {60 * args.episodes / seconds:13.1f} {seconds / base:15.2f}x")


if __name__ == "__main__":
    main()
