"""How much of Meta-World's camera-noise row reaches the policies: the std (uint8 levels) of Gaussian noise added to
a demonstration frame at 480x480, before and after the policies' resize to 96x96 (LeRobot's Diffusion Policy
encoder, which both planners reuse, resizes with torchvision's Resize; it is imported here, not re-written).

    python experiments/2026-12-24-metaworld-noise-row/noise_after_resize.py \\
        --root=outputs/metaworld/reach-v3/data/demonstrations --pixel_noise=8
"""

import argparse

import torch
import torchvision


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--root", required=True, help="a dataset lerobot-diffuser-collect-metaworld wrote")
    parser.add_argument("--pixel_noise", type=float, default=8.0, help="noise std in uint8 levels (default 8, the row's)")
    parser.add_argument("--size", type=int, default=96, help="the policies' --policy.resize_shape side (default 96)")
    args = parser.parse_args()
    from lerobot.datasets import LeRobotDataset

    frame = LeRobotDataset("local/metaworld", root=args.root)[0]["observation.image"][None]  # (1, C, H, W) in [0, 1]
    noise = torch.randn(frame.shape, generator=torch.Generator().manual_seed(0)) * args.pixel_noise / 255
    noisy = (frame + noise).clamp(0, 1)
    resize = torchvision.transforms.Resize([args.size, args.size])
    before = ((noisy - frame) * 255).std().item()
    after = ((resize(noisy) - resize(frame)) * 255).std().item()
    print(f"noise std at {frame.shape[-1]}x{frame.shape[-2]}: {before:.2f} levels; after the resize to "
          f"{args.size}x{args.size}: {after:.2f} levels")


if __name__ == "__main__":
    main()
