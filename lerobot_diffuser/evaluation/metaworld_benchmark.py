"""`lerobot-diffuser-metaworld`: any Meta-World task, from pixels, through LeRobot's own commands.

    lerobot-diffuser-metaworld --config_path=configs/metaworld.yaml --task=drawer-open-v3

runs, printing each command before it runs it:

1. `lerobot-diffuser-collect-metaworld`: the task's scripted expert inside LeRobot's MetaworldEnv;
2. `lerobot-diffuser-label-returns`: returns-to-go of the declared reward (`--reward`, sparse success);
3. `lerobot-train` of every policy in `--policies` with the shared recipe `--train_args`;
4. `lerobot-eval --env.type=metaworld_eval` of every checkpoint on the test panel (`--eval_episodes` from
   `--eval_seed`, LeRobot's default 1000, far from the demonstrations' seeds), once as it is and once with
   camera noise (`--pixel_noise`), LeRobot's `pc_success` each;

and writes `results.json` and `results.md` in `--output_dir`: per policy and row, `pc_success` as LeRobot
reports it, a 95% Wilson interval, training and evaluation wall time, and a failure label for every
failed episode from the env's episode records (`no_progress`: the hand, or the object, never got 10%
closer to the goal than after the first step; `short_of_goal`: it did, but never within the task's
success radius).

A run that stopped goes on where it stopped with the same command: a finished step (a dataset, a
checkpoint, an evaluation) is kept. A rerun may run some of the policies or no perturbation row; it refuses
other data, recipe or panel settings, and other flags for a policy the folder holds (`run.json` records them).

A table may be measured in parts, on one machine or several: `--join=<an earlier results.json>` keeps that
file's rows, once its settings and its data (the digest of every recorded action, which the collection writes)
are checked to be this run's: the rows of a policy this run does not train, and those of a policy it trains whose
checkpoint has the digest the row records (training is deterministic on one machine and install, not across
machines), which are then not evaluated again. `results.json` names the joined rows.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import shlex
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import draccus

from lerobot_diffuser.cli import check_config_file, exit_on_user_error
from lerobot_diffuser.config_checks import check_finite
from lerobot_diffuser.errors import EvaluationError
from lerobot_diffuser.evaluation.metrics import wilson

RUN_FILE = "run.json"
# A failed episode whose closest distance to the goal is above this fraction of its first: no progress.
NO_PROGRESS_FRACTION = 0.9
# Fields a rerun on the same folder may change: which perturbation row it runs and how many envs run at once
# (the panel's seeds stay); `policies` may be a subset (see _check_run_record); every other must match run.json.
_ROW_CHOICE = {"eval_batch_size", "pixel_noise", "join"}


def _recipe() -> list[str]:
    # The camera recipe of our robosuite tables (configs/train/*pixels*), at Meta-World's camera: the 480x480
    # frame resized to 96x96 and randomly cropped to 84x84 in training (centre crop in evaluation).
    return ["--steps=2000", "--batch_size=32", "--save_freq=2000", "--log_freq=100", "--seed=1000",
            "--wandb.enable=false", "--policy.push_to_hub=false", "--policy.horizon=16", "--policy.n_action_steps=8",
            "--policy.n_obs_steps=1", "--policy.down_dims=[64,128,256]", "--policy.resize_shape=[96,96]",
            "--policy.crop_ratio=0.875", "--policy.use_group_norm=true", "--policy.pretrained_backbone_weights=null"]


def _policies() -> dict[str, list[str]]:
    return {
        "diffusion": ["--policy.type=diffusion", "--policy.drop_n_last_frames=7", "--policy.noise_scheduler_type=DDIM",
                      "--policy.num_inference_steps=10", "--policy.diffusion_step_embed_dim=64"],
        "diffuser": ["--policy.type=diffuser", "--policy.ema_start_step=1000"],
        "decision_diffuser": ["--policy.type=decision_diffuser", "--policy.ema_start_step=1000"],
    }


@dataclass
class MetaworldBenchmarkConfig:
    """One Meta-World task: collect, label, train and evaluate every policy, one table."""

    # A Meta-World task, one of its 50 `-v3` names (reach-v3, drawer-open-v3, pick-place-v3, ...).
    task: str
    # Folder of the run (data/, train/<policy>/, eval/<policy>/<row>/, results.json, results.md); empty = outputs/metaworld/<task>.
    output_dir: str = ""
    # Expert demonstrations recorded (lerobot-diffuser-collect-metaworld --episodes).
    demonstrations: int = 50
    # Std of the Gaussian noise on the expert's actions (clipped to [-1, 1]).
    action_noise: float = 0.1
    # Env seed of the first demonstration; demonstration i uses seed + i (far from the test panel's).
    collect_seed: int = 100000
    # Steps a demonstration may take; it ends at the first success.
    collect_max_steps: int = 500
    # The reward the returns are labelled with (lerobot-diffuser-label-returns --reward.type); sparse_success reads next.success.
    reward: str = "sparse_success"
    # Discount of the returns-to-go.
    discount: float = 0.99
    # Policy name -> its own lerobot-train flags (with --policy.type), each trained with train_args too; default: the three. Beside --config_path these add to the file's (draccus merges).
    policies: dict[str, list[str]] = field(default_factory=_policies)
    # lerobot-train flags every policy gets: the camera recipe (steps, batch, image size, crop, encoder, seed).
    train_args: list[str] = field(default_factory=_recipe)
    # Episodes of the test panel (lerobot-eval --eval.n_episodes).
    eval_episodes: int = 50
    # Env seed of the first test episode (lerobot-eval --seed; LeRobot's default).
    eval_seed: int = 1000
    # Envs run at once (lerobot-eval --eval.batch_size); 0 = LeRobot's choice from the CPU count.
    eval_batch_size: int = 0
    # Steps an evaluation episode may take; 500 is Meta-World's limit, what `lerobot-eval --env.type=metaworld` runs.
    episode_length: int = 500
    # The perturbation row: std of the camera noise in uint8 levels at 480x480 (--env.pixel_noise); 52 is about 8
    # levels after the policies' resize to 96x96; 0 = no perturbation row. Default 52.
    pixel_noise: float = 52.0
    # An earlier run's results.json (e.g. a published docs/results/metaworld_<task>.json, measured in another
    # sitting): its rows join this table, once its settings and data digest are checked to be this run's (a
    # trained policy's rows only if its checkpoint digest matches; those are not evaluated again). Default: empty, none.
    join: str = ""

    def __post_init__(self):
        check_finite(self)
        from lerobot_diffuser.envs.metaworld_env import check_task

        try:
            check_task(self.task)
        except ValueError as error:
            raise EvaluationError(str(error)) from None
        for name in ("demonstrations", "eval_episodes", "collect_max_steps"):
            if getattr(self, name) < 1:
                raise EvaluationError(f"--{name}={getattr(self, name)}: expected a positive number.")
        if not 1 <= self.episode_length <= 500:
            raise EvaluationError(f"--episode_length={self.episode_length}: expected 1 to 500 (Meta-World's own limit).")
        if self.pixel_noise < 0 or self.eval_batch_size < 0:
            raise EvaluationError("--pixel_noise and --eval_batch_size: expected numbers >= 0.")
        if not self.policies:
            raise EvaluationError("--policies is empty; expected at least one policy, e.g. {diffusion: [--policy.type=diffusion]}.")
        for name, flags in self.policies.items():
            types = [flag for flag in flags if flag.startswith("--policy.type=")]
            if len(types) != 1:
                raise EvaluationError(f"--policies: {name}'s flags {flags} must hold exactly one --policy.type=..., e.g. "
                                      "--policy.type=diffuser.")
        owned = [flag for flag in [*self.train_args, *sum(self.policies.values(), [])]
                 if flag.split("=")[0] in ("--dataset.repo_id", "--dataset.root", "--output_dir", "--job_name")]
        if owned:
            raise EvaluationError(f"{owned[0]}: the runner sets the dataset and output folders itself; remove it from "
                                  "--train_args / --policies.")
        if not self.output_dir:
            self.output_dir = f"outputs/metaworld/{self.task}"

    @property
    def rows(self) -> dict[str, list[str]]:
        """Row name -> its lerobot-eval env flags beyond the panel's."""
        rows = {"none": []}
        if self.pixel_noise > 0:
            rows[f"pixel_noise={self.pixel_noise:g}"] = [f"--env.pixel_noise={self.pixel_noise}"]
        return rows


def _run(command: list[str]) -> float:
    """Run one command as a user would (its output on this screen); its wall time in seconds."""
    print("$ " + shlex.join(command), flush=True)
    start = time.monotonic()
    result = subprocess.run([str(Path(sys.executable).parent / command[0]), *command[1:]])
    if result.returncode != 0:
        raise EvaluationError(f"`{command[0]}` ended with exit status {result.returncode} (its output is above); fix "
                              "what it says and rerun this command: finished steps are kept.")
    return time.monotonic() - start


def _check_run_record(out: Path, cfg: MetaworldBenchmarkConfig) -> None:
    """Refuse to mix settings in one folder. A rerun may pick which rows it runs (a subset of --policies, another
    or no --pixel_noise row) and how many envs run at once; a policy it shares with the folder must have the same
    flags, and everything else (data, recipe, panel) must match. run.json keeps every policy the folder holds."""
    record = {k: v for k, v in dataclasses.asdict(cfg).items() if k not in _ROW_CHOICE}
    path = out / RUN_FILE
    policies = dict(cfg.policies)
    if path.exists():
        before = json.loads(path.read_text())
        changed = sorted(k for k in (set(before) | set(record)) - _ROW_CHOICE - {"policies"} if before.get(k) != record.get(k))
        changed += sorted(f"policies.{name}" for name, flags in cfg.policies.items()
                          if before.get("policies", {}).get(name, flags) != flags)
        if changed:
            raise EvaluationError(f"--output_dir={out} holds a run with other settings ({', '.join(changed)}); pass a new "
                                  "--output_dir, or the same settings to go on with it.")
        policies = {**before.get("policies", {}), **policies}
    elif out.exists() and any(out.iterdir()):
        raise EvaluationError(f"--output_dir={out} exists and is not a run of this command (no {RUN_FILE}); choose a new folder.")
    out.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({**record, "policies": policies}, indent=2))


def _timed(out: Path, step: str, command: list[str], done: Path) -> float:
    """Run a step unless it finished before (`done` exists); its wall time, kept in timing/<step>.json."""
    wall = out / "timing" / f"{step}.json"
    if done.exists() and wall.exists():
        print(f"kept {step}: {done} (finished before)", flush=True)
        return json.loads(wall.read_text())["wall_s"]
    seconds = _run(command)
    wall.parent.mkdir(exist_ok=True)
    wall.write_text(json.dumps({"wall_s": seconds, "command": shlex.join(command)}))
    return seconds


def failure_label(record: dict) -> str | None:
    """The label of one episode record of `--env.type=metaworld_eval` (None for a success)."""
    if record["success"]:
        return None
    return "no_progress" if record["closest_distance"] > NO_PROGRESS_FRACTION * record["first_distance"] else "short_of_goal"


def _episode_records(row_dir: Path, cfg: MetaworldBenchmarkConfig, successes: list[bool]) -> list[dict]:
    """The env's records of a finished evaluation, checked against what lerobot-eval reports and what was asked."""
    log = row_dir / "episodes.jsonl"
    records = sorted((json.loads(line) for line in log.read_text().splitlines()), key=lambda r: r["seed"])
    seeds = [r["seed"] for r in records]
    expected = list(range(cfg.eval_seed, cfg.eval_seed + cfg.eval_episodes))
    if seeds != expected or {r["task"] for r in records} != {cfg.task}:
        raise EvaluationError(f"{log}: episodes of seeds {seeds[:3]}... ({len(seeds)}) of {sorted({r['task'] for r in records})}, "
                              f"not the panel asked for ({cfg.task}, seeds {expected[0]} to {expected[-1]}); delete {row_dir} and rerun.")
    if [r["success"] for r in records] != list(successes):
        raise EvaluationError(f"{log}: the env's successes disagree with lerobot-eval's eval_info.json; delete {row_dir} and rerun.")
    return records


def _join_refused(cfg: MetaworldBenchmarkConfig, what: str) -> EvaluationError:
    return EvaluationError(f"--join={cfg.join}: that run differs from this one in {what}; its rows cannot join this "
                           "table. Run it with the same settings, or leave --join out.")


def _earlier_run(cfg: MetaworldBenchmarkConfig) -> dict | None:
    """`--join`'s results, refused (before anything runs) unless that run had this run's settings: data, recipe,
    panel, and the flags of a policy both hold. Its recorded actions are compared once the data exists."""
    if not cfg.join:
        return None
    try:
        earlier = json.loads(Path(cfg.join).read_text())
    except (OSError, ValueError):
        earlier = None
    settings = earlier.get("config") if isinstance(earlier, dict) else None
    if not (isinstance(settings, dict) and isinstance(settings.get("policies"), dict) and isinstance(earlier.get("rows"), list)):
        raise EvaluationError(f"--join={cfg.join}: expected the results.json of an earlier lerobot-diffuser-metaworld "
                              "run (with its config and rows); check the path.")
    skip = _ROW_CHOICE | {"policies", "output_dir"}
    mine = {k: v for k, v in dataclasses.asdict(cfg).items() if k not in skip}
    changed = sorted(k for k in set(mine) | (set(settings) - skip) if settings.get(k) != mine.get(k))
    changed += sorted(f"policies.{name}" for name, flags in cfg.policies.items()
                      if settings["policies"].get(name, flags) != flags)
    if changed:
        raise _join_refused(cfg, ", ".join(changed))
    return earlier


def run_benchmark(cfg: MetaworldBenchmarkConfig) -> dict:
    out = Path(cfg.output_dir)
    joining = _earlier_run(cfg)
    _check_run_record(out, cfg)
    data, labelled = out / "data" / "demonstrations", out / "data" / "labelled"
    name = cfg.task.replace("-", "_")
    (out / "data").mkdir(exist_ok=True)
    if not (data / "meta" / "collection.json").exists():
        _run(["lerobot-diffuser-collect-metaworld", f"--task={cfg.task}", f"--repo_id=local/metaworld_{name}", f"--root={data}",
              f"--episodes={cfg.demonstrations}", f"--seed={cfg.collect_seed}", f"--action_noise={cfg.action_noise}",
              f"--max_steps={cfg.collect_max_steps}"])
    if not (labelled / "meta" / "info.json").exists():
        _run(["lerobot-diffuser-label-returns", f"--repo_id=local/metaworld_{name}", f"--root={data}",
              f"--output_repo_id=local/metaworld_{name}_rtg", f"--output_root={labelled}", f"--reward.type={cfg.reward}",
              f"--discount={cfg.discount}"])
    collection = json.loads((data / "meta" / "collection.json").read_text())
    expert, digest = collection["expert_success_rate"], collection.get("actions_sha256")
    if digest is None:
        raise EvaluationError(f"{data / 'meta' / 'collection.json'} records no actions digest (collected by an older "
                              f"release); delete {data.parent} and rerun this command to collect again.")
    if joining and joining.get("data", {}).get("actions_sha256") != digest:
        raise _join_refused(cfg, "the recorded actions (data.actions_sha256)")
    earlier, earlier_policies = (joining["rows"], joining["config"]["policies"]) if joining else ([], {})
    rows = [row for row in earlier if row["policy"] not in cfg.policies]
    for policy, flags in cfg.policies.items():
        train_dir = out / "train" / policy
        checkpoint = train_dir / "checkpoints" / "last" / "pretrained_model"
        if train_dir.exists() and not (checkpoint / "config.json").exists():
            raise EvaluationError(f"{train_dir} holds an unfinished training (no {checkpoint.relative_to(train_dir)}); delete "
                                  "that folder and rerun this command.")
        train_s = _timed(out, f"train_{policy}", [
            "lerobot-train", f"--dataset.repo_id=local/metaworld_{name}_rtg", f"--dataset.root={labelled}", *cfg.train_args,
            *flags, f"--output_dir={train_dir}", f"--job_name=metaworld_{name}_{policy}"], checkpoint / "config.json")
        asked = next(flag for flag in flags if flag.startswith("--policy.type=")).split("=", 1)[1]
        trained = json.loads((checkpoint / "config.json").read_text())["type"]
        if trained != asked:
            raise EvaluationError(f"{checkpoint} is a {trained} checkpoint, not the {asked} asked for; delete {train_dir} and rerun.")
        with (checkpoint / "model.safetensors").open("rb") as file:
            weights = hashlib.file_digest(file, "sha256").hexdigest()
        reusable = {r["row"]: r for r in earlier if r["policy"] == policy and r.get("checkpoint_sha256") == weights}
        if any(r["policy"] == policy for r in earlier) and not reusable:
            print(f"{policy}: this checkpoint's weights differ from those of --join's rows (another machine's arithmetic?); "
                  "its rows are measured again here", flush=True)
        for row, env_flags in cfg.rows.items():
            if row in reusable:
                print(f"joined {policy} {row} from {cfg.join} (the same checkpoint)", flush=True)
                rows.append(reusable[row])
                continue
            row_dir = out / "eval" / policy / row
            # Unfinished: lerobot-eval stopped before its eval_info.json, or this command before its timing file
            # (run again into the same folder, the env's episode log would hold the panel twice).
            finished = (row_dir / "eval_info.json").exists() and (out / "timing" / f"eval_{policy}_{row}.json").exists()
            if row_dir.exists() and not finished:
                print(f"removing the unfinished evaluation {row_dir}", flush=True)
                shutil.rmtree(row_dir)
            eval_s = _timed(out, f"eval_{policy}_{row}", [
                "lerobot-eval", f"--policy.path={checkpoint}", "--env.type=metaworld_eval", f"--env.task={cfg.task}",
                f"--env.episode_length={cfg.episode_length}", f"--env.episode_log={row_dir / 'episodes.jsonl'}", *env_flags,
                f"--eval.n_episodes={cfg.eval_episodes}", f"--eval.batch_size={cfg.eval_batch_size}", f"--seed={cfg.eval_seed}",
                f"--output_dir={row_dir}"], row_dir / "eval_info.json")
            info = json.loads((row_dir / "eval_info.json").read_text())
            successes = [bool(s) for task in info["per_task"] for s in task["metrics"]["successes"]]
            records = _episode_records(row_dir, cfg, successes)
            labels = [label for label in map(failure_label, records) if label]
            rows.append({
                "policy": policy, "row": row, "pc_success": info["overall"]["pc_success"],
                "successes": sum(successes), "n": len(successes), "interval": wilson(sum(successes), len(successes)),
                "failures": {label: labels.count(label) for label in sorted(set(labels))},
                "train_s": round(train_s, 1), "eval_s": round(eval_s, 1), "checkpoint_sha256": weights,
            })
    config = dataclasses.asdict(cfg)
    config["policies"] = {**{r["policy"]: earlier_policies[r["policy"]] for r in rows if r["policy"] not in cfg.policies},
                          **cfg.policies}
    joined = [f"{r['policy']} {r['row']}" for r in rows if any(r is e for e in earlier)]
    result = {"task": cfg.task, "expert_success_rate": expert, "config": config, "rows": rows,
              "data": {"actions_sha256": digest}, "joined": {"from": cfg.join, "rows": joined},
              "evaluation": "lerobot-eval --env.type=metaworld_eval (LeRobot's MetaworldEnv, its 480x480 corner2 camera)"}
    (out / "results.json").write_text(json.dumps(result, indent=2))
    (out / "results.md").write_text(table(result))
    return result


def table(result: dict) -> str:
    lines = [f"Meta-World {result['task']} from pixels (expert success in the demonstrations: {result['expert_success_rate']:.0%}); "
             f"{result['evaluation']}.", "",
             "| policy | row | pc_success | 95% interval | failures | train s | eval s |", "|---|---|---|---|---|---|---|"]
    if result.get("joined", {}).get("rows"):
        lines[1:1] = ["", f"Rows {', '.join(result['joined']['rows'])} are those of {result['joined']['from']} "
                          "(the same settings and recorded actions)."]
    for r in result["rows"]:
        interval = r["interval"]
        failures = ", ".join(f"{k} {v}" for k, v in r["failures"].items()) or "-"
        lines.append(f"| {r['policy']} | {r['row']} | {r['pc_success']:.1f} ({r['successes']}/{r['n']}) | "
                     f"{100 * interval['low']:.0f}-{100 * interval['high']:.0f} | {failures} | {r['train_s']:.0f} | {r['eval_s']:.0f} |")
    return "\n".join(lines) + "\n"


@exit_on_user_error
def main() -> None:
    check_config_file(sys.argv[1:])
    cfg = draccus.parse(MetaworldBenchmarkConfig)
    result = run_benchmark(cfg)
    print(table(result), end="")
    print(f"wrote {Path(cfg.output_dir) / 'results.json'} and results.md")


if __name__ == "__main__":
    main()
