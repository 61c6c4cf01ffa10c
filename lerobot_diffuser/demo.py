"""`make demo`: from nothing to trained planners compared in closed loop, offline, on a CPU.

The task: reach a target behind an obstacle (robosuite ObstacleReach); the straight path clips
the obstacle, the safe paths go over or around it. A short version of the full loop:

1. `lerobot-diffuser-collect`: scripted multimodal demonstrations (camera + state) into a LeRobotDataset.
2. `lerobot-diffuser-label-returns`: sparse success, time penalty and collision penalty.
3. `lerobot-train` of `diffuser`, `decision_diffuser` and LeRobot's `diffusion` on the labelled dataset.
4. `lerobot-diffuser-eval`: the three next to the `mpc` and `expert` baselines on a few held-out
   seeds, unperturbed and with observation noise, with a Rerun recording of every rollout and plan.

Everything goes under `outputs/demo/` (or --output_dir). Each step's own output, progress bars
included, reaches the terminal and its log file (the log's path is printed when a step fails). The sizes fit
a 2-core CPU in minutes: the point is the pipeline, not the score (a few hundred training steps
do not make a good planner).

    python -m lerobot_diffuser.demo [--output_dir outputs/demo] [--episodes 16] [--steps 150] [--seeds 3]
"""

import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

BIN = Path(sys.executable).parent
TASK = ["--env.type=robosuite", "--env.task=ObstacleReach"]


def run(command: list[str], log: Path) -> None:
    """Run one step with its own output (progress bars included) on the terminal and in `log`."""
    print(f"$ {' '.join([Path(command[0]).name, *command[1:]])}", flush=True)
    terminal = sys.stdout.buffer
    with log.open("wb") as f, subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env={**os.environ, "HF_HUB_OFFLINE": "1"}
    ) as process:
        # Raw bytes as they come, so that tqdm's carriage returns redraw its bar in place.
        while chunk := os.read(process.stdout.fileno(), 4096):
            terminal.write(chunk)
            terminal.flush()
            f.write(chunk)
        returncode = process.wait()
    if returncode != 0:
        raise SystemExit(f"demo step failed ({Path(command[0]).name} exited {returncode}); its whole log: {log}")


SMALL_PLANNER = ["--policy.down_dims=[32,64]", "--policy.horizon=8", "--policy.n_action_steps=4",
                 "--policy.spatial_softmax_num_keypoints=16"]
# LeRobot's Diffusion Policy at the planners' size and sampler (DDIM, 10 steps), so that the rows compare methods.
# Its default ImageNet backbone weights cannot be downloaded offline: trained from scratch, as the planners.
SMALL_DIFFUSION = [*SMALL_PLANNER, "--policy.drop_n_last_frames=3", "--policy.noise_scheduler_type=DDIM",
                   "--policy.num_inference_steps=10", "--policy.diffusion_step_embed_dim=64",
                   "--policy.pretrained_backbone_weights=null", "--policy.use_group_norm=true"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--output_dir", default="outputs/demo")
    parser.add_argument("--episodes", type=int, default=16)
    parser.add_argument("--steps", type=int, default=150)
    parser.add_argument("--seeds", type=int, default=3, help="held-out evaluation seeds (from the `test` panel)")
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

    checkpoints = {}
    for policy_type in ("decision_diffuser", "diffuser", "diffusion"):
        train_dir = out / f"train_{policy_type}"
        extra = SMALL_DIFFUSION if policy_type == "diffusion" else [*SMALL_PLANNER, "--policy.num_candidates=4"]
        print(f"[3/4] lerobot-train --policy.type={policy_type} ({args.steps} steps)", flush=True)
        # The planners condition on the labelled returns; Diffusion Policy trains on the raw collection.
        repo_id, root = ("local/obstacle_reach", raw) if policy_type == "diffusion" else ("local/obstacle_reach_rtg", labelled)
        run([str(BIN / "lerobot-train"), f"--policy.type={policy_type}", f"--dataset.repo_id={repo_id}",
             f"--dataset.root={root}", "--policy.push_to_hub=false", "--policy.device=cpu", *extra,
             f"--steps={args.steps}", "--batch_size=8", "--num_workers=0", f"--save_freq={args.steps}", "--log_freq=50",
             "--wandb.enable=false", f"--output_dir={train_dir}"], out / f"train_{policy_type}.log")
        checkpoints[policy_type] = train_dir / "checkpoints" / "last" / "pretrained_model"

    eval_dir = out / "eval"
    policies = ", ".join(f"{name}: {path}" for name, path in checkpoints.items())
    seeds = ",".join(str(1_000_000 + i) for i in range(args.seeds))
    print(f"[4/4] lerobot-diffuser-eval: 3 trained policies + mpc + expert, {args.seeds} held-out seeds, "
          "with and without observation noise, Rerun on", flush=True)
    run([str(BIN / "lerobot-diffuser-eval"), *TASK, "--env.episode_length=80",
         f"--policies={{{policies}, mpc: builtin, expert: builtin}}", f"--seeds=[{seeds}]",
         "--perturbations=[none, obs_noise=0.02]", "--rerun=true", f"--output_dir={eval_dir}"], out / "eval.log")

    print(f"\ndemo finished in {time.time() - start:.0f}s; everything is in {out}/\n")
    from lerobot_diffuser.evaluation.report import summary_table

    print(summary_table(eval_dir))
    print(f"\nreport:  {eval_dir / 'report.md'}")
    print(f"plots:   {eval_dir / 'success_collision.png'}, {eval_dir / 'paths.png'}")
    print(f"rerun:   {eval_dir / 'rollouts.rrd'}   (open with: rerun {eval_dir / 'rollouts.rrd'})")
    print(f"dataset: lerobot-dataset-viz --repo-id local/obstacle_reach --root {raw} --episode-index 0")


if __name__ == "__main__":
    main()
