"""LeRobot as it ships: the `lerobot-train` / `lerobot-eval` settings a user may leave at LeRobot's
default or switch on, each run through our planners at least once (tiny), or refused in one line.

| setting (LeRobot 0.6.1) | LeRobot's default | our planners | test |
|---|---|---|---|
| `--num_workers` | 4, spawned (`--dataloader_multiprocessing_context=spawn`), `prefetch_factor` 4, persistent | the same samples as `--num_workers=0` | `test_planners_train_at_lerobots_defaults_on_the_samples_of_one_process` |
| `--batch_size` | 8 | trains | the same |
| `--optimizer.*` / `--scheduler.*` | the policy's preset (`use_policy_training_preset=true`) | trains | the same |
| `--policy.device` | unset: LeRobot picks cuda, mps or cpu | trains on what LeRobot picked | the same |
| `LEROBOT_DIFFUSER_FAST_QUERIES=1` (ours, opt-in for other policies) | off | LeRobot's `diffusion` with 2 spawned workers trains on its own samples | `test_the_opt_in_fast_queries_survive_spawned_workers_for_lerobots_diffusion` |
| `--dataset.image_transforms.enable` | false | true: trains | `test_image_transforms_amp_and_an_episode_subset` |
| `--policy.use_amp` | false | true: trains under accelerate's autocast (bf16 on the CPU) and plans under `torch.autocast`, as `lerobot-eval` runs it | the same |
| `--dataset.episodes` | all | a subset: trains on those frames only | the same |
| `--policy.compile_model` / `--policy.compile_mode` | false / reduce-overhead (inherited from Diffusion Policy) | either set is refused in one line (our planners do not torch.compile; `--policy.frozen_inference` serves CPU planning) | `test_compile_model_is_refused_in_one_line`, `tests/test_config_surface.py` |
| `--resume` | false | true continues from the saved step | `tests/test_train_eval_cli.py::test_train_resume_and_eval` |
| `--eval.batch_size`, `--eval.use_async_envs` | 0 = auto (1 on 2 cores), async | > 1: one plan, warm start and state filter per env, kept apart; our robosuite env in LeRobot's async (forkserver) envs | `test_vector_envs_keep_each_envs_plan_apart`, `test_lerobot_eval_with_two_envs`, `tests/test_evaluation.py::test_lerobot_eval_steps_two_async_robosuite_envs` |
| `--dataset.eval_split`, `--eval_steps` | 0 | held-out loss: works (LeRobot's own path) | not run here |
| `--dataset.streaming` | false | not supported offline: LeRobot's streaming dataset reads the Hub | not run here |

The slow part is LeRobot's own: every spawned DataLoader worker imports LeRobot again (about 10 s of
CPU each here), so these tests pay it where it is the point.
"""

import json
import os
import re
import subprocess
from unittest import mock

import pytest
import torch
from cli_helpers import BIN, TINY_POLICY_FLAGS, eval_args, run_cli, run_in_process
from policy_helpers import current_observation, policy_and_batch
from safetensors.torch import load_file

REPO_ID = "local/pusht_scripted"


def _train(dataset_root, out, *flags: str, env: dict | None = None) -> subprocess.CompletedProcess:
    """lerobot-train with only what a user must pass (dataset, output, no Hub, no wandb), tiny nets, 2 steps."""
    args = [
        f"--dataset.repo_id={REPO_ID}", f"--dataset.root={dataset_root}", "--policy.push_to_hub=false",
        "--wandb.enable=false", "--steps=2", "--log_freq=1", f"--output_dir={out}", *flags,
    ]
    if "--num_workers=0" in flags:  # no worker, nothing of the process tested: LeRobot's main() here, under `env`
        with mock.patch.dict(os.environ, env or {}):
            result = run_in_process("lerobot-train", *args)
    else:  # LeRobot's own process: its spawned workers import what a user's do, under the environment given
        result = subprocess.run([str(BIN / "lerobot-train"), *args], capture_output=True, text=True, timeout=600,
                                env={**os.environ, **(env or {})})
    assert result.returncode == 0, f"lerobot-train {' '.join(args)}\n{result.stderr[-5000:]}"
    return result


def _weights(out) -> dict:
    return load_file(out / "checkpoints" / "last" / "pretrained_model" / "model.safetensors")


def _assert_same_weights(a: dict, b: dict) -> None:
    assert a.keys() == b.keys()
    for key in a:
        assert torch.equal(a[key], b[key]), f"{key}: the runs trained on different samples"


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_planners_train_at_lerobots_defaults_on_the_samples_of_one_process(policy_type, pusht_image_dataset, tmp_path):
    """The README's command as a user types it: no --num_workers (LeRobot's 4 spawned workers), no
    --batch_size (8), no --policy.device. Before the reader pickled, a spawned worker died at once."""
    policy = [f"--policy.type={policy_type}", *TINY_POLICY_FLAGS]
    defaults = _train(pusht_image_dataset, tmp_path / "defaults", *policy)
    one_process = _train(pusht_image_dataset, tmp_path / "workers_0", *policy, "--num_workers=0")
    _assert_same_weights(_weights(tmp_path / "defaults"), _weights(tmp_path / "workers_0"))
    recorded = json.loads((tmp_path / "defaults" / "checkpoints" / "last" / "pretrained_model" / "train_config.json").read_text())
    assert (recorded["num_workers"], recorded["batch_size"], recorded["dataloader_multiprocessing_context"]) == (4, 8, "spawn")
    assert recorded["policy"]["device"] == "cpu"  # what LeRobot picked on this machine, recorded
    # The crash this guards against: a spawned worker that could not unpickle the dataset "exited unexpectedly"
    # before step 1. Once training has finished, LeRobot's process exit may still terminate workers of its
    # loader (multiprocessing's atexit; torch then reports "killed by signal: Terminated"): a loaded CI run did.
    output = defaults.stderr + one_process.stderr
    assert "exited unexpectedly" not in output and "Can't get attribute" not in output and "pickle" not in output.lower()
    assert re.findall(r"DataLoader worker \(pid \d+\) is killed by signal: (\w+)", output) in ([], ["Terminated"])


def test_the_opt_in_fast_queries_survive_spawned_workers_for_lerobots_diffusion(pusht_state_dataset, tmp_path):
    diffusion = [
        "--policy.type=diffusion", "--policy.device=cpu", "--policy.down_dims=[16,32]", "--policy.horizon=8",
        "--policy.n_action_steps=4", "--policy.diffusion_step_embed_dim=16", "--batch_size=4",
    ]
    _train(pusht_state_dataset, tmp_path / "fast", *diffusion, "--num_workers=2", env={"LEROBOT_DIFFUSER_FAST_QUERIES": "1"})
    _train(pusht_state_dataset, tmp_path / "shipped", *diffusion, "--num_workers=0", env={"LEROBOT_DIFFUSER_FAST_QUERIES": "0"})
    _assert_same_weights(_weights(tmp_path / "fast"), _weights(tmp_path / "shipped"))


def test_a_planners_dataset_pickles_into_a_spawned_worker(pusht_image_dataset):
    """What a spawned DataLoader worker receives: the reader keeps the one-column query after
    pickling, and a spawned worker's samples are the main process's, bit for bit."""
    import pickle

    from lerobot_diffuser.compat.dataset_queries import OneColumnReader

    *_, dataset = policy_and_batch("decision_diffuser", pusht_image_dataset)
    assert type(dataset.reader) is OneColumnReader
    dataset[3]  # the one-column views are built and cached
    copied = pickle.loads(pickle.dumps(dataset))
    assert type(copied.reader) is OneColumnReader
    loader = lambda workers: torch.utils.data.DataLoader(  # noqa: E731
        dataset, batch_size=8, shuffle=False, num_workers=workers,
        multiprocessing_context="spawn" if workers else None,
    )
    # Run the spawned loader to its end, so that its worker exits here: an iterator dropped after one batch is
    # shut down whenever it is collected, and the worker it terminates then is reported by torch's SIGCHLD handler
    # into whatever runs at that moment (once, a later in-process lerobot-train's stderr in this worker).
    spawned, main = list(loader(1))[0], next(iter(loader(0)))
    for key, value in main.items():
        if isinstance(value, torch.Tensor):
            assert torch.equal(value, spawned[key]), key


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_image_transforms_amp_and_an_episode_subset(policy_type, pusht_image_dataset, tmp_path):
    out = tmp_path / "train"
    result = _train(
        pusht_image_dataset, out, f"--policy.type={policy_type}", *TINY_POLICY_FLAGS, "--policy.device=cpu",
        "--num_workers=0", "--batch_size=4", "--dataset.image_transforms.enable=true", "--policy.use_amp=true",
        "--dataset.episodes=[0,2]",
    )
    assert "dataset.num_episodes=2" in result.stderr + result.stdout
    checkpoint = out / "checkpoints" / "last" / "pretrained_model"
    config = json.loads((checkpoint / "train_config.json").read_text())
    assert config["policy"]["use_amp"] is True and config["dataset"]["episodes"] == [0, 2]
    assert all(torch.isfinite(w).all() for w in _weights(out).values())

    # Plan through the checkpoint under autocast, as lerobot-eval runs a use_amp policy.
    from lerobot.policies.factory import make_pre_post_processors
    from lerobot_diffuser.policies.decision_diffuser.modeling_decision_diffuser import DecisionDiffuserPolicy
    from lerobot_diffuser.policies.diffuser.modeling_diffuser import DiffuserPolicy

    policy_class = {"diffuser": DiffuserPolicy, "decision_diffuser": DecisionDiffuserPolicy}[policy_type]
    policy = policy_class.from_pretrained(checkpoint)
    preprocessor, postprocessor = make_pre_post_processors(policy.config, pretrained_path=str(checkpoint))
    _, batch, *_ = policy_and_batch(policy_type, pusht_image_dataset, batch_size=2)
    observation = current_observation(batch)
    with torch.no_grad(), torch.autocast(device_type="cpu"):
        action = postprocessor(policy.select_action(observation))
    assert action.shape == (2, 2) and torch.isfinite(action).all()


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_compile_model_is_refused_in_one_line(policy_type, pusht_state_dataset, tmp_path):
    # In this process (the installed script's one-line exit through sys.excepthook: tests/test_cli_errors.py).
    result = run_in_process(
        "lerobot-train", f"--policy.type={policy_type}", f"--dataset.repo_id={REPO_ID}",
        f"--dataset.root={pusht_state_dataset}", "--policy.push_to_hub=false", "--policy.compile_model=true",
        f"--output_dir={tmp_path / 'out'}",
    )
    assert result.returncode == 2, result.stderr[-3000:]
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith(f"error: --policy.compile_model=true is not supported by {policy_type}")
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_vector_envs_keep_each_envs_plan_apart(policy_type, pusht_state_dataset):
    """`lerobot-eval --eval.batch_size=2` steps two envs through one policy: env 0's actions must not
    depend on what env 1 sees, over several replans with warm start and the state filter on."""
    overrides = dict(warm_start=True, state_filter_gain=0.5, num_candidates=2)
    policy, batch, *_ = policy_and_batch(policy_type, pusht_state_dataset, batch_size=8, **overrides)
    frames = current_observation(batch)
    pick = lambda rows: {key: value[rows] for key, value in frames.items()}  # noqa: E731

    def rollout(rows) -> torch.Tensor:
        policy.reset()
        torch.manual_seed(0)
        actions = [policy.select_action(pick([rows[0] + step % 2, rows[1] + step % 2])) for step in range(9)]
        assert policy.last_plan.warm_started
        return torch.stack(actions, dim=1)  # (2 envs, 9 steps, action)

    first, second = rollout([0, 2]), rollout([0, 5])
    torch.testing.assert_close(first[0], second[0], rtol=0, atol=0)  # env 0 saw the same: it did the same
    assert not torch.equal(first[1], second[1])  # env 1 saw something else (so the check can fail)


def test_lerobot_eval_with_two_envs(pusht_state_dataset, tmp_path):
    """Two vectorised pusht envs in one lerobot-eval run. LeRobot's async envs start in forkserver
    processes where gym_pusht is not imported (its env id is unknown there, for LeRobot's own
    policies too), so this runs them in one process."""
    out = tmp_path / "train"
    run_cli("lerobot-train", f"--policy.type=diffuser", f"--dataset.repo_id={REPO_ID}", f"--dataset.root={pusht_state_dataset}",
            "--policy.push_to_hub=false", "--policy.device=cpu", "--steps=1", "--batch_size=4", "--num_workers=0",
            "--wandb.enable=false", f"--output_dir={out}", *TINY_POLICY_FLAGS)
    checkpoint = out / "checkpoints" / "last" / "pretrained_model"
    args = [a for a in eval_args(checkpoint, tmp_path / "eval", "--env.type=pusht", "--env.obs_type=environment_state_agent_pos")
            if not a.startswith("--eval.")]
    run_cli("lerobot-eval", *args, "--eval.n_episodes=2", "--eval.batch_size=2", "--eval.use_async_envs=false")
    info = json.loads((tmp_path / "eval" / "eval_info.json").read_text())
    assert info["overall"]["n_episodes"] == 2
