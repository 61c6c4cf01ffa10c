"""Run LeRobot's and our console scripts as a user would."""

import importlib.util
import subprocess
import sys
from pathlib import Path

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


def run_cli(command: str, *args: str, timeout: int = 600) -> subprocess.CompletedProcess:
    """Run one of the installed console scripts (lerobot-train, lerobot-eval, ...) and fail with its output."""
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
