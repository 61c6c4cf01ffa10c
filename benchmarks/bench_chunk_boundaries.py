"""The action jump at chunk boundaries on the simulated arm, through `lerobot-rollout` (sync inference).

Each policy executes `n_action_steps` actions of a chunk, then plans the next. The jump at a boundary
is the change of the command between the last action of one chunk and the first of the next; the
change between consecutive actions inside a chunk is the reference. Both are L2 norms over the OSC
position command (dx, dy, dz; action units, 1 unit = 5 cm of goal offset). Measured for LeRobot's
Diffusion Policy and both planners, each trained the same way on the same data, each run by a real
`lerobot-rollout` on `--robot.type=robosuite_panda` at `--fps`, the arm logging every command it
executed (`--robot.log_commands=true`). A base rollout never resets its policy, so with one command
per control tick the policy planned at every command index that is a multiple of `n_action_steps`.

    python benchmarks/bench_chunk_boundaries.py [--work outputs/bench/chunks] [--episodes 30] \
        [--steps 600] [--seconds 30] [--fps 20] [--json out.json]

Rows: the three policies under sync inference; Diffuser under LeRobot's real-time chunking
(`--inference.type=rtc`: the actions run while planning are inpainted); both planners under async
inference (`lerobot-diffuser-policy-server` and LeRobot's robot client). RTC and async merge chunks on
their own clock, so their boundaries are not at known indices: for every row the table also gives the
largest change in each window of `n_action_steps` commands (a boundary jump shows there) and the
median change.

The data: `--episodes` scripted demonstrations of ObstacleReach collected with the policy's view of a
robot (one 84x84 camera and the arm's state, no simulator state: `--env.privileged_state=false`),
labelled with returns for the planners. Every artifact is kept under `--work` and reused when present.
Each policy trains with its pixel recipe of `configs/train/*_pixels_hold_*.json` (horizon 16, 8 actions
per plan, one frame of history, 76x76 crops), for `--steps` only: the numbers compare the three at one
short budget, not the published checkpoints.
"""

import argparse
import json
import platform
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

BIN = Path(sys.executable).parent
POLICIES = ("diffusion", "diffuser", "decision_diffuser")


def run(args: list[str], log: Path) -> None:
    log.parent.mkdir(parents=True, exist_ok=True)
    with log.open("w") as out:
        code = subprocess.run(args, stdout=out, stderr=subprocess.STDOUT).returncode
    if code != 0:
        tail = "\n".join(log.read_text().splitlines()[-20:])
        raise SystemExit(f"{args[0]} exited {code}; its log: {log}\n{tail}")


def prepare(work: Path, episodes: int, steps: int) -> dict[str, Path]:
    raw, labelled = work / "reach_pixels", work / "reach_pixels_rtg"
    if not raw.exists():
        run([str(BIN / "lerobot-diffuser-collect"), "--env.type=robosuite", "--env.task=ObstacleReach",
             "--env.privileged_state=false", f"--episodes={episodes}", "--hold_steps=10",
             "--repo_id=local/reach_pixels", f"--root={raw}"], work / "collect.log")
    if not labelled.exists():
        run([str(BIN / "lerobot-diffuser-label-returns"), "--repo_id=local/reach_pixels", f"--root={raw}",
             "--output_repo_id=local/reach_pixels_rtg", f"--output_root={labelled}", "--reward.type=composite",
             "--reward.success_bonus=1.0", "--reward.time_penalty=0.01", "--reward.collision_penalty=0.5"],
            work / "label.log")
    checkpoints = {}
    for policy_type in POLICIES:
        out = work / f"train_{policy_type}"
        checkpoint = out / "checkpoints" / "last" / "pretrained_model"
        if not checkpoint.exists():
            repo_id, root = ("local/reach_pixels", raw) if policy_type == "diffusion" else ("local/reach_pixels_rtg", labelled)
            # The recipes of configs/train/*_pixels_hold_*.json (Diffusion Policy at the planners' U-Net size).
            extra = ["--policy.pretrained_backbone_weights=null", "--policy.use_group_norm=true",
                     "--policy.noise_scheduler_type=DDIM", "--policy.num_inference_steps=10", "--policy.down_dims=[64,128,256]",
                     "--policy.diffusion_step_embed_dim=64", "--policy.drop_n_last_frames=7"] if policy_type == "diffusion" else []
            run([str(BIN / "lerobot-train"), f"--policy.type={policy_type}", f"--dataset.repo_id={repo_id}",
                 f"--dataset.root={root}", "--policy.push_to_hub=false", "--policy.device=cpu", *extra,
                 "--policy.horizon=16", "--policy.n_action_steps=8", "--policy.n_obs_steps=1", "--policy.crop_shape=[76,76]",
                 f"--steps={steps}", "--batch_size=16", f"--save_freq={steps}", "--log_freq=100",
                 "--wandb.enable=false", f"--output_dir={out}"], work / f"train_{policy_type}.log")
        checkpoints[policy_type] = checkpoint
    return checkpoints


ROBOT = ["--robot.type=robosuite_panda", "--robot.episode_time_s=10", "--robot.log_commands=true"]


def rollout(policy_type: str, checkpoint: Path, work: Path, seconds: float, fps: int, inference: str) -> dict:
    """`lerobot-rollout` with sync or rtc inference, or (`async`) our policy server and LeRobot's robot client."""
    name = f"{policy_type}_{inference}"
    log = work / f"rollout_{name}.jsonl"
    done = log.exists() and '"summary": true' in log.read_text()
    if not done:
        log.unlink(missing_ok=True)
    robot = [*ROBOT, f"--robot.control_freq={fps}", f"--robot.log_path={log}"]
    if done:
        pass  # a finished rollout of an earlier run of this script (delete its .jsonl to run it again)
    elif inference == "async":
        serve_async(policy_type, checkpoint, work, seconds, fps, robot, name)
        if not (log.exists() and '"summary": true' in log.read_text()):
            raise SystemExit(f"the async run of {policy_type} left no arm log; see {work}/rollout_{name}_client.log")
    else:
        run([str(BIN / "lerobot-rollout"), "--strategy.type=base", f"--policy.path={checkpoint}", *robot,
             f"--fps={fps}", f"--duration={seconds}", "--task=reach the target", "--play_sounds=false",
             "--return_to_initial_position=false", "--device=cpu", f"--inference.type={inference}"],
            work / f"rollout_{name}.log")
    lines = [json.loads(line) for line in log.read_text().splitlines()]
    scenes = [line for line in lines if not line.get("summary")]
    summary = next(line for line in lines if line.get("summary"))
    n_action_steps = json.loads((checkpoint / "config.json").read_text())["n_action_steps"]
    commands = np.array([row[1:] for scene in scenes for row in scene.get("command_log", [])])
    xyz = commands[:, :3]
    change = np.linalg.norm(np.diff(xyz, axis=0), axis=1)  # change[i - 1]: from command i - 1 to command i
    index = np.arange(1, len(xyz))
    # Scene starts (the first command of each scene after the first) are left out of both: the scene jumped.
    starts = np.cumsum([len(scene.get("command_log", [])) for scene in scenes])[:-1]
    keep = ~np.isin(index, starts)
    # Sync: a base rollout never resets its policy, one command per tick: plans at multiples of n_action_steps.
    # RTC and async merge chunks on their own clock: no boundary index; the window maximum below compares all rows.
    boundary = keep & (index % n_action_steps == 0) if inference == "sync" else np.zeros_like(keep)
    inside = keep & (index % n_action_steps != 0) if inference == "sync" else np.zeros_like(keep)
    windows = [change[i : i + n_action_steps] for i in range(0, len(change) - n_action_steps + 1, n_action_steps)]
    return {
        "policy": policy_type, "inference": inference, "n_action_steps": n_action_steps, "commands": int(len(xyz)),
        "command_rate_hz": summary["command_rate_hz"], "held_ticks": summary["held_ticks"], "ticks": summary["ticks"],
        "scenes": summary["scenes"], "successes": summary["successes"],
        "boundary_jump": _stats(change[boundary]), "within_chunk_change": _stats(change[inside]),
        # The largest change in each window of n_action_steps commands, and the median change: chunk-agnostic.
        "window_max_change": _stats(np.array([w.max() for w in windows])), "change": _stats(change[keep]),
    }


def serve_async(policy_type, checkpoint, work, seconds, fps, robot, name) -> None:
    """Our server and LeRobot's robot client for `seconds`, then Ctrl-C to the client (the arm writes its log)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    logs = [(work / f"rollout_{name}_{side}.log").open("w") for side in ("server", "client")]
    # Ctrl-C must reach the client even when this script runs in the background (where SIGINT is ignored).
    interruptible = dict(cwd=work, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    server = subprocess.Popen([str(BIN / "lerobot-diffuser-policy-server"), "--host=127.0.0.1", f"--port={port}",
                               f"--fps={fps}"], stdout=logs[0], stderr=subprocess.STDOUT, **interruptible)
    try:
        time.sleep(8)  # the server imports LeRobot before it listens
        client = subprocess.Popen(
            [sys.executable, "-m", "lerobot.async_inference.robot_client", f"--server_address=127.0.0.1:{port}", *robot,
             f"--policy_type={policy_type}", f"--pretrained_name_or_path={checkpoint}", "--policy_device=cpu",
             "--actions_per_chunk=8", "--chunk_size_threshold=0.5", f"--fps={fps}", "--task=reach the target"],
            stdout=logs[1], stderr=subprocess.STDOUT, **interruptible)
        log = Path([a for a in robot if a.startswith("--robot.log_path=")][0].split("=", 1)[1])
        time.sleep(seconds + 15)  # the client's start (imports, connect, the policy sent and loaded) is not timed
        client.send_signal(signal.SIGINT)
        deadline = time.time() + 30
        while time.time() < deadline and not (log.exists() and '"summary": true' in log.read_text()):
            time.sleep(0.5)
        client.kill()
    finally:
        server.kill()
        for f in logs:
            f.close()


def _stats(values: np.ndarray) -> dict:
    return {"n": int(len(values)), "mean": float(values.mean()), "p50": float(np.median(values)),
            "p90": float(np.percentile(values, 90))} if len(values) else {"n": 0}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--work", type=Path, default=Path("outputs/bench/chunks"))
    parser.add_argument("--episodes", type=int, default=30)
    parser.add_argument("--steps", type=int, default=600)
    parser.add_argument("--seconds", type=float, default=30.0)
    parser.add_argument("--fps", type=int, default=20)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    args.work = args.work.resolve()  # the async client and server run in it; their paths must not depend on it
    checkpoints = prepare(args.work, args.episodes, args.steps)
    runs = [(p, "sync") for p in POLICIES] + [("diffuser", "rtc"), ("diffuser", "async"), ("decision_diffuser", "async")]
    rows = [rollout(p, checkpoints[p], args.work, args.seconds, args.fps, inference) for p, inference in runs]
    print(f"machine: {platform.machine()}, {platform.processor() or 'cpu'}; {args.episodes} demonstrations, "
          f"{args.steps} training steps each, {args.seconds:.0f} s of lerobot-rollout at {args.fps} Hz")
    print("| policy | inference | boundary jump mean / p90 | within-chunk change mean / p90 | boundary / within | "
          "window max mean | change p50 | commands | held ticks | scenes ok |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        b, w, m, c = row["boundary_jump"], row["within_chunk_change"], row["window_max_change"], row["change"]
        sync = row["inference"] == "sync" and b["n"] and w["n"]
        pair = (f"{b['mean']:.3f} / {b['p90']:.3f} | {w['mean']:.3f} / {w['p90']:.3f} | {b['mean'] / w['mean']:.1f}x"
                if sync else "n/a | n/a | n/a")
        print(f"| {row['policy']} | {row['inference']} | {pair} | {m.get('mean', float('nan')):.3f} | "
              f"{c.get('p50', float('nan')):.3f} | {row['commands']} | {row['held_ticks']} of {row['ticks']} | "
              f"{row['successes']} of {row['scenes']} |")
    if args.json:
        args.json.write_text(json.dumps({"args": {k: str(v) for k, v in vars(args).items()}, "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
