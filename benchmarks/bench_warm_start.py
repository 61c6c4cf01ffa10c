"""One replan cold against one warm-started (`--policy.warm_start=true`), for both planners.

State-only (9-d state, 7-d action), every other field at its default: horizon 16, down_dims
(64, 128, 256); Diffuser 10 DDIM steps, Decision Diffuser 20 with CFG; a warm start re-noises to
t = 39 and runs the steps from there (4 and 8). Cold and warm calls alternate in one process, each
warm call continuing the cold plan before it, so that load from other processes hits both alike.

    python benchmarks/bench_warm_start.py [--repeats 20] [--threads 1]
"""

import argparse
import platform

import torch
from bench_planning import interleaved_latencies_ms
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.utils.constants import ACTION, OBS_STATE

from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import (
    DecisionDiffuserConfig,
)
from lerobot_diffuser.policies.decision_diffuser.modeling_decision_diffuser import (
    DecisionDiffuserPolicy,
)
from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig
from lerobot_diffuser.policies.diffuser.modeling_diffuser import DiffuserPolicy

STATE_DIM, ACTION_DIM = 9, 7
PLANNERS = {
    "diffuser": (DiffuserConfig, DiffuserPolicy),
    "decision_diffuser": (DecisionDiffuserConfig, DecisionDiffuserPolicy),
}


def make(name: str):
    config_class, policy_class = PLANNERS[name]
    config = config_class(device="cpu", warm_start=True)
    config.input_features = {
        OBS_STATE: PolicyFeature(type=FeatureType.STATE, shape=(STATE_DIM,)),
        "observation.return_to_go": PolicyFeature(type=FeatureType.STATE, shape=(1,)),
        "observation.episode_return": PolicyFeature(type=FeatureType.STATE, shape=(1,)),
    }
    config.output_features = {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(ACTION_DIM,))}
    return policy_class(config).eval()


def calls(policy) -> dict:
    observation = {OBS_STATE: torch.randn(1, policy.config.n_obs_steps, STATE_DIM)}

    def cold():
        policy.reset()  # no previous plan: from pure noise
        policy.predict_action_chunk(observation)
        assert not policy.last_plan.warm_started

    def warm():
        policy.last_plan.executed_steps = policy.config.n_action_steps  # as after select_action ran the chunk
        policy.predict_action_chunk(observation)
        assert policy.last_plan.warm_started

    return {"cold": cold, "warm": warm}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    for name in PLANNERS:
        policy = make(name)
        scheduler = policy.model.noise_scheduler
        scheduler.set_timesteps(policy.config.num_inference_steps)
        steps = len(scheduler.timesteps)
        warm_steps = int((scheduler.timesteps <= policy.config.warm_start_timestep).sum())
        result = interleaved_latencies_ms(calls(policy), args.repeats)
        (cold_p50, cold_p95), (warm_p50, warm_p95) = result["cold"], result["warm"]
        print(
            f"{name:18s} cold {steps:2d} steps p50 {cold_p50:6.1f} ms (p95 {cold_p95:6.1f})  "
            f"warm {warm_steps:2d} steps p50 {warm_p50:6.1f} ms (p95 {warm_p95:6.1f})  x{cold_p50 / warm_p50:.2f}",
            flush=True,
        )
    print(f"machine: {platform.processor() or platform.machine()}, {args.threads} threads, torch {torch.__version__}")


if __name__ == "__main__":
    main()
