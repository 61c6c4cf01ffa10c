"""Does a camera planner's observation embedding hold the target? A linear probe over its encoder.

`experiments/2026-12-20-camera-target-reading/plan_target_error.py` measures where the plans end; this asks the step before: whether the
embedding the planner is conditioned on holds the target at all. It runs a checkpoint's own
observation encoder (its averaged weights, in eval mode: the centred crop, as at inference) over
the frames of a LeRobotDataset, and fits a ridge regression from the features to a label per axis
on three quarters of the episodes, then scores it (R^2) on the held-out quarter (episode index
divisible by 4). Each camera's features, all cameras, and `observation.state` alone (the baseline:
proprioception, which gives the target away only as far as the gripper's position does) are probed separately, on
the held-out frames of three sets: all, the first `--first` frames of each episode (the gripper at
its start, the target seen from afar), and the frames with the end effector (the state's first
three values) within `--near` of the target. With `--reference_steps N` the first checkpoint's
encoder architecture is also trained from scratch for N steps to regress the label from the cameras
alone, and probed the same way: what these images at this resolution can give that encoder when it
is asked for the label directly, against what the planner's own training drew from them.

    python experiments/2026-12-20-camera-target-reading/encoder_target_probe.py --policy outputs/train/A [--policy ...] \\
        --dataset outputs/data/CAMERA_DATA [--labels outputs/data/STATE_DATA] [--reference_steps 1500]

The camera data of a task need not hold the target: `--labels` names a dataset of the same
episodes that does (e.g. the state-based recording of the same seeds), checked frame by frame
against `--dataset`'s `observation.state`. R^2 is 1 when the features give the label exactly, 0
when they give no more than its mean. Writes nothing but `--json`.
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import torch

from lerobot_diffuser.cli import exit_on_user_error
from lerobot_diffuser.errors import UserInputError
from lerobot_diffuser.evaluation.agents import resolve_checkpoint

STATE = "observation.state"


def ridge_r2(features: np.ndarray, labels: np.ndarray, train: np.ndarray, scored: dict[str, np.ndarray],
             alpha: float) -> dict[str, list[float]]:
    """R^2 per label column of a ridge fit on the `train` rows, on each boolean row set of `scored`.

    Closed-form ridge on standardised features (a dozen lines; scikit-learn is not a dependency of
    this project). Constant features are dropped (zero variance after the crop, say)."""
    mean, std = features[train].mean(0), features[train].std(0)
    keep = std > 1e-8
    x = (features[:, keep] - mean[keep]) / std[keep]
    x = np.concatenate([x, np.ones((len(x), 1))], axis=1)
    penalty = alpha * np.eye(x.shape[1])
    penalty[-1, -1] = 0.0  # the intercept is not shrunk
    weights = np.linalg.solve(x[train].T @ x[train] + penalty, x[train].T @ labels[train])
    out = {}
    for name, rows in scored.items():
        if rows.sum() < 2:
            out[name] = [float("nan")] * labels.shape[1]
            continue
        error = labels[rows] - x[rows] @ weights
        total = ((labels[rows] - labels[rows].mean(0)) ** 2).sum(0)
        out[name] = [float(1.0 - e / t) if t > 0 else float("nan") for e, t in zip((error ** 2).sum(0), total, strict=True)]
    return out


def load_dataset(root: Path):
    from lerobot.datasets import LeRobotDataset

    if not (root / "meta" / "info.json").is_file():
        raise UserInputError(f"{root} is not a LeRobotDataset (no meta/info.json); pass the folder lerobot-diffuser-collect wrote.")
    return LeRobotDataset(f"local/{root.name}", root=root, video_backend="pyav")


def read_labels(dataset, key: str, names: list[str], root: Path) -> np.ndarray:
    feature = dataset.meta.features.get(key)
    if feature is None:
        raise UserInputError(f"--labels {root} has no {key!r} (features: {sorted(dataset.meta.features)}); pass a dataset "
                             "of the same episodes that holds it, e.g. the state-based recording of the same seeds.")
    available = list(feature.get("names") or [])
    missing = [n for n in names if n not in available]
    if missing:
        raise UserInputError(f"--label_names {missing} are not among {key}'s names {available}; pass some of those.")
    columns = dataset.hf_dataset.with_format("numpy")[key]
    return np.asarray(columns, dtype=float)[:, [available.index(n) for n in names]]


def check_same_frames(images, labels, images_root: Path, labels_root: Path) -> None:
    """The label dataset must be the same episodes: same frame count, episode indices and states."""
    a, b = images.hf_dataset.with_format("numpy"), labels.hf_dataset.with_format("numpy")
    if len(a) != len(b) or not np.array_equal(np.asarray(a["episode_index"]), np.asarray(b["episode_index"])):
        raise UserInputError(f"--labels {labels_root} ({len(b)} frames) is not a recording of the same episodes as "
                             f"--dataset {images_root} ({len(a)} frames); record both from the same seeds.")
    gap = np.abs(np.asarray(a[STATE], dtype=float) - np.asarray(b[STATE], dtype=float)).max()
    if gap > 1e-4:
        raise UserInputError(f"--labels {labels_root}'s {STATE} differs from --dataset {images_root}'s by up to {gap:.4g}: "
                             "not the same episodes; record both from the same seeds.")


def encode(checkpoint: Path, dataset, frames: np.ndarray, batch_size: int) -> dict[str, np.ndarray]:
    """Per camera and for the state: the features the checkpoint's planner is conditioned on."""
    from lerobot.configs.policies import PreTrainedConfig
    from lerobot.policies.factory import make_policy, make_pre_post_processors

    config = PreTrainedConfig.from_pretrained(checkpoint)
    config.pretrained_path, config.device = checkpoint, "cpu"
    cameras = list(getattr(config, "image_features", {}) or {})
    if not cameras:
        raise UserInputError(f"--policy {checkpoint} reads no camera; this probes a camera planner's encoder.")
    missing = [k for k in cameras if k not in dataset.meta.features]
    if missing:
        raise UserInputError(f"--dataset has no {missing}, which --policy {checkpoint} reads; pass the data it was trained on.")
    policy = make_policy(config, ds_meta=dataset.meta).eval()
    preprocessor, _ = make_pre_post_processors(policy_cfg=config, pretrained_path=str(checkpoint))
    encoder = policy.planning_model.encoder
    if encoder.n_obs_steps != 1:
        raise UserInputError(f"--policy {checkpoint} reads {encoder.n_obs_steps} frames of history; this probe reads one.")
    state_dim = sum(f.shape[0] for f in config.planned_state_features.values())
    widths = {key: encoder.rgb_encoders[group.replace(".", "_")].feature_dim
              for group, keys in encoder.encoder_cameras.items() for key in keys}
    loader = torch.utils.data.DataLoader(torch.utils.data.Subset(dataset, frames.tolist()), batch_size=batch_size)
    chunks = []
    with torch.inference_mode():
        for raw in loader:
            batch = preprocessor(raw)
            chunks.append(encoder({k: batch[k].unsqueeze(1) for k in [*encoder.state_keys, *cameras]}).numpy())
    embedding = np.concatenate(chunks)
    out, start = {}, state_dim
    for key in cameras:  # the encoder's output: states, then each camera in config order
        out[key.rsplit(".", 1)[-1]] = embedding[:, start:start + widths[key]]
        start += widths[key]
    out["cameras"] = embedding[:, state_dim:]
    out["state"] = embedding[:, :state_dim]
    return out


def normalised_frames(dataset, frames: np.ndarray, cameras: list[str], batch_size: int) -> dict[str, torch.Tensor]:
    """The cameras' frames normalised as LeRobot's MEAN_STD does, with this dataset's own statistics
    (the reference's cameras need not be among those the checkpoint's preprocessor has statistics for)."""
    loader = torch.utils.data.DataLoader(torch.utils.data.Subset(dataset, frames.tolist()), batch_size=batch_size)
    stats = {k: (torch.as_tensor(np.asarray(dataset.meta.stats[k]["mean"]), dtype=torch.float32),
                 torch.as_tensor(np.asarray(dataset.meta.stats[k]["std"]), dtype=torch.float32)) for k in cameras}
    batches = [{k: (raw[k] - stats[k][0]) / (stats[k][1] + 1e-8) for k in cameras} for raw in loader]
    return {k: torch.cat([b[k] for b in batches]) for k in cameras}


def trained_for_the_label(checkpoint: Path, dataset, frames: np.ndarray, labels: np.ndarray, train: np.ndarray,
                          steps: int, batch_size: int, cameras: list[str] | None = None) -> np.ndarray:
    """The reference: the checkpoint's encoder architecture (its config: crop, keypoints, norm; on
    `cameras`, default its own), from scratch, trained with a linear head to regress the label from
    the cameras alone (MSE on the standardised label, Adam 1e-3, the random crop of training) on the
    training episodes' frames; returns its camera features of every frame in eval mode. What these
    cameras at this resolution can give this encoder when it is asked for the label directly."""
    from lerobot.configs import FeatureType, PolicyFeature
    from lerobot.configs.policies import PreTrainedConfig

    from lerobot_diffuser.policies.common.encoder import ObservationEncoder

    config = PreTrainedConfig.from_pretrained(checkpoint)
    config.device = "cpu"
    if cameras:
        keys = [c if c.startswith("observation.") else f"observation.images.{c}" for c in cameras]
        missing = [k for k in keys if k not in dataset.meta.features]
        if missing:
            raise UserInputError(f"--reference_cameras: --dataset has no {missing}; its cameras are "
                                 f"{[k for k, f in dataset.meta.features.items() if f['dtype'] in ('image', 'video')]}.")
        shapes = {k: dataset.meta.features[k]["shape"] for k in keys}
        config.input_features = {**{k: f for k, f in config.input_features.items() if f.type is not FeatureType.VISUAL},
                                 **{k: PolicyFeature(FeatureType.VISUAL, (s[2], s[0], s[1])) for k, s in shapes.items()}}
    torch.manual_seed(0)
    encoder = ObservationEncoder(config)
    state_dim = sum(f.shape[0] for f in config.planned_state_features.values())
    cameras = list(config.image_features)
    data = normalised_frames(dataset, frames, cameras, batch_size)
    # The head reads the cameras' features only; the state slot of the encoder's input is a placeholder.
    data.update({k: torch.zeros(len(frames), config.planned_state_features[k].shape[0]) for k in encoder.state_keys})
    keys = [*encoder.state_keys, *cameras]
    head = torch.nn.Linear(encoder.output_dim - state_dim, labels.shape[1])
    target = torch.as_tensor((labels - labels[train].mean(0)) / labels[train].std(0), dtype=torch.float32)
    optimizer = torch.optim.Adam([*encoder.parameters(), *head.parameters()], lr=1e-3)
    generator = torch.Generator().manual_seed(0)
    train_rows = torch.as_tensor(np.flatnonzero(train))
    encoder.train()
    for _ in range(steps):
        rows = train_rows[torch.randint(len(train_rows), (batch_size,), generator=generator)]
        features = encoder({k: data[k][rows].unsqueeze(1) for k in keys})[:, state_dim:]
        loss = torch.nn.functional.mse_loss(head(features), target[rows])
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    encoder.eval()
    with torch.inference_mode():
        chunks = [encoder({k: data[k][i:i + batch_size].unsqueeze(1) for k in keys})[:, state_dim:]
                  for i in range(0, len(frames), batch_size)]
    print(f"trained the reference encoder on {cameras} for {steps} steps (last batch loss {loss.item():.3f} on the "
          "standardised label)", file=sys.stderr)
    return torch.cat(chunks).numpy()


def probe(checkpoints: list[Path], images_root: Path, labels_root: Path, label_key: str, names: list[str], every: int,
          first: int, near: float, alpha: float, batch_size: int, reference_steps: int = 0,
          reference_cameras: list[list[str]] | None = None) -> list[dict]:
    images = load_dataset(images_root)
    labels_data = images if labels_root == images_root else load_dataset(labels_root)
    if labels_data is not images:
        check_same_frames(images, labels_data, images_root, labels_root)
    labels = read_labels(labels_data, label_key, names, labels_root)
    table = images.hf_dataset.with_format("numpy")
    frames = np.arange(0, len(table), every)
    episode = np.asarray(table["episode_index"])[frames]
    held_out = episode % 4 == 0
    if held_out.all() or not held_out.any():
        raise UserInputError(f"--dataset {images_root} has {len(set(episode))} episode(s); the probe holds out every fourth, so it needs at least 2.")
    y = labels[frames]
    eef = np.asarray(table[STATE], dtype=float)[frames, :3]
    sets = {"all": held_out, "first": held_out & (np.asarray(table["frame_index"])[frames] < first)}
    if len(names) == 3:  # the target's position: the end effector's distance to it is defined
        sets["near"] = held_out & (np.linalg.norm(eef - y, axis=1) < near)
    rows = []
    for checkpoint in checkpoints:
        features = encode(checkpoint, images, frames, batch_size)
        for cameras in (reference_cameras or [None]) if reference_steps and checkpoint == checkpoints[0] else []:
            name = "+".join(cameras) if cameras else "cameras"
            features[f"{name}, trained for the label ({reference_steps} steps)"] = trained_for_the_label(
                checkpoint, images, frames, y, ~held_out, reference_steps, batch_size, cameras)
        for part, x in features.items():
            scores = ridge_r2(x, y, ~held_out, sets, alpha)
            rows.append({"policy": str(checkpoint), "features": part, "dim": x.shape[1],
                         "frames": {s: int(r.sum()) for s, r in sets.items()}, "r2": scores})
    return rows


def run_name(checkpoint: Path) -> str:
    """The lerobot-train output_dir's name for OUTPUT/checkpoints/STEP/pretrained_model, else the folder's."""
    if checkpoint.name == "pretrained_model" and checkpoint.parent.parent.name == "checkpoints":
        return checkpoint.parents[2].name
    return checkpoint.name


def print_table(rows: list[dict], names: list[str]) -> None:
    sets = list(rows[0]["r2"])
    print("| policy | features | dim | " + " | ".join(f"R^2 {'/'.join(names)}, {s} ({rows[0]['frames'][s]} frames)" for s in sets) + " |")
    print("|---|---|---|" + "---|" * len(sets))
    for row in rows:
        cells = [" / ".join(f"{v:.2f}" for v in row["r2"][s]) for s in sets]
        print(f"| {run_name(Path(row['policy']))} | {row['features']} | {row['dim']} | " + " | ".join(cells) + " |")


@exit_on_user_error  # a refusal: one `error:` line, exit status 2
def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--policy", action="append", required=True, help="camera checkpoint (pretrained_model folder or lerobot-train output_dir); repeat for several")
    parser.add_argument("--dataset", type=Path, required=True, help="LeRobotDataset with the cameras the checkpoints read")
    parser.add_argument("--labels", type=Path, default=None, help="dataset of the same episodes holding --label_key (default: --dataset)")
    parser.add_argument("--label_key", default="observation.environment_state", help="feature holding the label (default observation.environment_state)")
    parser.add_argument("--label_names", default="target_x,target_y,target_z", help="comma-separated names of the label's columns (default target_x,target_y,target_z)")
    parser.add_argument("--every", type=int, default=2, help="probe every N-th frame (default 2)")
    parser.add_argument("--first", type=int, default=5, help="frames from each episode's start in the 'first' set (default 5)")
    parser.add_argument("--near", type=float, default=0.08, help="end effector within this many metres of the target: the 'near' set (default 0.08)")
    parser.add_argument("--alpha", type=float, default=1.0, help="ridge penalty on standardised features (default 1.0)")
    parser.add_argument("--batch_size", type=int, default=64, help="frames per encoder batch (default 64)")
    parser.add_argument("--reference_steps", type=int, default=0, help="also train the first checkpoint's encoder architecture from scratch for the label, this many steps: what the cameras can give it (default 0: not)")
    parser.add_argument("--reference_cameras", action="append", default=None, help="comma-separated cameras of --dataset the reference reads instead of the checkpoint's; repeat for several references (default: the checkpoint's cameras)")
    parser.add_argument("--json", type=Path, default=None, help="also write the rows here (default: none)")
    args = parser.parse_args(argv)
    for name in ("every", "first", "batch_size"):
        if getattr(args, name) < 1:
            raise UserInputError(f"--{name} must be a positive integer, got {getattr(args, name)}.")
    if args.reference_steps < 0:
        raise UserInputError(f"--reference_steps must be 0 (none) or a positive number of steps, got {args.reference_steps}.")
    if args.near <= 0 or args.alpha < 0:
        raise UserInputError(f"--near must be positive and --alpha non-negative, got {args.near} and {args.alpha}.")
    names = [n for n in args.label_names.split(",") if n]
    checkpoints = [resolve_checkpoint("--policy", p) for p in args.policy]
    rows = probe(checkpoints, args.dataset, args.labels or args.dataset, args.label_key, names, args.every,
                 args.first, args.near, args.alpha, args.batch_size, args.reference_steps,
                 [[c for c in group.split(",") if c] for group in args.reference_cameras] if args.reference_cameras else None)
    print_table(rows, names)
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2) + "\n")
    print(f"probed {len(rows)} feature sets over {args.dataset} (held out: episodes divisible by 4)", file=sys.stderr)


if __name__ == "__main__":
    main()
