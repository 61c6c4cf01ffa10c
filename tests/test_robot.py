"""From a checkpoint to a robot, rehearsed on the simulated arm (`--robot.type=robosuite_panda`):
record with LeRobot's own `lerobot-record` and the scripted teleoperator, train both planners on
that recording with `lerobot-train`, and run each checkpoint with `lerobot-rollout` for a few
seconds. And what the arm does with time: a late command costs held ticks, a controller faster than
the arm is slowed to it, scenes reset on the recorder's schedule, bad actions are refused by name."""

import json
import time

import numpy as np
import pytest
from cli_helpers import SIM_FPS as FPS
from cli_helpers import run_cli

from lerobot_diffuser.robots import RobosuiteExpert, RobosuiteExpertConfig, RobosuitePanda, RobosuitePandaConfig



def _log(path):
    lines = [json.loads(line) for line in path.read_text().splitlines()]
    return [line for line in lines if not line.get("summary")], next(line for line in lines if line.get("summary"))


def test_lerobot_record_on_the_simulated_arm_records_one_scene_per_episode(sim_recording):
    from lerobot.datasets import LeRobotDataset

    root, log = sim_recording
    dataset = LeRobotDataset("local/sim_reach", root=root)
    assert dataset.num_episodes == 2 and dataset.fps == FPS
    assert set(dataset.meta.camera_keys) == {"observation.images.agentview"}
    assert dataset.meta.features["observation.state"]["names"][:3] == ["eef_x.pos", "eef_y.pos", "eef_z.pos"]
    assert "observation.environment_state" not in dataset.meta.features  # a robot has no such sensor
    for episode in range(2):
        start, end = (int(dataset.meta.episodes[episode][k]) for k in ("dataset_from_index", "dataset_to_index"))
        states = np.stack([dataset.hf_dataset[i]["observation.state"].numpy() for i in range(start, end)])
        # Each episode starts in a fresh scene: the gripper on the near side of the wall (x < -0.1 m) ...
        assert states[0, 0] < -0.1, states[0, :3]
        # ... and the scene never resets inside it (a reset would teleport the gripper by > 10 cm) ...
        assert np.abs(np.diff(states[:, :3], axis=0)).max() < 0.03
        # ... while the expert drives it (over the wall or around it: which way, and how far in 3 s of a loaded
        # machine's recorder loop, varies; a loaded run moved it 15 cm, 4.6 of them towards the target).
        assert np.linalg.norm(states[-1, :3] - states[0, :3]) > 0.05, states[[0, -1], :3]
    scenes, summary = _log(log)
    assert [s["scene"] for s in scenes] == [0, 1] and summary["scenes"] == 2
    # The expert carried the gripper towards the target beyond the wall (whether it got there in 3 s depends on
    # how fast this machine runs the recorder's loop: the arm holds on ticks the loop misses).
    assert all(s["commands"] > 0 for s in scenes), scenes


@pytest.mark.parametrize("policy_type, inference", [("diffuser", "sync"), ("decision_diffuser", "sync"), ("diffuser", "rtc")])
def test_lerobot_rollout_runs_a_planner_on_the_simulated_arm(policy_type, inference, sim_checkpoints, tmp_path):
    log = tmp_path / "rollout.jsonl"
    # Seconds of LeRobot's loop: enough for a loaded machine's first plan (a whole suite on 2 cores took 0.75 s for
    # a sync plan, and RTC's background thread had delivered no chunk in 5 s once).
    duration = 15 if inference == "rtc" else 8
    returns = policy_type == "diffuser" and inference == "sync"
    result = run_cli(
        "lerobot-rollout", "--strategy.type=base", f"--policy.path={sim_checkpoints[policy_type]}",
        "--robot.type=robosuite_panda", f"--robot.log_path={log}", f"--fps={FPS}", f"--duration={duration}",
        "--task=reach the target", "--play_sounds=false", f"--inference.type={inference}",
        # LeRobot's return to the initial position (3 s of .pos targets) runs once, for the diffuser.
        f"--return_to_initial_position={'true' if returns else 'false'}",
    )
    scenes, summary = _log(log)
    assert "Rollout finished" in result.stderr + result.stdout
    # Every tick of the arm is a command, a held tick or one of LeRobot's position targets, and the planner's
    # chunks reached it. How many of the ticks got a fresh command depends on how fast this machine plans
    # (benchmarks/bench_chunk_boundaries.py measures it): not asserted here, where other tests share the cores.
    assert summary["ticks"] == summary["commands"] + summary["held_ticks"] + summary["position_targets"]
    # That a planned action reached the arm through LeRobot's loop is what holds on any machine. How many did in
    # the `duration` s depends on the load: a loaded CI run (the whole suite on 2 cores) got 1 command of Decision
    # Diffuser's first chunk in 5 s, and RTC's background thread may deliver its first chunk near the end. That a
    # chunk of n_action_steps is executed before replanning is tested in-process
    # (tests/test_policies.py::test_select_action_replans_every_n_action_steps), the prefix inpainting too
    # (test_real_time_chunking_inpaints_the_actions_run_while_planning), and the wall-clock rate is measured by
    # benchmarks/bench_chunk_boundaries.py.
    assert summary["commands"] >= 1, summary
    assert (summary["position_targets"] > 0) == returns


def test_lerobot_rollout_records_episodes_of_a_planner_on_the_simulated_arm(sim_checkpoints, tmp_path):
    """The episodic strategy (LeRobot's lerobot-record for a policy): each episode a fresh scene."""
    from lerobot.datasets import LeRobotDataset

    log, root = tmp_path / "episodic.jsonl", tmp_path / "rollout_sim"
    run_cli(
        "lerobot-rollout", "--strategy.type=episodic", f"--policy.path={sim_checkpoints['decision_diffuser']}",
        "--robot.type=robosuite_panda", "--robot.episode_time_s=2", "--robot.reset_time_s=1", f"--robot.log_path={log}",
        f"--fps={FPS}", "--dataset.repo_id=local/rollout_sim", f"--dataset.root={root}", "--dataset.num_episodes=2",
        "--dataset.episode_time_s=2", "--dataset.reset_time_s=1", f"--dataset.fps={FPS}", "--dataset.push_to_hub=false",
        "--dataset.single_task=reach the target", "--play_sounds=false", "--return_to_initial_position=false",
    )
    dataset = LeRobotDataset("local/rollout_sim", root=root)
    scenes, summary = _log(log)
    assert dataset.num_episodes == 2 and summary["scenes"] == 2
    # Episode k was recorded in scene k: its frames are the commands the arm got in that scene.
    assert [int(dataset.meta.episodes[e]["length"]) for e in range(2)] == [s["commands"] for s in scenes]


def test_real_time_chunking_inpaints_the_actions_run_while_planning(pusht_state_dataset):
    import torch
    from lerobot.rollout.inference.rtc import supports_rtc_inference
    from policy_helpers import current_observation, policy_and_batch

    policy, batch, *_ = policy_and_batch("diffuser", pusht_state_dataset, batch_size=1, n_action_steps=4)
    assert supports_rtc_inference(policy)
    observation = current_observation(batch)
    # LeRobot's RTC engine: the previous chunk's unexecuted actions (normalised), zero-padded to its execution horizon.
    left_over = torch.zeros(10, 2)
    left_over[:5] = torch.linspace(-0.8, 0.8, 10).reshape(5, 2)
    chunk = policy.predict_action_chunk(observation, inference_delay=3, prev_chunk_left_over=left_over)
    torch.testing.assert_close(chunk[0, :3], left_over[:3])  # the 3 actions the arm runs while planning
    assert not torch.allclose(chunk[0, 3], left_over[3])  # the rest is planned
    # A delay past the real left-over inpaints only the real actions, never LeRobot's zero padding.
    assert policy._rtc_prefix(8, left_over).shape == (1, 5, 2)
    assert any("history is that frame repeated" in m for m in policy.notices.said)  # n_obs_steps=2

    dd, *_ = policy_and_batch("decision_diffuser", pusht_state_dataset, batch_size=1)
    assert not supports_rtc_inference(dd)  # it plans states, not actions: LeRobot refuses --inference.type=rtc


def _robot(tmp_path, **overrides) -> RobosuitePanda:
    config = RobosuitePandaConfig(id=f"unit{time.monotonic_ns()}", camera_names="", calibration_dir=tmp_path, **overrides)
    robot = RobosuitePanda(config)
    robot.connect()
    return robot


def test_the_arm_keeps_the_wall_clock(tmp_path):
    robot = _robot(tmp_path)
    try:
        observation = robot.get_observation()
        assert list(observation) == list(robot.observation_features) and len(observation) == 8
        robot.send_action({"dx.vel": 0.0, "dy.vel": 0.0, "dz.vel": 0.0, "gripper.pos": -1.0})
        assert robot.ticks_total == 1 and robot.held_ticks_total == 0
        time.sleep(3.5 / FPS)  # a plan that took 3.5 control periods: the arm held for the whole ones
        robot.get_observation()
        assert robot.held_ticks_total >= 2, robot.held_ticks_total
        assert any("held still" in message for message in robot.notices.said)
        # A controller sending as fast as it can is slowed to the arm's rate (after catching up the
        # part-period the arm was behind, and at most one period ahead of the wall clock).
        start = time.perf_counter()
        for _ in range(10):
            robot.send_action({"dx.vel": 0.1, "dy.vel": 0.0, "dz.vel": 0.0, "gripper.pos": -1.0})
        assert time.perf_counter() - start >= 7 / FPS
        with pytest.raises(ValueError, match=r"expected \['dx.vel', 'dy.vel', 'dz.vel', 'gripper.pos'\]"):
            robot.send_action({"shoulder_pan.pos": 0.0})
        with pytest.raises(ValueError, match="non-finite"):
            robot.send_action({"dx.vel": float("nan"), "dy.vel": 0.0, "dz.vel": 0.0, "gripper.pos": -1.0})
    finally:
        robot.disconnect()
    assert not robot.is_connected


def test_scenes_follow_the_recorders_episode_and_reset_phases(tmp_path):
    robot = _robot(tmp_path, episode_time_s=0.3, reset_time_s=0.2, log_path=str(tmp_path / "log.jsonl"))
    expert = RobosuiteExpert(RobosuiteExpertConfig(robot_id=robot.config.id))
    expert.connect()
    try:
        seen = []
        start = time.perf_counter()
        while robot.scene_index < 2 and time.perf_counter() - start < 30:
            robot.get_observation()
            robot.send_action(expert.get_action())
            seen.append((time.perf_counter() - start, robot.scene_index))
        # Episode 0.3 s, reset 0.2 s: scene 1 appears at an observation at or after 0.5 s, scene 2 after 1.0 s
        # (later when the loop is slow: the phases run from observations, as lerobot-record's do).
        first = {scene: next(t for t, s in seen if s == scene) for scene in (1, 2)}
        assert first[1] >= 0.5 and first[2] >= first[1] + 0.5, seen
        assert len(expert.modes) == 3  # the expert drew a mode in each new scene
    finally:
        robot.disconnect()
    scenes, summary = _log(tmp_path / "log.jsonl")
    assert [s["seed"] for s in scenes] == [0, 1, 2] and summary["scenes"] == 3


def test_the_scripted_teleoperator_names_the_robot_it_cannot_find():
    expert = RobosuiteExpert(RobosuiteExpertConfig(robot_id="nobody"))
    expert.connect()
    with pytest.raises(RuntimeError, match=r"--robot.id='nobody'.*--robot.type=robosuite_panda"):
        expert.get_action()


def test_a_wrong_robot_setting_names_the_field_and_the_choices():
    with pytest.raises(ValueError, match=r"--robot.task='Reach' is not a robosuite task; expected one of EdgeGrasp, Lift, ObstacleReach"):
        RobosuitePandaConfig(task="Reach")


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_a_checkpoint_that_plans_on_simulator_state_is_refused_on_a_robot(policy_type, pusht_state_dataset):
    from lerobot.utils.constants import OBS_ENV_STATE
    from policy_helpers import current_observation, policy_and_batch

    from lerobot_diffuser.errors import PolicyFeatureError

    policy, batch, *_ = policy_and_batch(policy_type, pusht_state_dataset, batch_size=1)
    robot_like = {k: v for k, v in current_observation(batch).items() if k != OBS_ENV_STATE}
    with pytest.raises(PolicyFeatureError, match=rf"no `{OBS_ENV_STATE}`, which this {policy_type} checkpoint plans on .*lerobot-record"):
        policy.select_action(robot_like)
