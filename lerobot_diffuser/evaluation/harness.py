"""`lerobot-diffuser-eval`: every policy x perturbation x seed of one panel, one artifact folder.

The artifact (`--output_dir`), everything needed to rerun or re-report:

    config.json       resolved flags, checkpoints (path, sha256, training dataset), package versions,
                      git commit, perturbations that did not apply (n/a, with the reason)
    seeds.json        the panel
    episodes.parquet  one row per step (columns: evaluation/trace.py), plan-record fields on planning steps
    metrics.json      per policy x perturbation (evaluation/metrics.py, with 95% intervals)
    failures.json     one label + evidence per failed episode (evaluation/failures.py)
    report.md         tables, postmortem, what each perturbation changed against `none`
    success_collision.png, paths.png     matplotlib plots
    rollouts.rrd      with --rerun=true: camera, states, actions, every candidate plan by verdict
    parts/            one parquet per finished episode (what --resume skips)

Episodes run one after another in a process (with --workers=N, N processes take the jobs, one
policy x perturbation each): with a CPU-sized checkpoint an ObstacleReach episode takes one to a
few seconds here, so a 50-seed panel of one policy takes minutes.
"""


import dataclasses
import json
import logging
import shutil
import subprocess
import sys
import time
import traceback
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import draccus
import numpy as np

from lerobot_diffuser.cli import check_config_file, exit_on_user_error
from lerobot_diffuser.signals import interrupt_on_sigterm
from lerobot_diffuser.errors import EvaluationError
from lerobot_diffuser.evaluation.config import BUILTIN, EvalConfig
from lerobot_diffuser.evaluation.panel import SEEDS_FLAG, check_disjoint, describe_panel, parse_seed_panel, raw_seed_spec
from lerobot_diffuser.evaluation.perturbations import Perturbation, check_applicable, parse_perturbation
from lerobot_diffuser.evaluation.trace import jsonable, plan_fields, step_row
from lerobot_diffuser.envs.tasks import TASKS

PARTS = "parts"
# Flags that do not change what is measured; everything else must match for --resume.
_RUN_ONLY = {"resume", "overwrite", "replay", "rerun", "plot_episodes", "output_dir", "workers"}


def _versions() -> dict[str, str]:
    out = {}
    for package in ("lerobot", "lerobot_policy_diffuser", "torch", "robosuite", "mujoco", "diffusers", "rerun-sdk"):
        try:
            out[package] = version(package)
        except PackageNotFoundError:
            pass
    return out


def _git_commit() -> str | None:
    try:
        result = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=Path(__file__).parent, capture_output=True, text=True, timeout=5
        )
        return result.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def _prepare_output(cfg: EvalConfig) -> Path:
    out = Path(cfg.output_dir)
    if out.exists() and not out.is_dir():
        raise EvaluationError(f"--output_dir={out} is a file; pass a folder for the artifact.")
    if out.exists() and any(out.iterdir()):
        is_artifact = (out / "config.json").exists()
        if cfg.overwrite:
            if not is_artifact:
                raise EvaluationError(
                    f"--overwrite=true refuses to delete {out}: it is not an evaluation artifact (no config.json)."
                )
            shutil.rmtree(out)
        elif not cfg.resume:
            raise EvaluationError(
                f"--output_dir={out} already exists; pass --resume=true to continue that run, --overwrite=true to "
                "replace it, or choose another --output_dir."
            )
        elif not is_artifact:
            raise EvaluationError(f"--resume=true: {out} holds no evaluation artifact (no config.json).")
    elif cfg.resume:
        raise EvaluationError(f"--resume=true but {out} does not exist; drop --resume to start the run.")
    (out / PARTS).mkdir(parents=True, exist_ok=True)
    return out


def _part_name(policy: str, perturbation: Perturbation, seed: int) -> str:
    safe = perturbation.name.replace("=", "-").replace("/", "_")
    return f"{policy}__{safe}__{seed}.parquet"


class Harness:
    def __init__(self, cfg: EvalConfig):
        self.cfg = cfg
        self.panel = parse_seed_panel(cfg.seeds)
        self.perturbations = [parse_perturbation(p) for p in cfg.perturbations]
        self.env_task = getattr(cfg.env, "task", None)
        self.checkpoints: dict[str, dict] = {}
        self.notes: list[str] = []
        for name, source in cfg.policies.items():
            if source == BUILTIN:
                self.checkpoints[name] = {"builtin": name}
                continue
            from lerobot_diffuser.evaluation.agents import (
                check_checkpoint_files,
                checkpoint_hash,
                resolve_checkpoint,
                split_row_source,
                training_dataset_root,
            )

            location, overrides = split_row_source(name, source)
            path = resolve_checkpoint(name, location)
            check_checkpoint_files(name, path)
            root = training_dataset_root(path)
            note = check_disjoint(self.panel, name, root, cfg.allow_training_seeds)
            if note:  # said where the user looks, not only in report.md
                self.notes.append(note)
                print(f"warning: {note}", file=sys.stderr, flush=True)
            self.checkpoints[name] = {"path": str(path), "sha256": checkpoint_hash(path), "dataset_root": str(root) if root else None}
            if overrides:
                self.checkpoints[name]["overrides"] = overrides
        self.max_steps = cfg.max_steps
        self._preflight()

    @classmethod
    def for_jobs(cls, cfg: EvalConfig, checkpoints: dict) -> "Harness":
        """A harness that runs jobs only, with checkpoints already resolved and checked (a worker's)."""
        harness = cls.__new__(cls)
        harness.cfg, harness.checkpoints, harness.notes = cfg, checkpoints, []
        harness.panel = parse_seed_panel(cfg.seeds)
        harness.perturbations = [parse_perturbation(p) for p in cfg.perturbations]
        harness.env_task = getattr(cfg.env, "task", None)
        harness.max_steps = cfg.max_steps
        return harness

    def _preflight(self) -> None:
        """Refuse, before any episode, policies that cannot run on this env (features, baselines' tasks)."""
        from lerobot_diffuser.evaluation.agents import check_features
        from lerobot_diffuser.evaluation.baselines import ExpertAgent, MPCAgent

        for name, source in self.checkpoints.items():
            if source.get("builtin") == "mpc":
                if self.env_task not in TASKS or TASKS[self.env_task].has_mpc_model:  # else n/a, with the reason
                    MPCAgent(self.cfg.mpc, self.env_task)
            elif source.get("builtin") == "expert":
                ExpertAgent(self.cfg.expert, self.env_task, self.cfg.env.features["action"].shape[0])
            else:
                from lerobot_diffuser.evaluation.agents import load_row_config

                check_features(name, load_row_config(name, Path(source["path"]), source.get("overrides", [])), self.cfg.env)

    # ---- agents and envs ---------------------------------------------------------------------

    def make_agent(self, name: str, perturbation: Perturbation, action_dim: int):
        from lerobot_diffuser.evaluation.agents import LeRobotAgent
        from lerobot_diffuser.evaluation.baselines import ExpertAgent, MPCAgent

        source = self.checkpoints[name]
        if source.get("builtin") == "mpc":
            mpc = self.cfg.mpc
            if perturbation.kind == "n_action_steps":  # MPC's own chunk length
                mpc = dataclasses.replace(mpc, execute_steps=int(perturbation.value))
            return MPCAgent(mpc, self.env_task)
        if source.get("builtin") == "expert":
            return ExpertAgent(self.cfg.expert, self.env_task, action_dim)
        return LeRobotAgent(
            name, Path(source["path"]), self.cfg.env, self.cfg.device, perturbation.policy_overrides(), source.get("overrides", [])
        )

    def make_env(self, perturbation: Perturbation):
        import gymnasium as gym

        env_cfg = self.cfg.env
        if env_cfg.gym_id not in gym.registry:
            import importlib

            importlib.import_module(env_cfg.package_name)
        # The same constructor LeRobot's EnvConfig.create_envs uses for each sub-env.
        return gym.make(env_cfg.gym_id, disable_env_checker=env_cfg.disable_env_checker, **env_cfg.gym_kwargs, **perturbation.env_kwargs())

    # ---- one episode -------------------------------------------------------------------------

    def run_episode(self, agent, env, policy: str, perturbation: Perturbation, seed: int, logger) -> list[dict]:
        rows: list[dict] = []
        rng = perturbation.rng(seed)
        started = time.perf_counter()
        step, executed_history = 0, []
        try:
            observation, _ = env.reset(seed=seed)
            unwrapped = env.unwrapped
            if perturbation.kind in ("obstacle_shift", "obstacle_scale"):
                shift = float(perturbation.value) if perturbation.kind == "obstacle_shift" else 0.0
                scale = float(perturbation.value) if perturbation.kind == "obstacle_scale" else 1.0
                observation = unwrapped.change_obstacle(shift_y=shift, scale=scale)
            elif perturbation.kind == "platform_raise":
                observation = unwrapped.change_platform(raise_z=float(perturbation.value))
            agent.reset(unwrapped, seed)
            scene = jsonable(unwrapped.scene_info()) if hasattr(unwrapped, "scene_info") else None
            if logger is not None:
                logger.start_episode(f"{policy}/{perturbation.name}/seed_{seed}", scene)
            limit = self.max_steps or getattr(env.spec, "max_episode_steps", None) or 300
            for step in range(limit):
                seen = perturbation.perturb_observation(observation, rng)
                may_plan = agent.will_plan()
                t0 = time.perf_counter()
                action = np.asarray(agent.act(seen, unwrapped), dtype=np.float32)
                latency_ms = 1e3 * (time.perf_counter() - t0)
                executed_history.append(action)
                k = int(perturbation.value) if perturbation.kind == "action_delay" else 0
                executed = executed_history[max(0, step - k)]
                next_observation, reward, terminated, truncated, info = env.step(executed)
                record = agent.last_plan
                planned = record is not None or (agent.kind == "lerobot" and may_plan)
                row = step_row(policy, perturbation.name, seed, step, observation, executed, reward, info)
                row["scene"] = json.dumps(scene) if step == 0 and scene else ""
                row["planned"] = bool(planned)
                row["plan_latency_ms"] = latency_ms if planned else float("nan")
                row.update(plan_fields(record))
                rows.append(row)
                if logger is not None:
                    logger.log_step(step, observation, executed, record, latency_ms if planned else None)
                observation = next_observation
                if terminated or truncated:
                    break
        except Exception:  # noqa: BLE001  (an episode's failure is data, not the end of the run)
            error = traceback.format_exc()
            row = step_row(policy, perturbation.name, seed, step, {}, None, 0.0, {})
            row.update(plan_fields(None), planned=False, plan_latency_ms=float("nan"), scene="", error=error)
            rows.append(row)
        for row in rows:  # the episode's wall time (reset, policy, env, traces, Rerun): what the benchmark reads
            row["episode_wall_s"] = time.perf_counter() - started
        return rows

    # ---- the run -----------------------------------------------------------------------------

    def run_config(self) -> dict:
        resolved = draccus.encode(self.cfg)
        return {
            "tool": "lerobot-diffuser-eval",
            "config": resolved,
            "measured": {k: v for k, v in resolved.items() if k not in _RUN_ONLY},
            "checkpoints": self.checkpoints,
            "seeds": self.panel,
            "perturbations": [p.name for p in self.perturbations],
            "env": {"type": self.cfg.env.type, "task": self.env_task},
            "versions": _versions(),
            "git_commit": _git_commit(),
            "command": "lerobot-diffuser-eval " + " ".join(sys.argv[1:]),
            "notes": self.notes,
            "not_applicable": {},
            "policy_info": {},
            # "policy|perturbation" -> the row's info, its sampling settings as built included (a perturbation
            # may override them, so they are the row's, not the policy's).
            "row_info": {},
        }

    def run(self) -> Path:
        from tqdm import tqdm

        from lerobot_diffuser.evaluation.report import finalize

        cfg = self.cfg
        print(f"lerobot-diffuser-eval: {describe_panel(cfg.seeds, self.panel)}", flush=True)
        if cfg.torch_threads is not None:
            import torch

            torch.set_num_threads(cfg.torch_threads)
        out = _prepare_output(cfg)
        config = self.run_config()
        if cfg.resume:
            stored = json.loads((out / "config.json").read_text())
            # A setting newer than the stored run, at its default, is what that run did.
            defaults = _defaults()
            measured = {k: v for k, v in config["measured"].items() if k in stored["measured"] or v != defaults.get(k)}
            if stored["measured"] != measured or stored["checkpoints"] != config["checkpoints"]:
                changed = sorted(k for k in set(stored["measured"]) | set(measured)
                                 if stored["measured"].get(k) != measured.get(k))
                if stored["checkpoints"] != config["checkpoints"]:
                    changed.append("checkpoints (content hash)")
                raise EvaluationError(
                    f"--resume=true: {out} was run with other settings ({', '.join(changed)}); resume with the same "
                    "flags and checkpoints, or start a new --output_dir."
                )
            config["not_applicable"], config["policy_info"] = stored["not_applicable"], stored["policy_info"]
            config["row_info"] = stored.get("row_info", {})
        (out / "seeds.json").write_text(json.dumps({"seeds": self.panel, "spec": cfg.seeds}, indent=1))
        self._write_config(out, config)

        logger = None
        if cfg.rerun:
            from lerobot_diffuser.viz.rerun_log import RolloutLogger

            rrd = out / "rollouts.rrd"
            if rrd.exists():  # a resumed run logs its new episodes into a second file
                rrd = out / f"rollouts-resumed-{len(list(out.glob('rollouts*.rrd')))}.rrd"
            logger = RolloutLogger(rrd)

        jobs = [(p, q) for p in cfg.policies for q in self.perturbations]
        total = len(jobs) * len(self.panel)
        done = {f.name for f in (out / PARTS).glob("*.parquet")}
        progress = tqdm(total=total, initial=sum(_part_name(p, q, s) in done for p, q in jobs for s in self.panel),
                        desc="lerobot-diffuser-eval", unit="episode")
        running = {"success": 0, "collided": 0, "n": 0}
        pending = []
        for policy, perturbation in jobs:
            todo = [s for s in self.panel if _part_name(policy, perturbation, s) not in done]
            key = f"{policy}|{perturbation.name}"
            if key in config["not_applicable"]:
                progress.update(len(todo))
                continue
            if not todo:
                continue
            reason = self._not_applicable(policy, perturbation)
            if reason is not None:  # known before building anything
                config["not_applicable"][key] = reason
                self._write_config(out, config)
                progress.update(len(todo))
                continue
            pending.append((policy, perturbation, todo))

        def record(policy, perturbation, info, reason, n_todo) -> None:
            key = f"{policy}|{perturbation.name}"
            if reason is not None:
                config["not_applicable"][key] = reason
                progress.update(n_todo)
            else:
                config["policy_info"][policy] = info
                config["row_info"][key] = info
            self._write_config(out, config)

        def on_episode(key, rows) -> None:
            running["n"] += 1
            running["success"] += any(r["success"] for r in rows)
            running["collided"] += any(bool(r["collision"]) for r in rows)
            progress.update(1)
            progress.set_postfix(row=key, success=f"{running['success'] / running['n']:.0%}",
                                 collided=f"{running['collided'] / running['n']:.0%}")

        try:
            if cfg.workers > 1:
                self._run_parallel(pending, out, progress, record)
            else:
                for policy, perturbation, todo in pending:
                    info, reason = self.run_job(policy, perturbation, todo, out, logger, on_episode,
                                                on_agent=lambda info, p=policy, q=perturbation: record(p, q, info, None, 0))
                    if reason is not None:
                        record(policy, perturbation, None, reason, len(todo))
        except KeyboardInterrupt:
            progress.close()
            if logger is not None:
                logger.close()
            finalize(out)
            raise SystemExit(
                f"lerobot-diffuser-eval: interrupted; {out} holds a valid artifact of the finished episodes. "
                "Continue with the same flags plus --resume=true."
            ) from None
        progress.close()
        if logger is not None:
            logger.close()
        return finalize(out)

    def run_job(self, policy: str, perturbation: Perturbation, todo: list[int], out: Path, logger=None,
                on_episode=None, on_agent=None) -> tuple[dict | None, str | None]:
        """Every seed of `todo` for one policy under one perturbation, each episode's trace written to
        parts/ as it finishes. Returns (policy info, None), or (None, why it is n/a) when the policy
        turned out not to take the perturbation. `on_agent(info)` runs once the agent is built."""
        import pandas as pd

        key = f"{policy}|{perturbation.name}"
        env = self.make_env(perturbation)
        try:
            try:
                agent = self.make_agent(policy, perturbation, env.action_space.shape[0])
            except (ValueError, TypeError) as error:
                if isinstance(error, EvaluationError) or not perturbation.policy_overrides():
                    raise
                return None, f"the policy's config rejects {perturbation.name}: {error}"
            reason = check_applicable(perturbation, agent.kind, self.env_task, agent.has_camera, agent.config_fields)
            if reason is not None:
                return None, reason
            info = _policy_info(agent)
            if on_agent is not None:
                on_agent(info)
            for seed in todo:
                rows = self.run_episode(agent, env, policy, perturbation, seed, logger)
                # Written whole, then renamed: an interrupt mid-write leaves no part that --resume would trust.
                part = out / PARTS / _part_name(policy, perturbation, seed)
                pd.DataFrame(rows).to_parquet(part.with_suffix(".partial"))
                part.with_suffix(".partial").replace(part)
                if on_episode is not None:
                    on_episode(key, rows)
            return info, None
        finally:
            env.close()

    def _run_parallel(self, pending, out: Path, progress, record) -> None:
        """The jobs in `--workers` processes, one (policy, perturbation) job at a time each; the
        progress bar follows the parts as they are written."""
        import multiprocessing

        context = multiprocessing.get_context("spawn")  # a fresh interpreter: no forked MuJoCo / torch state
        seen = len(list((out / PARTS).glob("*.parquet")))
        pool = context.Pool(self.cfg.workers, maxtasksperchild=1)
        try:
            results = [
                (policy, perturbation, len(todo),
                 pool.apply_async(_job_in_worker, (self.cfg, self.checkpoints, policy, perturbation.name, todo, str(out))))
                for policy, perturbation, todo in pending
            ]
            unfinished = list(results)
            while unfinished:
                time.sleep(0.5)
                now = len(list((out / PARTS).glob("*.parquet")))
                progress.update(now - seen)
                seen = now
                for item in [r for r in unfinished if r[3].ready()]:
                    policy, perturbation, n_todo, result = item
                    info, reason = result.get()  # re-raises a worker's error here
                    record(policy, perturbation, info, reason, n_todo)
                    unfinished.remove(item)
            pool.close()
        finally:
            pool.terminate()
            pool.join()

    def _not_applicable(self, policy: str, perturbation: Perturbation) -> str | None:
        source = self.checkpoints[policy]
        kind = source.get("builtin", "lerobot")
        if kind == "lerobot":
            return None  # decided once the policy is loaded (its config and cameras)
        if kind == "mpc" and self.env_task in TASKS and not TASKS[self.env_task].has_mpc_model:
            modelled = ", ".join(name for name, task in sorted(TASKS.items()) if task.has_mpc_model)
            return (f"mpc: builtin has a kinematic model of {modelled} only; {self.env_task} needs a model "
                    "of the grasp's contacts, which it does not have")
        return check_applicable(perturbation, kind, self.env_task, False, set())

    @staticmethod
    def _write_config(out: Path, config: dict) -> None:
        (out / "config.json").write_text(json.dumps(config, indent=1, default=str))


def _defaults() -> dict:
    """The default of every EvalConfig field that has one (what an older artifact ran with)."""
    return {f.name: f.default for f in dataclasses.fields(EvalConfig) if f.default is not dataclasses.MISSING}


def _job_in_worker(cfg: EvalConfig, checkpoints: dict, policy: str, perturbation_name: str, todo: list[int], out: str):
    """One job in a worker process of `--workers`: the harness without its start-up checks (the
    parent made them), with the run's torch threads, as the parent's own loop uses."""
    import signal

    import torch

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent decides what an interrupt ends
    if cfg.torch_threads is not None:
        torch.set_num_threads(cfg.torch_threads)
    logging.getLogger("robosuite_logs").setLevel(logging.ERROR)
    harness = Harness.for_jobs(cfg, checkpoints)
    return harness.run_job(policy, parse_perturbation(perturbation_name), todo, Path(out))


def _policy_info(agent) -> dict:
    state_range = getattr(agent, "state_range", None)
    return {
        "kind": agent.kind,
        "n_action_steps": getattr(agent, "n_action_steps", None),
        "has_camera": agent.has_camera,
        "latency_budget_ms": getattr(agent, "latency_budget_ms", None),
        "state_range": None if state_range is None else [state_range[0].tolist(), state_range[1].tolist()],
        "sampling": getattr(agent, "sampling", {}),
    }


def replay(path: Path) -> Path:
    from lerobot_diffuser.evaluation.report import finalize

    path = Path(path)
    if not (path / "config.json").exists() or not (path / "episodes.parquet").exists():
        raise EvaluationError(
            f"--replay={path} is not an evaluation artifact (needs config.json and episodes.parquet); pass the "
            "--output_dir of a lerobot-diffuser-eval run."
        )
    _check_artifact_files(path)
    return finalize(path, merge_parts=False)


def _check_artifact_files(path: Path) -> None:
    """Name a damaged file of an artifact in one line (what --replay reads: config.json, the trace)."""
    import pyarrow.parquet as pq

    rebuild = (
        "rerun the evaluation with its flags plus --resume=true, which rebuilds the trace from parts/"
        if any((path / PARTS).glob("*.parquet")) else "rerun the evaluation into a new --output_dir"
    )
    try:
        config = json.loads((path / "config.json").read_text())
        if not isinstance(config, dict) or "config" not in config:
            raise ValueError("no 'config' entry")
    except (OSError, ValueError) as error:
        raise EvaluationError(
            f"--replay: {path / 'config.json'} is not an evaluation config ({' '.join(str(error).split())}): the "
            f"artifact at {path} is damaged; {rebuild}."
        ) from None
    try:
        pq.read_table(path / "episodes.parquet")
    except Exception as error:  # noqa: BLE001  (pyarrow raises several kinds for a damaged file)
        raise EvaluationError(
            f"--replay: {path / 'episodes.parquet'} is not a readable parquet file ({' '.join(str(error).split())}): "
            f"the artifact at {path} is damaged; {rebuild}."
        ) from None


def _seeds_as_written(argv: list[str]) -> list[str]:
    """The command line with `--seeds` carried as the text the user wrote (command line or config
    file), quoted so that draccus's YAML parser cannot turn `2:5` into the base-60 integer 125."""
    from lerobot.configs.parser import filter_arg, parse_arg

    raw = raw_seed_spec(argv, parse_arg("config_path", argv))
    if raw is None:
        return argv
    return [*filter_arg(SEEDS_FLAG, argv), f"--{SEEDS_FLAG}={json.dumps(raw)}"]


@exit_on_user_error
def main() -> None:
    from lerobot.configs import parser

    interrupt_on_sigterm()
    argv = sys.argv[1:]
    if "--help" not in argv and "-h" not in argv:
        check_config_file(argv)
        sys.argv[1:] = _seeds_as_written(argv)

    @parser.wrap()
    def _cli(cfg: EvalConfig):
        return replay(cfg.replay) if cfg.replay is not None else Harness(cfg).run()

    logging.getLogger("robosuite_logs").setLevel(logging.ERROR)
    out = _cli()
    from lerobot_diffuser.evaluation.report import summary_table

    print(summary_table(out))
    print(f"lerobot-diffuser-eval: artifact in {out} (report.md, metrics.json, episodes.parquet, failures.json, plots)")


if __name__ == "__main__":
    main()
