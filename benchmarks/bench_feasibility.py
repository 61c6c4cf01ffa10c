"""Cost of the feasibility filters per plan (16 candidates x horizon 16) next to the denoising cost.

Candidates are plans in the ObstacleReach scene (half straight through the obstacle, half over
it, with noise), so the collision filter does its real work. The denoising cost is the default
`diffuser` config (one 84x84 camera, 8-d state, 4-d action, horizon 16, DDIM 10) drawing the
same 16 candidates in one batch, measured in the same run.

    python benchmarks/bench_feasibility.py [--repeats 30] [--threads 2]
"""

import argparse
import statistics
import time

import numpy as np
import torch
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.utils.constants import ACTION, OBS_STATE

from lerobot_diffuser.envs.robosuite_env import RobosuiteGymEnv
from lerobot_diffuser.feasibility.collision import Collision, MujocoScene
from lerobot_diffuser.feasibility.filters import (
    ActionBounds,
    CandidateBatch,
    RateLimits,
    Workspace,
)
from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig
from lerobot_diffuser.policies.diffuser.modeling_diffuser import DiffuserPolicy

N, H = 16, 16


def obstacle_reach_candidates(seed: int = 0):
    env = RobosuiteGymEnv(task="ObstacleReach", obs_type="state")
    observation, _ = env.reset(seed=seed)
    info = env.scene_info()
    start, target = observation["agent_pos"][:3].astype(np.float64), info["target_pos"]
    clear = float(info["obstacle_top"]) + 0.08
    through = np.linspace(start, target, H)
    up, across = [start[0], start[1], clear], [target[0], target[1], clear]
    over = np.concatenate([np.linspace(start, up, 6), np.linspace(up, across, 5), np.linspace(across, target, 5)])
    rng = np.random.default_rng(seed)
    states = np.zeros((1, N, H, 8))
    for n in range(N):
        states[0, n, :, :3] = (through if n % 2 == 0 else over) + rng.normal(0, 0.005, (H, 3))
    actions = np.clip(rng.normal(0, 0.3, (1, N, H, 4)), -1, 1)
    return env, CandidateBatch(actions, states, [(OBS_STATE, 8)])


def timed_ms(call, repeats: int) -> float:
    call()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(1e3 * (time.perf_counter() - start))
    return statistics.median(times)


def denoise_ms(repeats: int) -> float:
    config = DiffuserConfig(device="cpu", num_candidates=N)
    config.input_features = {
        OBS_STATE: PolicyFeature(type=FeatureType.STATE, shape=(8,)),
        "observation.images.agentview": PolicyFeature(type=FeatureType.VISUAL, shape=(3, 84, 84)),
    }
    config.output_features = {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(4,))}
    policy = DiffuserPolicy(config).eval()
    obs = {OBS_STATE: torch.randn(1, 2, 8), "observation.images.agentview": torch.rand(1, 2, 3, 84, 84)}
    samples = []
    with torch.inference_mode():
        for i in range(repeats + 2):
            policy.predict_action_chunk(obs)
            if i >= 2:
                samples.append(policy.last_plan.timings_ms["denoise"])
    return statistics.median(samples)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)

    env, candidates = obstacle_reach_candidates()
    filters = {
        "action_bounds": ActionBounds(-np.ones(4), np.ones(4)),
        "rate_limits": RateLimits(max_action_delta=0.5, max_state_velocity=0.05, max_state_acceleration=0.05),
        "workspace": Workspace([-0.4, -0.4, 0.8], [0.4, 0.4, 1.2]),
        "collision": Collision(MujocoScene.from_robosuite_env(env)),
    }
    costs = {name: timed_ms(lambda f=f: f.check(candidates), args.repeats) for name, f in filters.items()}
    costs["all together"] = timed_ms(lambda: [f.check(candidates) for f in filters.values()], args.repeats)
    rejected = int((~filters["collision"].check(candidates).feasible).sum())
    denoise = denoise_ms(max(5, args.repeats // 3))
    print(f"{N} candidates x horizon {H}; collision filter rejects {rejected}/{N} (the through-the-obstacle half)")
    for name, cost in costs.items():
        print(f"  {name:14s} {cost:7.2f} ms  ({100 * cost / denoise:5.1f}% of denoising)")
    print(f"  denoising      {denoise:7.2f} ms  (default diffuser, {N} candidates in one batch, DDIM 10)")
    env.close()


if __name__ == "__main__":
    main()
