"""The small-data run of this folder's README: collect, label, train 11 policies, one evaluation artifact.

Each step is skipped where its output is complete (a rerun after an interruption continues); its own output
reaches the terminal and a log file under --output_dir. Uses `make demo`'s commands and recipe (imported, so
the two cannot drift apart).

    python experiments/2026-12-24-small-data/run.py [--output_dir outputs/small_data]
"""

import argparse
import json
import shutil
from pathlib import Path

from lerobot_diffuser.demo import BIN, DIFFUSION, MODES, STATE_SIZE, TASK, run

STEPS = 3000
SEEDS = "1000000:1000030"
PERTURBATIONS = "[none,obs_noise=0.01]"
ENV, COLLECT, _, DIFFUSION_STATE, _ = MODES["state"]
LABELS = ["--reward.type=composite", "--reward.success_bonus=1.0", "--reward.time_penalty=0.01",
          "--reward.collision_penalty=0.5", "--discount=0.99"]
# collection name -> (episodes, first seed, extra collector flags)
COLLECTIONS = {
    "expert_20": (20, 0, []),
    "expert_200": (200, 0, []),
    "expert_220": (220, 0, []),
    "noisy_200": (200, 20, ["--expert.noise_std=0.3", "--env.episode_length=40"]),
}
# data row -> (the collection Diffusion Policy trains on or None, the labelled dataset the planners train on)
ROWS = {
    "expert_20": ("expert_20", "expert_20_rtg"),
    "expert_200": ("expert_200", "expert_200_rtg"),
    "plus_action_free_200": (None, "action_free_rtg"),
    "plus_suboptimal_200": ("suboptimal_220", "suboptimal_rtg"),
}


def make_step(out: Path, logs: Path):
    """A `step(name, clear, command, env)` that runs `command` unless it finished before (its marker under
    out/done/); a partial output (`clear`) is removed first."""

    def step(name: str, clear: Path, command: list[str], env: dict[str, str] | None = None) -> None:
        marker = out / "done" / name
        if marker.exists():
            print(f"(done before) {name}", flush=True)
            return
        shutil.rmtree(clear, ignore_errors=True)
        run(command, logs / f"{name}.log", env)
        marker.parent.mkdir(exist_ok=True)
        marker.touch()

    return step


def train_command(policy_type: str, root: Path, train_dir: Path) -> tuple[list[str], dict[str, str] | None]:
    """The rule's `lerobot-train` command (and its extra environment) for one policy on one dataset."""
    extra = [*STATE_SIZE, *DIFFUSION_STATE, *DIFFUSION] if policy_type == "diffusion" else [
        *STATE_SIZE, f"--policy.ema_start_step={int(0.6 * STEPS)}"]
    schedule = [f"--steps={STEPS}", f"--save_freq={STEPS}", f"--log_freq={STEPS // 10}"]
    command = [str(BIN / "lerobot-train"), f"--policy.type={policy_type}", f"--dataset.repo_id=local/{root.name}",
               f"--dataset.root={root}", "--policy.push_to_hub=false", "--policy.device=cpu", *extra, *schedule,
               "--wandb.enable=false", f"--output_dir={train_dir}"]
    return command, {"LEROBOT_DIFFUSER_FAST_QUERIES": "1"} if policy_type == "diffusion" else None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--output_dir", default="outputs/small_data")
    out = Path(parser.parse_args().output_dir).resolve()
    data, logs = out / "data", out / "logs"
    logs.mkdir(parents=True, exist_ok=True)

    step = make_step(out, logs)

    for name, (episodes, seed, flags) in COLLECTIONS.items():
        step(f"collect_{name}", data / name, [str(BIN / "lerobot-diffuser-collect"), *TASK, *ENV, *COLLECT, *flags,
                             f"--episodes={episodes}", f"--seed={seed}", f"--repo_id=local/{name}",
                             f"--root={data / name}"])
    step("merge", data / "suboptimal_220", [str(BIN / "lerobot-edit-dataset"), "--operation.type=merge",
                                     "--new_repo_id=local/suboptimal_220", f"--new_root={data / 'suboptimal_220'}",
                                     "--operation.repo_ids=[local/expert_20,local/noisy_200]",
                                     f"--operation.roots=[{data / 'expert_20'},{data / 'noisy_200'}]"])
    action_free = ",".join(str(i) for i in range(20, 220))
    for source, labelled, extra in (("expert_20", "expert_20_rtg", []), ("expert_200", "expert_200_rtg", []),
                                    ("expert_220", "action_free_rtg", [f"--action_free_episodes=[{action_free}]"]),
                                    ("suboptimal_220", "suboptimal_rtg", [])):
        step(f"label_{labelled}", data / labelled, [str(BIN / "lerobot-diffuser-label-returns"), f"--repo_id=local/{source}",
                                 f"--root={data / source}", f"--output_repo_id=local/{labelled}",
                                 f"--output_root={data / labelled}", *LABELS, *extra])

    policies = {}
    for row, (raw, labelled) in ROWS.items():
        for policy_type in ("diffusion", "diffuser", "decision_diffuser"):
            if policy_type == "diffusion" and raw is None:
                continue
            name = f"{policy_type}_{row}"
            train_dir = out / "train" / name
            checkpoint = train_dir / "checkpoints" / "last" / "pretrained_model"
            root = data / (raw if policy_type == "diffusion" else labelled)
            step(f"train_{name}", train_dir, *train_command(policy_type, root, train_dir))
            policies[name] = checkpoint

    eval_dir = out / "eval"
    rows = ", ".join(f"{name}: {path}" for name, path in policies.items())
    step("eval", eval_dir, [str(BIN / "lerobot-diffuser-eval"), *TASK, *ENV, f"--policies={{{rows}}}",
                                  f"--seeds={SEEDS}", f"--perturbations={PERTURBATIONS}",
                                  f"--output_dir={eval_dir}"])
    (out / "table.md").write_text(table(json.loads((eval_dir / "metrics.json").read_text())["rows"]))
    print((out / "table.md").read_text())


def _cell(metric: dict) -> str:
    return f"{round(30 * metric['value'])} [{100 * metric['low']:.0f}, {100 * metric['high']:.0f}]"


def table(rows: dict, data_rows=ROWS) -> str:
    """The README's table: per data row (`data_rows`) and policy, successes and colliding episodes of 30, with Wilson
    intervals (%)."""
    lines = ["| data | policy | success, clean (of 30) [95%] | colliding, clean | success, obs_noise=0.01 | colliding, "
             "obs_noise=0.01 | failure labels, clean |", "|---|---|---|---|---|---|---|"]
    for row in data_rows:
        for policy_type in ("diffusion", "diffuser", "decision_diffuser"):
            clean, noisy = rows.get(f"{policy_type}_{row}|none"), rows.get(f"{policy_type}_{row}|obs_noise=0.01")
            if clean is None:
                lines.append(f"| {row} | {policy_type} | (cannot use action-free episodes: its expert_20 row) | | | | |")
                continue
            labels = ", ".join(f"{k} {v}" for k, v in sorted(clean["failure_labels"].items())) or "none"
            lines.append(f"| {row} | {policy_type} | {_cell(clean['success_rate'])} | {_cell(clean['collision_rate'])} | "
                         f"{_cell(noisy['success_rate'])} | {_cell(noisy['collision_rate'])} | {labels} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
