"""`make demo`: from nothing to trained planners compared in closed loop, offline, on a CPU.

The task: reach a target behind a wall (robosuite ObstacleReach); the straight path clips the
wall, the safe paths go over or around it. From the state (end-effector, gripper, target and
wall positions), the full loop with real commands:

1. `lerobot-diffuser-collect`: scripted multimodal demonstrations into a LeRobotDataset.
2. `lerobot-diffuser-label-returns`: success bonus, time penalty, collision penalty.
3. `lerobot-train` of `diffuser`, `decision_diffuser` and LeRobot's `diffusion` at one budget, at
   LeRobot's own training settings (data-loader workers included) and the planners' defaults.
4. `lerobot-diffuser-eval`: the three next to the `mpc` and `expert` baselines on held-out seeds
   of the `test` panel, with a Rerun recording of every rollout and plan.

`--cameras` (`make demo-cameras`) runs the same loop from the two cameras at a size that only checks
the pipeline: a few hundred training steps do not make a camera planner, and its learned rows fail.

Everything goes under `outputs/demo/` (or `outputs/demo_cameras/`, or --output_dir). Each step's own
output, progress bars included, reaches the terminal and its log file (the log's path is printed
when a step fails).

    python -m lerobot_diffuser.demo [--output_dir DIR] [--episodes N] [--steps S] [--seeds K] [--cameras]
"""

import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

from lerobot_diffuser.evaluation.panel import NAMED_PANELS

BIN = Path(sys.executable).parent
TASK = ["--env.type=robosuite", "--env.task=ObstacleReach"]


def run(command: list[str], log: Path, env: dict[str, str] | None = None) -> None:
    """Run one step with its own output (progress bars included) on the terminal and in `log`."""
    print(f"$ {' '.join([Path(command[0]).name, *command[1:]])}", flush=True)
    terminal = sys.stdout.buffer
    with log.open("wb") as f, subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env={**os.environ, "HF_HUB_OFFLINE": "1", **(env or {})}
    ) as process:
        # Raw bytes as they come, so that tqdm's carriage returns redraw its bar in place.
        while chunk := os.read(process.stdout.fileno(), 4096):
            terminal.write(chunk)
            terminal.flush()
            f.write(chunk)
        returncode = process.wait()
    if returncode != 0:
        raise SystemExit(f"demo step failed ({Path(command[0]).name} exited {returncode}); its whole log: {log}")


# One size for all three learned policies, so that the rows compare methods at one budget.
STATE_SIZE = ["--policy.down_dims=[32,64]", "--policy.horizon=16", "--batch_size=32",
              # LeRobot's Diffusion Policy preset at 10x its learning rate and a fifth of its warm-up: the
              # demo's budget is 3000 steps, not LeRobot's 100k (experiments/2026-12-22-demo-budget and
              # experiments/2026-12-24-demo-budget-faster-machine).
              "--policy.optimizer_lr=1e-3", "--policy.scheduler_warmup_steps=100"]
CAMERA_SIZE = ["--policy.down_dims=[32,64]", "--policy.horizon=8", "--policy.n_action_steps=4",
               "--policy.spatial_softmax_num_keypoints=16"]
# LeRobot's Diffusion Policy at the planners' sampler (DDIM, 10 steps), 8 actions executed per plan
# as Diffuser. Its default ImageNet backbone weights cannot be downloaded offline: trained from
# scratch, as the planners' encoders are.
DIFFUSION = ["--policy.noise_scheduler_type=DDIM", "--policy.num_inference_steps=10",
             "--policy.diffusion_step_embed_dim=64", "--policy.pretrained_backbone_weights=null",
             "--policy.use_group_norm=true"]
MODES = {
    # name: (env flags, collect flags, size flags, Diffusion Policy flags, defaults of --episodes --steps --seeds)
    "state": (["--env.obs_type=state"], ["--hold_steps=4"], STATE_SIZE,
              ["--policy.n_action_steps=8", "--policy.drop_n_last_frames=7", "--policy.crop_shape=null"], (100, 3000, 10)),
    "cameras": ([], [], CAMERA_SIZE, ["--policy.drop_n_last_frames=3"], (16, 150, 3)),
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cameras", action="store_true",
                        help="the camera pipeline at a size that only checks it (make demo-cameras)")
    parser.add_argument("--output_dir", default=None, help="default outputs/demo, or outputs/demo_cameras")
    parser.add_argument("--episodes", type=int, default=None, help="demonstrations (state: 100, cameras: 16)")
    parser.add_argument("--steps", type=int, default=None, help="training steps per policy (state: 3000, cameras: 150)")
    parser.add_argument("--seeds", type=int, default=None, help="seeds of the panel evaluated (state: 10, cameras: 3)")
    parser.add_argument("--episode_length", type=int, default=None,
                        help="steps an evaluated episode may take (state: the task's 200, cameras: 80)")
    parser.add_argument("--panel", choices=("test", "validation"), default="test",
                        help="the held-out seed panel the first --seeds come from (validation: to choose sizes on)")
    args = parser.parse_args()
    mode = "cameras" if args.cameras else "state"
    env_flags, collect_flags, size, diffusion_flags, (episodes, steps, n_seeds) = MODES[mode]
    for name in ("episodes", "steps", "seeds", "episode_length"):
        if getattr(args, name) is not None and getattr(args, name) < 1:
            parser.error(f"--{name}={getattr(args, name)}: expected a positive number")
    episodes, steps, n_seeds = args.episodes or episodes, args.steps or steps, args.seeds or n_seeds
    episode_length = args.episode_length or (80 if args.cameras else None)  # a pipeline check need not wait 200 steps

    out = Path(args.output_dir or ("outputs/demo_cameras" if args.cameras else "outputs/demo")).resolve()
    if out.exists():
        shutil.rmtree(out)  # the demo's own folder: every run starts clean
    out.mkdir(parents=True)
    start = time.time()
    raw, labelled = out / "obstacle_reach", out / "obstacle_reach_rtg"
    what = "camera and state" if args.cameras else "state"

    print(f"[1/4] collecting {episodes} ObstacleReach demonstrations ({what})", flush=True)
    run([str(BIN / "lerobot-diffuser-collect"), *TASK, *env_flags, *collect_flags, f"--episodes={episodes}",
         "--repo_id=local/obstacle_reach", f"--root={raw}"], out / "collect.log")
    print("[2/4] labelling returns: success bonus, time penalty, collision penalty", flush=True)
    run([str(BIN / "lerobot-diffuser-label-returns"), "--repo_id=local/obstacle_reach", f"--root={raw}",
         "--output_repo_id=local/obstacle_reach_rtg", f"--output_root={labelled}", "--reward.type=composite",
         "--reward.success_bonus=1.0", "--reward.time_penalty=0.01", "--reward.collision_penalty=0.5",
         "--discount=0.99"], out / "label.log")

    checkpoints = {}
    schedule = [f"--steps={steps}", f"--save_freq={steps}", f"--log_freq={max(1, steps // 10)}"]
    for policy_type in ("diffuser", "decision_diffuser", "diffusion"):
        train_dir = out / f"train_{policy_type}"
        # The planners' weight average starts at 60% of the budget, as in this project's recipes.
        extra = [*size, *diffusion_flags, *DIFFUSION] if policy_type == "diffusion" else [
            *size, f"--policy.ema_start_step={int(0.6 * steps)}"]
        print(f"[3/4] lerobot-train --policy.type={policy_type} ({steps} steps)", flush=True)
        # The planners condition on the labelled returns; Diffusion Policy trains on the raw collection.
        repo_id, root = ("local/obstacle_reach", raw) if policy_type == "diffusion" else ("local/obstacle_reach_rtg", labelled)
        run([str(BIN / "lerobot-train"), f"--policy.type={policy_type}", f"--dataset.repo_id={repo_id}",
             f"--dataset.root={root}", "--policy.push_to_hub=false", "--policy.device=cpu", *extra, *schedule,
             "--wandb.enable=false", f"--output_dir={train_dir}"], out / f"train_{policy_type}.log",
            # LeRobot's own data path, with this package's one-column queries (the same samples, faster): the
            # planners get them by default, Diffusion Policy by this documented opt-in, so that no row
            # waits on data loading the others are spared.
            env={"LEROBOT_DIFFUSER_FAST_QUERIES": "1"} if policy_type == "diffusion" else None)
        checkpoints[policy_type] = train_dir / "checkpoints" / "last" / "pretrained_model"

    eval_dir = out / "eval"
    policies = ", ".join(f"{name}: {path}" for name, path in checkpoints.items())
    first, stop = NAMED_PANELS[args.panel]
    seeds = ",".join(str(seed) for seed in range(first, min(stop, first + n_seeds)))
    print(f"[4/4] lerobot-diffuser-eval: 3 trained policies + mpc + expert, {n_seeds} seeds of the {args.panel} panel, Rerun on", flush=True)
    short = [f"--env.episode_length={episode_length}"] if episode_length else []
    run([str(BIN / "lerobot-diffuser-eval"), *TASK, *env_flags, *short,
         f"--policies={{{policies}, mpc: builtin, expert: builtin}}", f"--seeds=[{seeds}]",
         "--perturbations=[none]", "--rerun=true", f"--output_dir={eval_dir}"], out / "eval.log")

    print(f"\ndemo finished in {time.time() - start:.0f}s; everything is in {out}/\n")
    from lerobot_diffuser.evaluation.report import summary_table

    print(summary_table(eval_dir))
    if args.cameras:
        print("\n(a pipeline check: the camera policies trained for a few hundred steps, too few to succeed)")
    print(f"\nreport:  {eval_dir / 'report.md'}")
    print(f"plots:   {eval_dir / 'success_collision.png'}, {eval_dir / 'paths.png'}")
    print(f"rerun:   {eval_dir / 'rollouts.rrd'}   (open with: rerun {eval_dir / 'rollouts.rrd'})")
    print(f"dataset: lerobot-dataset-viz --repo-id local/obstacle_reach --root {raw} --episode-index 0")


if __name__ == "__main__":
    main()
