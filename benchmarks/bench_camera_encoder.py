"""Where a camera training step goes: LeRobot's Diffusion Policy image encoder (`DiffusionRgbEncoder`,
ResNet18 + spatial softmax, GroupNorm, from scratch) forward + backward + Adam step, per setting.

One training sample of the camera configs encodes `n_obs_steps x cameras` frames through the shared
backbone, so a batch of 32 with two cameras and two history frames is 128 images. This measures
that cost for the settings `bench_training.py` compares end to end: history frames, crop size, and
channels-last memory layout. Each row is the fastest of `--repeats` steps after one warm-up.

    python benchmarks/bench_camera_encoder.py [--batch_size 32] [--cameras 2] [--repeats 4] [--threads 2]
"""

import argparse
import json
import os
import platform
import time

import torch
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.policies.diffusion.configuration_diffusion import DiffusionConfig
from lerobot.policies.diffusion.modeling_diffusion import DiffusionRgbEncoder
from lerobot.utils.constants import ACTION, OBS_STATE

# (history frames, crop, channels_last): first the default camera setting of the README's earlier
# camera rows, then what the camera configs use now (1 frame, 76x76: robomimic's crop of 84x84).
SETTINGS = [(2, (84, 84), False), (2, (84, 84), True), (2, (76, 76), False),
            (1, (84, 84), False), (1, (76, 76), False), (1, (64, 64), False)]


def step_seconds(n_images: int, size: int, crop, channels_last: bool, repeats: int) -> float:
    config = DiffusionConfig(
        input_features={"observation.images.cam": PolicyFeature(FeatureType.VISUAL, (3, size, size)),
                        OBS_STATE: PolicyFeature(FeatureType.STATE, (8,))},
        output_features={ACTION: PolicyFeature(FeatureType.ACTION, (4,))},
        crop_shape=crop, pretrained_backbone_weights=None, use_group_norm=True, device="cpu",
    )
    encoder = DiffusionRgbEncoder(config).train()
    images = torch.randn(n_images, 3, size, size)
    if channels_last:
        encoder = encoder.to(memory_format=torch.channels_last)
        images = images.contiguous(memory_format=torch.channels_last)
    optimizer = torch.optim.Adam(encoder.parameters())
    times = []
    for _ in range(repeats + 1):
        start = time.perf_counter()
        encoder(images).sum().backward()
        optimizer.step()
        optimizer.zero_grad()
        times.append(time.perf_counter() - start)
    return min(times[1:])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--batch_size", type=int, default=32)
    parser.add_argument("--cameras", type=int, default=2)
    parser.add_argument("--size", type=int, default=84)
    parser.add_argument("--repeats", type=int, default=4)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    rows = []
    for frames, crop, channels_last in SETTINGS:
        n_images = args.batch_size * args.cameras * frames
        seconds = step_seconds(n_images, args.size, crop, channels_last, args.repeats)
        rows.append({"frames": frames, "crop": list(crop), "channels_last": channels_last,
                     "images": n_images, "step_s": round(seconds, 3)})
        print(f"{frames} frame(s) x {args.cameras} cameras, crop {crop[0]}x{crop[1]}"
              f"{', channels-last' if channels_last else ''}: {n_images} images, {seconds:.3f} s "
              f"(x{seconds / rows[0]['step_s']:.2f} of the first row)", flush=True)
    machine = f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, {args.threads} threads"
    print(f"machine: {machine}; batch {args.batch_size}, {args.size}x{args.size} cameras")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"machine": machine, "args": vars(args), "rows": rows}, f, indent=2)


if __name__ == "__main__":
    main()
