"""Run LeRobot's and our console scripts as a user would."""

import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

from filelock import FileLock

BIN = Path(sys.executable).parent

# Small enough for two CPU cores; every test that trains uses these.
TINY_POLICY_FLAGS = [
    "--policy.down_dims=[16,32]",
    "--policy.horizon=8",
    "--policy.n_action_steps=4",
    "--policy.diffusion_step_embed_dim=16",
    "--policy.spatial_softmax_num_keypoints=8",
    "--policy.vision_backbone=resnet18",
]

# The simulated arm's recording of the tests (conftest.sim_recording): control rate, episode and reset seconds.
SIM_FPS, SIM_EPISODE_S, SIM_RESET_S = 20, 3.0, 1.0

# Our console scripts' entry points (pyproject.toml [project.scripts]): `run_cli` calls these in the
# test's process, as the installed script does, unless `in_process=False`. A subprocess pays LeRobot's
# whole import again (about 10 s of CPU here); the tests that are about the process itself (signals,
# exit status, the installed script) start one. tests/test_cli_errors.py keeps a subprocess per script.
OWN_COMMANDS = {
    "lerobot-diffuser-eval": "lerobot_diffuser.evaluation.harness:main",
    "lerobot-diffuser-collect": "lerobot_diffuser.data.collect:main",
    "lerobot-diffuser-label-returns": "lerobot_diffuser.returns.label:main",
    "lerobot-diffuser-synthesize": "lerobot_diffuser.data.synthesize:main",
    "lerobot-diffuser-collect-metaworld": "lerobot_diffuser.data.metaworld_collect:main",
    "lerobot-diffuser-metaworld": "lerobot_diffuser.evaluation.metaworld_benchmark:main",
}
# LeRobot's scripts that `run_cli` also calls in this process (their entry points in lerobot's
# entry_points.txt). Each still starts its DataLoader workers (in LeRobot's default context, spawn) and its
# vector envs; the subprocess, spawned workers and signals are tested where they are the point:
# tests/test_lerobot_defaults.py, test_accelerate.py, test_cli_errors.py, test_eval_integrity.py.
# lerobot-record and lerobot-rollout keep their process: they drive a robot in wall-clock time.
LEROBOT_COMMANDS = {
    "lerobot-train": "lerobot.scripts.lerobot_train:main",
    "lerobot-eval": "lerobot.scripts.lerobot_eval:main",
}


def run_in_process(command: str, *args: str) -> subprocess.CompletedProcess:
    """One of our commands' (or LeRobot's, LEROBOT_COMMANDS) `main()` here, with its argv, stdout and
    stderr; an uncaught exception ends it as the installed script's would (through `sys.excepthook`:
    exit status 2 for a `UserInputError`, else 1 with the traceback on stderr). What it changes in the
    process (signal handlers, torch threads, the root logger, the one-line error mode of our parsers,
    accelerate's process state) is put back."""
    import contextlib
    import gc
    import importlib
    import io
    import logging
    import signal

    import torch

    from lerobot_diffuser.compat import draccus_errors

    module, name = {**OWN_COMMANDS, **LEROBOT_COMMANDS}[command].split(":")
    main = getattr(importlib.import_module(module), name)
    saved = (list(sys.argv), draccus_errors._OWN_COMMAND[0], torch.get_num_threads(),
             {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGINT)},
             list(logging.getLogger().handlers), logging.getLogger().level)  # LeRobot's init_logging clears them
    out, err, code = io.StringIO(), io.StringIO(), 0
    sys.argv = [str(BIN / command), *args]
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                try:
                    main()
                except Exception as error:  # what the interpreter does with it at the script's top level
                    code = 1
                    sys.excepthook(type(error), error, error.__traceback__)
            except SystemExit as exit_:
                code = exit_.code if isinstance(exit_.code, int) else (0 if exit_.code is None else 1)
    finally:
        sys.argv, draccus_errors._OWN_COMMAND[0] = saved[0], saved[1]
        torch.set_num_threads(saved[2])
        for sig, handler in saved[3].items():
            signal.signal(sig, handler)
        logging.getLogger().handlers[:] = saved[4]
        logging.getLogger().setLevel(saved[5])
        if command in LEROBOT_COMMANDS:
            # lerobot-train's Accelerator: its process-wide state (mixed precision, device) would refuse the
            # next run's settings; a fresh process starts without it. Its DataLoader workers go with the loader.
            from accelerate.state import AcceleratorState

            AcceleratorState._reset_state(reset_partial_state=True)
            gc.collect()
    return subprocess.CompletedProcess([command, *args], code, out.getvalue(), err.getvalue())


def run_cli(command: str, *args: str, timeout: int = 600, in_process: bool = True) -> subprocess.CompletedProcess:
    """Run one of the installed console scripts (lerobot-train, lerobot-eval, ...) and fail with its
    output; ours and LeRobot's train and eval run in this process (`run_in_process`) unless
    `in_process=False`."""
    if in_process and (command in OWN_COMMANDS or command in LEROBOT_COMMANDS):
        result = run_in_process(command, *args)
    else:
        result = subprocess.run([str(BIN / command), *args], capture_output=True, text=True, timeout=timeout)
    if result.returncode != 0:
        raise AssertionError(f"{command} exited {result.returncode}\n--- stdout\n{result.stdout[-4000:]}\n--- stderr\n{result.stderr[-6000:]}")
    return result


def load_benchmark(name: str):
    """Import a script (not a package): a name in benchmarks/ ("bench_training") or a path from the
    repository root ("experiments/<folder>/<script>.py")."""
    root = Path(__file__).resolve().parents[1]
    path = root / name if name.endswith(".py") else root / "benchmarks" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def train_args(
    policy_type: str, dataset_root: Path, output_dir: Path, steps: int = 4, *extra: str, repo_id: str = "local/pusht_scripted"
) -> list[str]:
    """lerobot-train flags for a few CPU steps of a tiny planner."""
    return [
        f"--policy.type={policy_type}",
        f"--dataset.repo_id={repo_id}",
        f"--dataset.root={dataset_root}",
        "--policy.push_to_hub=false",
        "--policy.device=cpu",
        f"--steps={steps}",
        "--batch_size=4",
        "--num_workers=0",  # fast; LeRobot's default workers: tests/test_lerobot_defaults.py
        f"--save_freq={steps}",
        "--log_freq=1",
        "--wandb.enable=false",
        f"--output_dir={output_dir}",
        *TINY_POLICY_FLAGS,
        *extra,
    ]


def eval_args(checkpoint: Path, output_dir: Path, *env_flags: str) -> list[str]:
    """lerobot-eval flags for one short episode on the CPU."""
    return [
        f"--policy.path={checkpoint}",
        *env_flags,
        "--env.episode_length=12",
        "--eval.n_episodes=1",
        "--eval.batch_size=1",
        "--policy.device=cpu",
        f"--output_dir={output_dir}",
    ]


def built_once(tmp_path_factory, name: str, build) -> Path:
    """`build(folder)` once per test run, for every pytest-xdist worker: the first worker to ask builds
    under a file lock in the run's shared temporary folder, the others wait for it and read the same
    files. What it builds is read-only to the tests (each writes its own outputs elsewhere)."""
    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent  # .../pytest-N/popen-gwK -> .../pytest-N, one folder per run
    folder = base / "built_once" / name
    folder.parent.mkdir(parents=True, exist_ok=True)
    with FileLock(str(folder) + ".lock"):
        if not (folder.parent / f"{name}.done").exists():
            shutil.rmtree(folder, ignore_errors=True)  # a build that failed half-way in another worker
            folder.mkdir()
            build(folder)
            (folder.parent / f"{name}.done").touch()
    return folder
