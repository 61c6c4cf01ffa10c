"""Collection throughput vs the bare robosuite env (frames or steps per second, this machine).

    MUJOCO_GL=egl HF_HUB_OFFLINE=1 .venv/bin/python benchmarks/bench_collect.py [--task ObstacleReach] [--episodes 20]

Rows:
  bare robosuite, camera   robosuite.make(task) with its own 84x84 agentview observation and
                           default rendering (visual meshes, shadows), hard_reset=False
  bare robosuite, no cam   the same without camera observations
  our env, camera          RobosuiteGymEnv as lerobot-eval builds it (render_quality=fast)
  our env, no camera       the same with obs_type=state
  collect (images|video|state)  lerobot-diffuser-collect end to end (expert, env, LeRobotDataset
                           writing, episode saving, finalize, card) for --episodes episodes

The issue's bar: the collector with a camera must not be more than 20% slower than the bare env
with a camera. The machine is shared; the load average is printed with the results.
"""

import argparse
import json
import logging
import os
import tempfile
import time
from pathlib import Path

import numpy as np


def _bare_robosuite(task: str, camera: bool, steps: int) -> float:
    import robosuite
    from robosuite.utils.log_utils import ROBOSUITE_DEFAULT_LOGGER

    from lerobot_diffuser.envs.robosuite_env import controller_config

    ROBOSUITE_DEFAULT_LOGGER.setLevel(logging.WARNING)
    if task == "ObstacleReach":
        import lerobot_diffuser.envs.obstacle_reach  # noqa: F401  (registers the robosuite task)
    env = robosuite.make(
        task,
        robots="Panda",
        controller_configs=controller_config("OSC_POSITION"),
        use_camera_obs=camera,
        has_offscreen_renderer=camera,
        has_renderer=False,
        camera_names="agentview",
        camera_heights=84,
        camera_widths=84,
        hard_reset=False,
        ignore_done=True,
        renderer="mujoco",  # no on-screen viewer; offscreen rendering is robosuite's default path
    )
    env.reset()
    rng = np.random.default_rng(0)
    start = time.perf_counter()
    for i in range(steps):
        if i and i % 60 == 0:
            env.reset()
        env.step(rng.uniform(-0.3, 0.3, size=4))
    rate = steps / (time.perf_counter() - start)
    env.close()
    return rate


def _our_env(task: str, camera: bool, steps: int) -> float:
    from lerobot_diffuser.envs import RobosuiteEnvConfig, make_robosuite_env

    env = make_robosuite_env(RobosuiteEnvConfig(task=task, obs_type="pixels_agent_pos" if camera else "state"))
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    start = time.perf_counter()
    for i in range(steps):
        if i and i % 60 == 0:
            env.reset()
        env.step(rng.uniform(-0.3, 0.3, size=4).astype(np.float32))
    rate = steps / (time.perf_counter() - start)
    env.close()
    return rate


def _collect(task: str, episodes: int, obs_type: str, use_videos: bool) -> tuple[float, int]:
    import datasets

    from lerobot_diffuser.data.collect import CollectConfig, collect
    from lerobot_diffuser.envs import RobosuiteEnvConfig

    datasets.disable_progress_bars()
    with tempfile.TemporaryDirectory() as tmp:
        cfg = CollectConfig(
            env=RobosuiteEnvConfig(task=task, obs_type=obs_type),
            episodes=episodes,
            repo_id="local/bench",
            root=Path(tmp) / "bench",
            use_videos=use_videos,
        )
        start = time.perf_counter()
        dataset = collect(cfg)
        elapsed = time.perf_counter() - start
        frames = dataset.meta.total_frames
    return frames / elapsed, frames


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default="ObstacleReach", choices=["ObstacleReach", "Lift"])
    parser.add_argument("--episodes", type=int, default=20, help="episodes per collection row")
    parser.add_argument("--steps", type=int, default=300, help="steps per bare-env row")
    args = parser.parse_args()

    rows = {
        "bare robosuite, camera": _bare_robosuite(args.task, True, args.steps),
        "bare robosuite, no camera": _bare_robosuite(args.task, False, args.steps),
        "our env, camera": _our_env(args.task, True, args.steps),
        "our env, no camera": _our_env(args.task, False, args.steps),
    }
    frames = {}
    for label, obs_type, videos in (
        ("collect, camera as images", "pixels_agent_pos", False),
        ("collect, camera as video", "pixels_agent_pos", True),
        ("collect, no camera", "state", False),
    ):
        rows[label], frames[label] = _collect(args.task, args.episodes, obs_type, videos)

    load = os.getloadavg()
    print(f"\n{args.task}, 84x84 agentview, {os.cpu_count()} CPU cores, load average {load[0]:.2f} {load[1]:.2f}")
    print("| what | frames (steps) / s |\n|---|---|")
    for label, rate in rows.items():
        extra = f" ({frames[label]} frames)" if label in frames else ""
        print(f"| {label} | {rate:.1f}{extra} |")
    ratio = rows["collect, camera as images"] / rows["bare robosuite, camera"]
    print(f"\ncollector (images) / bare robosuite with camera = {ratio:.2f} (the bar: >= 0.80)")
    print(json.dumps({"task": args.task, "load_average": load, "rates": rows}, indent=None))


if __name__ == "__main__":
    main()
