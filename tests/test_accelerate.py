"""Scale-out through LeRobot's own path: `accelerate launch --num_processes=2 lerobot-train ...` on the CPU.

Two processes (gloo) train a planner for a few steps; the checkpoint must load with LeRobot's
`from_pretrained` and plan exactly as the same weights loaded into a policy built in one process,
with the weight average advanced by every optimiser step (lerobot-train calls `update()` on the
unwrapped policy).
"""

import os
import shutil
import subprocess

import pytest
import torch
from cli_helpers import BIN, train_args
from safetensors.torch import load_file

from lerobot_diffuser.policies.decision_diffuser.modeling_decision_diffuser import (
    DecisionDiffuserPolicy,
)
from lerobot_diffuser.policies.diffuser.modeling_diffuser import DiffuserPolicy

POLICIES = {"diffuser": DiffuserPolicy, "decision_diffuser": DecisionDiffuserPolicy}
# What libstdc++ prints when a rank aborts in torch's teardown (a joinable thread destroyed).
TEARDOWN_ABORT = "terminate called without an active exception"


@pytest.mark.parametrize("policy_type", ["decision_diffuser", "diffuser"])
def test_two_process_training_writes_a_checkpoint_that_plans_like_one_process(policy_type, pusht_state_dataset, tmp_path):
    steps = 3
    env = {**os.environ, "OMP_NUM_THREADS": "1"}

    def launch(out):
        command = [
            str(BIN / "accelerate"), "launch", "--multi_gpu", "--num_processes=2", "--num_machines=1",
            "--mixed_precision=no", "--dynamo_backend=no", "--main_process_port=0",
            str(BIN / "lerobot-train"),
            *train_args(policy_type, pusht_state_dataset, out, steps, "--policy.ema_start_step=0"),
        ]
        return subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)

    result = launch(tmp_path / "train")
    if result.returncode != 0 and TEARDOWN_ABORT in result.stderr and "End of training" in result.stderr:
        # torch's gloo backend can abort one rank while the interpreter exits, after LeRobot's
        # `end_training` (seen once in a loaded fresh-clone run, not reproduced in 6 runs alone; see
        # pytorch/pytorch#179291). One fresh try; a second failure of any kind fails the test.
        shutil.rmtree(tmp_path / "train", ignore_errors=True)
        result = launch(tmp_path / "train")
    assert result.returncode == 0, result.stderr[-6000:]
    assert "Effective batch size: 4 x 2 = 8" in result.stdout + result.stderr  # LeRobot saw two processes

    checkpoint = tmp_path / "train" / "checkpoints" / "last" / "pretrained_model"
    policy_class = POLICIES[policy_type]
    loaded = policy_class.from_pretrained(checkpoint).eval()
    weights = load_file(checkpoint / "model.safetensors")
    assert not any(key.startswith("module.") for key in weights), "DDP's wrapper leaked into the checkpoint"
    assert int(weights["ema.num_updates"]) == steps  # update() ran after every optimiser step
    averaged = {k: v for k, v in weights.items() if k.startswith("ema.averaged.")}
    assert any(not torch.equal(v, weights[k.replace("ema.averaged.", "model.", 1)]) for k, v in averaged.items())

    # the same weights in a policy built in this (single) process plan the same plan for the same noise
    single = policy_class(loaded.config, dataset_stats=None)
    single.load_state_dict(loaded.state_dict())
    single.eval()
    state_dim = loaded.config.state_dim
    batch = {key: torch.zeros(1, ft.shape[0]) for key, ft in loaded.config.planned_state_features.items()}
    noise_shape = (1 * loaded.config.num_candidates, loaded.config.horizon, _trajectory_dim(loaded, state_dim))
    noise = torch.randn(noise_shape, generator=torch.Generator().manual_seed(0))
    plans = [p.plan(batch, noise=noise.clone(), generator=torch.Generator().manual_seed(1)) for p in (loaded, single)]
    assert plans[0].candidate_states.shape[-2] == loaded.config.horizon
    torch.testing.assert_close(torch.as_tensor(plans[0].candidate_states), torch.as_tensor(plans[1].candidate_states))


def _trajectory_dim(policy, state_dim: int) -> int:
    """Diffuser denoises [action, state] per step; Decision Diffuser the states alone."""
    return state_dim + (policy.config.action_feature.shape[0] if isinstance(policy, DiffuserPolicy) else 0)

