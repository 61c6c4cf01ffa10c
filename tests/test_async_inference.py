"""LeRobot's async inference with our planners: `lerobot-diffuser-policy-server` (LeRobot's gRPC policy
server, accepting `diffuser` / `decision_diffuser`) and LeRobot's own robot client driving the
simulated arm in another process. Also: the server refuses an unknown type as LeRobot's does,
importing our package leaves LeRobot's `SUPPORTED_POLICIES` as shipped, and a plan on the server
reads the frames of the steps before it, not one frame copied into every history slot."""

import ast
import json
import logging
import os
import pickle
import re
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import pytest
import torch
from cli_helpers import BIN, TINY_POLICY_FLAGS, run_cli

from cli_helpers import SIM_FPS as FPS  # noqa: E402
CONTEXT = SimpleNamespace(peer=lambda: "test-client")  # what a gRPC servicer method reads of its context


@pytest.fixture(scope="module")
def async_server(tmp_path_factory):
    """`lerobot_diffuser.async_server`, imported from a scratch folder: LeRobot's server module makes
    a `logs/` folder in the working directory and reconfigures the root logger when imported."""
    root, cwd = logging.getLogger(), os.getcwd()
    saved = list(root.handlers), root.level
    os.chdir(tmp_path_factory.mktemp("server_import"))
    try:
        from lerobot_diffuser import async_server
    finally:
        os.chdir(cwd)
        root.handlers[:] = saved[0]
        root.setLevel(saved[1])
    return async_server


@pytest.fixture(scope="module")
def untrained_checkpoint(tmp_path_factory) -> Path:
    """An untrained tiny diffuser with the simulated arm's features, saved as lerobot-train saves one
    (weights, config, processors): for what needs a planner loaded, not a trained one."""
    from lerobot.configs.types import FeatureType, PolicyFeature
    from lerobot.policies.factory import make_pre_post_processors
    from policy_helpers import make_config

    from lerobot_diffuser.policies.diffuser.modeling_diffuser import DiffuserPolicy

    def bounds(shape):
        return {"min": -torch.ones(shape), "max": torch.ones(shape), "mean": torch.zeros(shape), "std": torch.ones(shape)}

    image = (3, 1, 1)
    stats = {
        "observation.state": bounds((8,)), "action": bounds((4,)),
        "observation.images.agentview": {"min": torch.zeros(image), "max": torch.ones(image),
                                         "mean": torch.full(image, 0.5), "std": torch.full(image, 0.25)},
    }
    config = make_config(
        "diffuser", vision_backbone="resnet18", output_features={"action": PolicyFeature(FeatureType.ACTION, (4,))},
        input_features={"observation.state": PolicyFeature(FeatureType.STATE, (8,)),
                        "observation.images.agentview": PolicyFeature(FeatureType.VISUAL, (3, 84, 84))},
    )
    out = tmp_path_factory.mktemp("untrained")
    DiffuserPolicy(config, dataset_stats=stats).save_pretrained(out)
    for processor in make_pre_post_processors(config, dataset_stats=stats):
        processor.save_pretrained(out)
    return out


def _shipped_supported_policies() -> list[str]:
    """`SUPPORTED_POLICIES` as written in LeRobot's installed constants.py."""
    from lerobot.async_inference import constants

    for node in ast.parse(Path(constants.__file__).read_text()).body:
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", None) == "SUPPORTED_POLICIES":
            return ast.literal_eval(node.value)
    raise AssertionError("no SUPPORTED_POLICIES in LeRobot's async_inference/constants.py")


def _instructions(policy_type: str, path, lerobot_features: dict | None = None):
    """A `SendPolicyInstructions` request as LeRobot's robot client builds it."""
    from lerobot.async_inference.helpers import RemotePolicyConfig

    return SimpleNamespace(data=pickle.dumps(RemotePolicyConfig(policy_type, str(path), lerobot_features or {}, 4, "cpu")))


def test_importing_our_package_leaves_lerobots_supported_policies_as_shipped(async_server):
    import lerobot_diffuser  # noqa: F401
    from lerobot.async_inference import constants, policy_server

    assert constants.SUPPORTED_POLICIES == _shipped_supported_policies()
    assert policy_server.SUPPORTED_POLICIES is constants.SUPPORTED_POLICIES
    assert policy_server.PolicyServer.__module__ == "lerobot.async_inference.policy_server"
    assert async_server.planner_types() == ["decision_diffuser", "diffuser"]


def test_the_server_accepts_our_planners_and_refuses_an_unknown_type_as_lerobot_does(async_server, tmp_path):
    from lerobot.async_inference import constants, policy_server
    from lerobot.async_inference.configs import PolicyServerConfig

    config, missing = PolicyServerConfig(host="127.0.0.1", port=8080), tmp_path / "no_checkpoint"
    with pytest.raises(ValueError, match="^Policy type diffuser not supported"):  # LeRobot's own server
        policy_server.PolicyServer(config).SendPolicyInstructions(_instructions("diffuser", missing), CONTEXT)

    with async_server.accepting_planners():
        accepted = [*_shipped_supported_policies(), "decision_diffuser", "diffuser"]
        server = policy_server.PolicyServer(config)  # what LeRobot's serve() builds inside the block
        assert isinstance(server, async_server.PlannerPolicyServer)
        with pytest.raises(ValueError) as refused:
            server.SendPolicyInstructions(_instructions("not_a_policy", missing), CONTEXT)
        assert str(refused.value) == f"Policy type not_a_policy not supported. Supported policies: {accepted}"
        for policy_type in ("diffuser", "decision_diffuser"):
            with pytest.raises(Exception) as failed:  # past the type check, to loading a checkpoint that is not there
                server.SendPolicyInstructions(_instructions(policy_type, missing), CONTEXT)
            assert "not supported" not in str(failed.value)
            assert server.policy_type == policy_type
    assert policy_server.SUPPORTED_POLICIES is constants.SUPPORTED_POLICIES == _shipped_supported_policies()
    assert policy_server.PolicyServer.__module__ == "lerobot.async_inference.policy_server"


def test_a_plan_on_the_server_reads_the_frames_of_the_steps_before_it(async_server, untrained_checkpoint):
    import numpy as np
    from lerobot.async_inference.configs import PolicyServerConfig
    from lerobot.async_inference.helpers import TimedObservation, map_robot_keys_to_lerobot_features, raw_observation_to_observation

    from lerobot_diffuser.robots import RobosuitePanda, RobosuitePandaConfig
    from lerobot_diffuser.robots.config_robosuite_panda import STATE_KEYS

    features = map_robot_keys_to_lerobot_features(RobosuitePanda(RobosuitePandaConfig(id="features")))  # not connected
    server = async_server.PlannerPolicyServer(PolicyServerConfig(host="127.0.0.1", port=8080))
    with async_server.accepting_planners():
        server.SendPolicyInstructions(_instructions("diffuser", untrained_checkpoint, features), CONTEXT)
    policy = server.policy
    assert policy.config.n_obs_steps == 2

    def frame(step: int) -> dict:
        state = [0.1 + 0.01 * step, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.02]
        return {**dict(zip(STATE_KEYS, state)), "agentview": np.full((84, 84, 3), 10 * step, dtype=np.uint8)}

    def prepared(raw: dict) -> dict:  # a frame as the policy gets it: LeRobot's preparation, then our preprocessor
        return server.preprocessor(raw_observation_to_observation(raw, features, policy.config.image_features))

    def state(step: int) -> torch.Tensor:
        return prepared(frame(step))["observation.state"]

    # The finding: LeRobot's server hands predict_action_chunk one frame, which a planner with empty
    # queues reads as n_obs_steps copies of it.
    copied = policy._history_batch(prepared(frame(3)))
    assert torch.equal(copied["observation.state"][:, 0], copied["observation.state"][:, 1])

    def send(step: int, must_go: bool = False) -> None:  # as the client's frames reach the servicer
        server._enqueue_observation(TimedObservation(timestamp=time.time(), timestep=step, observation=frame(step), must_go=must_go))

    send(0, must_go=True)
    server._predict_action_chunk(server.observation_queue.get_nowait())  # the first plan: no earlier frame exists
    queue = policy._queues["observation.state"]
    assert all(torch.equal(f, state(0)) for f in queue)
    for step in (1, 2):
        send(step)  # the client streams these; LeRobot's filter drops them (too similar to the last plan's)
    assert server.observation_queue.empty()
    send(3, must_go=True)
    chunk = server._predict_action_chunk(server.observation_queue.get_nowait())
    assert [len(chunk), *chunk[0].get_action().shape] == [policy.config.n_action_steps, 4]
    assert [torch.equal(f, s) for f, s in zip(queue, (state(2), state(3)), strict=True)] == [True, True]
    assert list(server._history_steps) == [2, 3]
    changed = {**frame(3), "agentview": np.zeros((84, 84, 3), dtype=np.uint8)}  # step 3 again (no action ran since)
    server._enqueue_observation(TimedObservation(timestamp=time.time(), timestep=3, observation=changed, must_go=True))
    server._predict_action_chunk(server.observation_queue.get_nowait())
    images = policy._queues["observation.images.agentview"]  # it took the place of step 3's frame
    assert list(server._history_steps) == [2, 3] and torch.equal(queue[0], state(2))
    assert torch.equal(images[0], prepared(frame(2))["observation.images.agentview"])
    assert torch.equal(images[1], prepared(changed)["observation.images.agentview"])


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _default_sigint() -> None:
    # A child of a shell or runner that ignores SIGINT would inherit that; the client ends cleanly
    # (robot disconnected, its log's summary written) only on a KeyboardInterrupt.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _stop(process: subprocess.Popen, grace_s: float, done=lambda: False) -> None:
    """Ctrl-C, then a kill if it has not exited within `grace_s` s, or 3 s after `done()`: LeRobot's
    client can hang in gRPC after its robot disconnected (the KeyboardInterrupt lands inside a gRPC
    call and leaves its lock held; the action thread's join then waits for ever)."""
    if process.poll() is not None:
        return
    process.send_signal(signal.SIGINT)
    deadline = time.monotonic() + grace_s
    while process.poll() is None and time.monotonic() < deadline:
        if done():
            deadline = min(deadline, time.monotonic() + 3)
        time.sleep(0.2)
    if process.poll() is None:
        process.kill()
        process.wait(timeout=10)


@pytest.mark.timeout(420)
def test_a_planner_drives_the_simulated_arm_through_lerobots_async_inference(sim_checkpoints, tmp_path):
    checkpoint = sim_checkpoints["diffuser"]  # trained on two episodes lerobot-record took of the scripted expert (conftest)
    port, log = _free_port(), tmp_path / "robot.jsonl"
    server_log, client_log = tmp_path / "server.log", tmp_path / "client.log"
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "MUJOCO_GL": "egl"}

    def start(args, output: Path) -> subprocess.Popen:
        with output.open("w") as out:  # the child keeps its own descriptor
            return subprocess.Popen(
                [str(a) for a in args], stdout=out, stderr=subprocess.STDOUT, cwd=tmp_path, env=env,
                preexec_fn=_default_sigint,  # noqa: PLW1509
            )

    def output(path: Path) -> str:
        return path.read_text(errors="replace")

    history = re.compile(r"Planner history for observation #(\d+): frames of steps \[([\d, ]*)\]")
    server = client = None
    try:
        server = start([BIN / "lerobot-diffuser-policy-server", "--host=127.0.0.1", f"--port={port}", f"--fps={FPS}"], server_log)
        deadline = time.monotonic() + 120
        while True:
            assert server.poll() is None, f"the server exited {server.returncode}:\n{output(server_log)[-4000:]}"
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", port)) == 0:
                    break
            assert time.monotonic() < deadline, f"the server did not listen:\n{output(server_log)[-4000:]}"
            time.sleep(0.2)
        client = start([
            sys.executable, "-m", "lerobot.async_inference.robot_client", "--robot.type=robosuite_panda",
            f"--robot.log_path={log}", "--task=reach the target", f"--server_address=127.0.0.1:{port}",
            "--policy_type=diffuser", f"--pretrained_name_or_path={checkpoint}", "--policy_device=cpu",
            "--actions_per_chunk=4", "--chunk_size_threshold=0.5", f"--fps={FPS}",
        ], client_log)
        deadline = time.monotonic() + 150
        while len(history.findall(output(server_log))) < 4:  # the first plan and three more: chunks ran in between
            assert client.poll() is None, f"the client exited {client.returncode}:\n{output(client_log)[-4000:]}"
            assert server.poll() is None, f"the server exited {server.returncode}:\n{output(server_log)[-4000:]}"
            assert time.monotonic() < deadline, f"no plans:\n{output(server_log)[-3000:]}\n{output(client_log)[-3000:]}"
            time.sleep(0.5)
        _stop(client, grace_s=30, done=lambda: log.exists() and '"summary": true' in log.read_text())
    finally:
        for process in (client, server):
            if process is not None:
                _stop(process, grace_s=10)

    assert log.exists(), f"the robot wrote no log:\n{output(client_log)[-4000:]}"
    summary = next(line for line in map(json.loads, log.read_text().splitlines()) if line.get("summary"))
    assert summary["commands"] > 0, summary
    plans = [(int(step), [int(s) for s in steps.split(",")]) for step, steps in history.findall(output(server_log))]
    assert plans[0][1] == [plans[0][0]] * 2  # the first plan after connecting has one frame, copied
    for step, steps in plans[1:]:  # every later one: frames of distinct steps, up to the planned one
        assert steps[-1] == step and steps[0] < steps[1], plans
    assert any(steps == [step - 1, step] for step, steps in plans[1:]), plans
