"""Planning latency and training throughput of both planners next to LeRobot's Diffusion Policy.

Same run, same process, same thread count, so the ratios hold on a shared noisy machine.
Setting (issue 2): one 84x84 camera, 9-d state, 7-d action, horizon 16, n_obs_steps 2, each at its
default sampler (DDIM 10 steps; Decision Diffuser 5 with eta = 1 and two U-Net rows a step for
guidance), no pretrained backbone, cold plans (a single call has no previous plan); compared at
matched `down_dims`.

    python benchmarks/bench_planning.py [--repeats 30] [--threads 2] [--json out.json]
"""

import argparse
import json
import platform
import statistics
import time

import torch
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.policies.diffusion.configuration_diffusion import DiffusionConfig
from lerobot.policies.diffusion.modeling_diffusion import DiffusionPolicy
from lerobot.utils.constants import ACTION, OBS_STATE

from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import (
    DecisionDiffuserConfig,
)
from lerobot_diffuser.policies.decision_diffuser.modeling_decision_diffuser import (
    DecisionDiffuserPolicy,
)
from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig
from lerobot_diffuser.policies.diffuser.modeling_diffuser import DiffuserPolicy

CAMERA = "observation.images.front"
RETURN_KEY = "observation.return_to_go"
EPISODE_RETURN_KEY = "observation.episode_return"  # what decision_diffuser conditions on by default
STATE_DIM, ACTION_DIM, HORIZON, N_OBS = 9, 7, 16, 2


def features(with_return: bool):
    inputs = {
        OBS_STATE: PolicyFeature(type=FeatureType.STATE, shape=(STATE_DIM,)),
        CAMERA: PolicyFeature(type=FeatureType.VISUAL, shape=(3, 84, 84)),
    }
    if with_return:
        inputs[RETURN_KEY] = PolicyFeature(type=FeatureType.STATE, shape=(1,))
        inputs[EPISODE_RETURN_KEY] = PolicyFeature(type=FeatureType.STATE, shape=(1,))
    return inputs, {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(ACTION_DIM,))}


def make(kind: str, down_dims, **overrides):
    common = dict(device="cpu", horizon=HORIZON, n_obs_steps=N_OBS, n_action_steps=8, down_dims=tuple(down_dims))
    if kind == "diffusion":
        config = DiffusionConfig(
            **common, pretrained_backbone_weights=None, noise_scheduler_type="DDIM", num_inference_steps=10, crop_shape=None
        )
        inputs, outputs = features(False)
        policy_class = DiffusionPolicy
    elif kind == "diffuser":
        config = DiffuserConfig(**common, **overrides)
        inputs, outputs = features(overrides.get("train_value", False))
        policy_class = DiffuserPolicy
    else:
        config = DecisionDiffuserConfig(**common, **overrides)
        inputs, outputs = features(True)
        policy_class = DecisionDiffuserPolicy
    config.input_features, config.output_features = inputs, outputs
    return policy_class(config).eval()


def observation(batch_size: int):
    return {
        OBS_STATE: torch.randn(batch_size, N_OBS, STATE_DIM),
        CAMERA: torch.rand(batch_size, N_OBS, 3, 84, 84),
    }


def planner_call(policy, batch_size: int = 1):
    obs = observation(batch_size)
    if isinstance(policy, DiffusionPolicy):
        batch = {OBS_STATE: obs[OBS_STATE], "observation.images": obs[CAMERA].unsqueeze(2)}
        return lambda: policy.diffusion.generate_actions(batch)
    return lambda: policy.predict_action_chunk(obs)


def interleaved_latencies_ms(calls: dict, repeats: int) -> dict[str, tuple[float, float]]:
    """p50 / p95 per call, measured round-robin so that load from other processes hits all alike."""
    times = {name: [] for name in calls}
    with torch.inference_mode():
        for i in range(repeats + 3):
            for name, call in calls.items():
                start = time.perf_counter()
                call()
                if i >= 3:  # warm-up
                    times[name].append(1e3 * (time.perf_counter() - start))
    result = {}
    for name, values in times.items():
        values.sort()
        result[name] = (statistics.median(values), values[min(len(values) - 1, int(0.95 * len(values)))])
    return result


def training_samples_per_s(policy, batch_size: int = 32, steps: int = 5) -> float:
    policy.train()
    steps_t = HORIZON + N_OBS - 1
    batch = {  # what lerobot-train loads for a planner: the camera's history, the labels' current frame
        OBS_STATE: torch.randn(batch_size, steps_t, STATE_DIM),
        CAMERA: torch.rand(batch_size, N_OBS, 3, 84, 84),
        ACTION: torch.randn(batch_size, HORIZON, ACTION_DIM),
        "action_is_pad": torch.zeros(batch_size, HORIZON, dtype=torch.bool),
        RETURN_KEY: torch.rand(batch_size),
        EPISODE_RETURN_KEY: torch.rand(batch_size),
    }
    if isinstance(policy, DiffusionPolicy):  # Diffusion Policy loads n_obs_steps frames, not the whole window
        batch = {
            OBS_STATE: batch[OBS_STATE][:, :N_OBS],
            CAMERA: batch[CAMERA][:, :N_OBS],
            ACTION: batch[ACTION],
            "action_is_pad": batch["action_is_pad"],
        }
    optimizer = torch.optim.Adam(policy.get_optim_params(), lr=1e-4)
    elapsed = 0.0
    for i in range(steps + 1):
        start = time.perf_counter()
        loss, _ = policy.forward(batch)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        if i > 0:
            elapsed += time.perf_counter() - start
    policy.eval()
    return batch_size * steps / elapsed


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)

    rows = []
    variants = [
        ("diffusion_policy", "diffusion", {}),
        ("diffuser", "diffuser", {}),
        ("diffuser+value_guidance", "diffuser", {"train_value": True, "guide_scale": 0.1, "num_candidates": 1}),
        ("decision_diffuser (CFG w=1.2, 5 steps)", "decision_diffuser", {}),
    ]
    for down_dims in [(64, 128, 256), (128, 256, 512)]:
        policies = {label: make(kind, down_dims, **overrides) for label, kind, overrides in variants}
        one = interleaved_latencies_ms({label: planner_call(p) for label, p in policies.items()}, args.repeats)
        sixteen_calls = {}
        for label, policy in policies.items():
            if isinstance(policy, DiffusionPolicy):  # 16 samples = batch of 16 observations
                sixteen_calls[label] = planner_call(policy, batch_size=16)
            else:  # 16 candidates for one observation, drawn in one batch
                policy.config.num_candidates = 16
                sixteen_calls[label] = planner_call(policy)
        sixteen = interleaved_latencies_ms(sixteen_calls, max(5, args.repeats // 3))
        for label, policy in policies.items():
            policy.config.num_candidates = 1
        baseline_p50 = one["diffusion_policy"][0]
        for label, policy in policies.items():
            p50, p95 = one[label]
            row = {
                "policy": label,
                "down_dims": list(down_dims),
                "p50_ms": p50,
                "p95_ms": p95,
                "ratio_vs_dp": p50 / baseline_p50,
                "p50_16_candidates_ms": sixteen[label][0],
                "candidates_16_vs_1": sixteen[label][0] / p50,
                "train_samples_per_s": training_samples_per_s(policy),
            }
            rows.append(row)
            print(
                f"{label:32s} down_dims={str(down_dims):16s} p50 {p50:6.1f} ms  p95 {p95:6.1f} ms  "
                f"x{row['ratio_vs_dp']:.2f} vs DP  16 cand {row['p50_16_candidates_ms']:6.1f} ms "
                f"(x{row['candidates_16_vs_1']:.2f})  train {row['train_samples_per_s']:6.1f} samples/s",
                flush=True,
            )
    machine = f"{platform.processor() or platform.machine()}, {args.threads} threads, torch {torch.__version__}"
    print(f"machine: {machine}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"machine": machine, "rows": rows}, f, indent=2)


if __name__ == "__main__":
    main()
