"""What the sampler settings do to a trained planner's plans, offline: smoothness and cost per plan.

For a checkpoint and its training dataset, plans from the same fixed set of dataset windows under
each sampler setting (e.g. DDIM 2 / 4 / 10 / 20 steps, eta 0 or 1, DDPM 100) and reports, in the
dataset's units over the planned end-effector path (`--position_dims` of `observation.state`):

- step: mean |s_{k+1} - s_k| along the plan, and the demonstrations' own over the same windows;
- roughness: mean |s_{k+1} - 2 s_k + s_{k-1}|; the demonstrations' is the scale to read it against
  (a plan whose roughness exceeds its step cannot be followed by inverse dynamics step by step);
- plan_ms: median time of one plan (one candidate), this process, one thread.

It reads no closed-loop outcome; `lerobot-diffuser-eval` gives those
(experiments/2026-12-15-state-planners-at-1000-steps/obstacle_reach_validation_steps.yaml).

    python benchmarks/bench_sampler_fidelity.py --checkpoint outputs/train/obstacle_reach_decision_diffuser \
        --settings num_inference_steps=20 num_inference_steps=10,ddim_eta=0 ... [--windows 64]
"""

import argparse
import platform
import statistics
import time

import torch
from lerobot.datasets import LeRobotDataset, LeRobotDatasetMetadata
from lerobot.policies.factory import make_policy, make_pre_post_processors

from lerobot_diffuser.evaluation.agents import load_row_config, resolve_checkpoint, training_dataset_root
from lerobot_diffuser.compat.training_windows import resolve_delta_timestamps


def path_stats(positions: torch.Tensor) -> tuple[float, float]:
    """(mean step, mean second difference) norms of (B, H, 3) paths."""
    step = positions.diff(dim=1).norm(dim=-1).mean()
    rough = positions.diff(n=2, dim=1).norm(dim=-1).mean()
    return float(step), float(rough)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--checkpoint", required=True)
    parser.add_argument("--settings", nargs="+", required=True, help="policy fields per setting, e.g. num_inference_steps=4,ddim_eta=0")
    parser.add_argument("--windows", type=int, default=64)
    parser.add_argument("--position_dims", default="0,1,2")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    torch.set_num_threads(1)
    dims = [int(d) for d in args.position_dims.split(",")]
    path = resolve_checkpoint("checkpoint", args.checkpoint)
    root = training_dataset_root(path)
    meta = LeRobotDatasetMetadata(f"local/{root.name}", root=root)

    base = load_row_config("checkpoint", path, [])
    dataset = LeRobotDataset(f"local/{root.name}", root=root, delta_timestamps=resolve_delta_timestamps(base, meta))
    generator = torch.Generator().manual_seed(args.seed)
    indices = torch.randint(0, len(dataset), (args.windows,), generator=generator).tolist()
    raw = torch.utils.data.default_collate([dataset[i] for i in indices])
    preprocessor, _ = make_pre_post_processors(policy_cfg=base, pretrained_path=str(path))
    batch = preprocessor(raw)
    n_obs, horizon = base.n_obs_steps, base.horizon
    demo = raw["observation.state"][:, n_obs - 1 : n_obs - 1 + horizon, dims]
    demo_step, demo_rough = path_stats(demo)
    print(f"{'demonstrations':44s} step {1e3 * demo_step:6.2f} mm  roughness {1e3 * demo_rough:6.2f} mm")

    for setting in args.settings:
        config = load_row_config("checkpoint", path, [f"--{field}" for field in setting.split(",") if field])
        config.pretrained_path = path
        config.num_candidates = 1
        policy = make_policy(cfg=config, ds_meta=meta).eval()
        history = {key: batch[key] for key in batch if key.startswith("observation.")}
        times, plans = [], []
        with torch.inference_mode():
            torch.manual_seed(args.seed)
            for i in range(args.windows):
                one = {key: value[i : i + 1] for key, value in history.items()}
                policy.reset()
                start = time.perf_counter()
                record = policy.plan(one)
                times.append(1e3 * (time.perf_counter() - start))
                plans.append(torch.as_tensor(record.candidate_states[:, 0]))
        planned = torch.cat(plans)  # (windows, H, state_dim) in the dataset's units
        step, rough = path_stats(planned[..., dims])
        print(
            f"{setting:44s} step {1e3 * step:6.2f} mm  roughness {1e3 * rough:6.2f} mm  "
            f"plan p50 {statistics.median(times):6.1f} ms",
            flush=True,
        )
    print(f"machine: {platform.processor() or platform.machine()}, 1 thread, torch {torch.__version__}; {args.windows} windows of {root}")


if __name__ == "__main__":
    main()
