"""Planning latency as the closed loop pays it: trained state-only checkpoints, real ObstacleReach
observations, every feasibility filter on, the plan record filled in, under `torch.inference_mode()`
(as `lerobot-eval` and `lerobot-diffuser-eval` run a policy), next to LeRobot's Diffusion Policy.

Each row is a checkpoint with policy flags (as an evaluation row), run through the evaluation's
own `LeRobotAgent`: LeRobot's pre/post-processors, the env processors, a private copy of the live
MuJoCo scene for the collision filter, and `policy.select_action`, which plans. A call is timed
only when it plans (the policy is reset before it); rows are measured round-robin, so that load
from other processes hits every row alike. Observations are the first frames of `--seeds` episodes.

"All filters" = action bounds (the dataset's min / max), action rate limit, end-effector velocity
and acceleration limits, a workspace box and the MuJoCo collision check against the obstacle.

    python benchmarks/bench_candidates.py [--repeats 20] [--threads 2] [--json out.json]
        [--diffusion outputs/train/obstacle_reach_diffusion_4000] [--diffuser ...] [--decision_diffuser ...]
"""

import argparse
import json
import os
import platform
import statistics
import time

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("HF_HUB_OFFLINE", "1")

import torch  # noqa: E402

from lerobot_diffuser.envs.configs import RobosuiteEnvConfig  # noqa: E402
from lerobot_diffuser.evaluation.agents import LeRobotAgent, resolve_checkpoint  # noqa: E402

ALL_FILTERS = (
    "--feasibility.action_bounds=true --feasibility.max_action_delta=1.0 "
    "--feasibility.max_state_velocity=0.05 --feasibility.max_state_acceleration=0.05 "
    "--feasibility.workspace_low=[-0.35,-0.4,0.8] --feasibility.workspace_high=[0.25,0.4,1.2] "
    "--feasibility.collision=true"
)


def rows(args) -> dict[str, tuple[str, str]]:
    """Each planner at its defaults (the flags spell out what a checkpoint trained before them saved)."""
    return {
        "diffusion_policy": (args.diffusion, ""),
        "diffuser, 1 candidate, cold": (args.diffuser, "--num_candidates=1 --warm_start=false"),
        "diffuser, 16 ranked + all filters, cold": (args.diffuser, f"--num_candidates=16 --warm_start=false {ALL_FILTERS}"),
        "diffuser, 16 ranked + all filters, warm start (default)": (
            args.diffuser, f"--num_candidates=16 --warm_start=true {ALL_FILTERS}"),
        "diffuser, 16 ranked + all filters, warm start at 3 steps (--warm_start_timestep=29)": (
            args.diffuser, f"--num_candidates=16 --warm_start=true --warm_start_timestep=29 {ALL_FILTERS}"),
        "diffuser default, eager networks (--frozen_inference=false)": (
            args.diffuser, f"--num_candidates=16 --warm_start=true --frozen_inference=false {ALL_FILTERS}"),
        "decision_diffuser, 20 steps (former default)": (args.decision_diffuser, "--num_inference_steps=20"),
        "decision_diffuser, 5 steps (default)": (args.decision_diffuser, "--num_inference_steps=5"),
        "decision_diffuser default, eager networks (--frozen_inference=false)": (
            args.decision_diffuser, "--num_inference_steps=5 --frozen_inference=false"),
        "decision_diffuser, 5 steps, 16 + all filters": (
            args.decision_diffuser, f"--num_inference_steps=5 --num_candidates=16 {ALL_FILTERS}"),
        "decision_diffuser, 5 steps, 16 + all filters, warm start": (
            args.decision_diffuser, f"--num_inference_steps=5 --num_candidates=16 --warm_start=true {ALL_FILTERS}"),
    }


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--diffusion", default="outputs/train/obstacle_reach_diffusion_4000")
    parser.add_argument("--diffuser", default="outputs/train/obstacle_reach_diffuser_4000")
    parser.add_argument("--decision_diffuser", default="outputs/train/obstacle_reach_decision_diffuser_4000")
    parser.add_argument("--extra", nargs="*", default=[], help="more rows as NAME=PATH FLAGS...")
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--seeds", type=int, default=4)
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)

    import gymnasium as gym

    env_cfg = RobosuiteEnvConfig(task="ObstacleReach", obs_type="state")
    if env_cfg.gym_id not in gym.registry:
        import importlib

        importlib.import_module(env_cfg.package_name)
    env = gym.make(env_cfg.gym_id, disable_env_checker=env_cfg.disable_env_checker, **env_cfg.gym_kwargs)
    observations = [env.reset(seed=3000000 + i)[0] for i in range(args.seeds)]  # off every panel

    spec = rows(args)
    for extra in args.extra:
        name, _, source = extra.partition("=")
        path, _, flags = source.partition(" ")
        spec[name] = (path, flags)
    agents = {}
    for name, (path, flags) in spec.items():
        agents[name] = LeRobotAgent(name, resolve_checkpoint(name, path), env_cfg, "cpu", {}, flags.split())

    times = {name: [] for name in agents}
    breakdown = {name: [] for name in agents}
    for i in range(args.repeats + 2):
        observation = observations[i % len(observations)]
        for name, agent in agents.items():
            warm = getattr(agent.config, "warm_start_enabled", False)
            if not warm or agent.policy.last_plan is None:
                agent.reset(env, seed=i)
            else:  # a warm start continues the previous plan: the chunk ran, the queue is empty
                agent.policy._queues["action"].clear()
                agent.policy.last_plan.executed_steps = agent.n_action_steps
            start = time.perf_counter()
            agent.act(observation, env)
            elapsed = 1e3 * (time.perf_counter() - start)
            if i >= 2:
                times[name].append(elapsed)
                record = getattr(agent.policy, "last_plan", None)
                if record is not None and getattr(record, "timings_ms", None):
                    breakdown[name].append(record.timings_ms)
    env.close()

    baseline = statistics.median(times["diffusion_policy"])
    result = []
    for name, values in times.items():
        p50 = statistics.median(values)
        parts = {key: statistics.median(t[key] for t in breakdown[name]) for key in ("denoise", "filter")} if breakdown[name] else {}
        result.append({"row": name, "p50_ms": p50, "vs_diffusion_policy": p50 / baseline, **parts})
        detail = "  ".join(f"{k} {v:5.1f}" for k, v in parts.items())
        print(f"{name:50s} p50 {p50:7.1f} ms  x{p50 / baseline:4.2f}  {detail}", flush=True)
    machine = f"{platform.processor() or platform.machine()}, {args.threads} threads, torch {torch.__version__}"
    print(f"machine: {machine}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"machine": machine, "rows": result}, f, indent=2)


if __name__ == "__main__":
    main()
