import os
from pathlib import Path

import pytest
from cli_helpers import built_once

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("WANDB_MODE", "disabled")
# One torch (OpenMP) thread per pytest-xdist worker, and in every process a test starts (they inherit
# it): `make test` runs a worker per core, and torch's default of a thread per core in each of them
# oversubscribes the cores (a tiny model's step then waits on its threads: the suite's slowest cause on
# 2 cores). Set before torch is imported; the thread count changes no sample or weight a test compares,
# each comparison runs both sides under it.
if os.environ.get("PYTEST_XDIST_WORKER"):
    os.environ.setdefault("OMP_NUM_THREADS", "1")

# LeRobot's AV1 encoder, run as root, leaves the thread that encoded at real-time priority (SCHED_FIFO 99; see
# lerobot_diffuser/data/scheduling.py). Our collectors put it back themselves; a test that writes video through
# LeRobot's own dataset code in this process would not, and every later test's lerobot-train and its data workers
# would inherit it and take the CPU from everything else on the machine (seen in a CI run: a training outside the
# suite slowed from about 1 s to 30 s a step). Each test starts and ends at the scheduling the worker started with.
_SCHEDULING = (os.sched_getscheduler(0), os.sched_getparam(0))


def _restore_scheduling():
    if (os.sched_getscheduler(0), os.sched_getparam(0)) != _SCHEDULING:
        os.sched_setscheduler(0, *_SCHEDULING)


@pytest.fixture(autouse=True)
def _scheduling_as_the_worker_started():
    _restore_scheduling()
    yield
    _restore_scheduling()


@pytest.fixture(scope="session")
def pusht_image_dataset(tmp_path_factory) -> Path:
    """A tiny real LeRobotDataset from LeRobot's pusht simulator: camera, state, action, reward, done,
    success, labelled with returns-to-go by lerobot-diffuser-label-returns."""
    from lerobot_diffuser.pusht_data import collect_and_label_pusht

    build = lambda folder: collect_and_label_pusht(folder / "pusht_image", episodes=3, max_steps=24, with_images=True)  # noqa: E731
    return built_once(tmp_path_factory, "pusht_image", build) / "pusht_image"


@pytest.fixture(scope="session")
def pusht_state_dataset(tmp_path_factory) -> Path:
    """The same, state-only (agent position + environment state, no camera): the papers' setting."""
    from lerobot_diffuser.pusht_data import collect_and_label_pusht

    build = lambda folder: collect_and_label_pusht(folder / "pusht_state", episodes=3, max_steps=24, with_images=False)  # noqa: E731
    return built_once(tmp_path_factory, "pusht_state", build) / "pusht_state"


from cli_helpers import SIM_EPISODE_S, SIM_FPS, SIM_RESET_S  # noqa: E402


@pytest.fixture(scope="session")
def sim_recording(tmp_path_factory):
    """Two episodes recorded by lerobot-record on the simulated arm (--robot.type=robosuite_panda) with
    the scripted expert as teleoperator (--teleop.type=robosuite_expert): (dataset root, the arm's log)."""
    from cli_helpers import run_cli

    def build(base):
        run_cli(
            "lerobot-record", "--robot.type=robosuite_panda", "--robot.id=sim", f"--robot.episode_time_s={SIM_EPISODE_S}",
            f"--robot.reset_time_s={SIM_RESET_S}", f"--robot.log_path={base / 'record.jsonl'}", "--teleop.type=robosuite_expert",
            "--dataset.repo_id=local/sim_reach", f"--dataset.root={base / 'sim_reach'}", f"--dataset.fps={SIM_FPS}",
            f"--dataset.episode_time_s={SIM_EPISODE_S}", f"--dataset.reset_time_s={SIM_RESET_S}", "--dataset.num_episodes=2",
            "--dataset.single_task=reach the target", "--dataset.push_to_hub=false", "--play_sounds=false",
        )

    base = built_once(tmp_path_factory, "robot", build)
    return base / "sim_reach", base / "record.jsonl"


@pytest.fixture(scope="session")
def sim_checkpoints(sim_recording, tmp_path_factory):
    """Each planner trained by lerobot-train for two steps on the recording (Decision Diffuser on its
    return labels): {policy type: checkpoint folder}."""
    from cli_helpers import TINY_POLICY_FLAGS, run_cli

    root, _ = sim_recording
    def build(base):
        labelled = base / "sim_reach_rtg"
        run_cli(
            "lerobot-diffuser-label-returns", "--repo_id=local/sim_reach", f"--root={root}",
            "--output_repo_id=local/sim_reach_rtg", f"--output_root={labelled}", "--reward.type=sparse_success",
            "--reward.successful_episodes=[0,1]",
        )
        for policy_type, repo_id, data in (("diffuser", "local/sim_reach", root), ("decision_diffuser", "local/sim_reach_rtg", labelled)):
            run_cli(
                "lerobot-train", f"--policy.type={policy_type}", f"--dataset.repo_id={repo_id}", f"--dataset.root={data}",
                "--policy.push_to_hub=false", "--steps=2", "--batch_size=4", "--save_freq=2", "--wandb.enable=false",
                "--num_workers=0",  # LeRobot's default workers on a recording like this one: tests/test_user_datasets.py (so101)
                f"--output_dir={base / policy_type}", *TINY_POLICY_FLAGS,
            )

    base = built_once(tmp_path_factory, "robot_train", build)
    return {policy_type: base / policy_type / "checkpoints" / "last" / "pretrained_model" for policy_type in ("diffuser", "decision_diffuser")}
