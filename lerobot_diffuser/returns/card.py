"""The dataset card (Hub README.md with a YAML header) of a return-labelled dataset.

LeRobot's own card (`create_lerobot_dataset_card`, the one `LeRobotDataset.push_to_hub` writes)
with a description that records the reward spec, discount, normalisation scale and the return
distribution, so that the card alone says what `target_return` means for this dataset.
"""

import json
from pathlib import Path

import numpy as np
from lerobot.datasets.io_utils import load_info
from lerobot.datasets.utils import create_lerobot_dataset_card

CARD_TAGS = ["lerobot-diffuser", "return-to-go"]
_HISTOGRAM_BINS = 10
_BAR_WIDTH = 40


def card_kwargs(metadata: dict, license: str | None, command: str) -> dict:
    """Keyword arguments for `LeRobotDataset.push_to_hub` (and `create_lerobot_dataset_card`)."""
    return {"tags": CARD_TAGS, "license": license, "dataset_description": describe_returns(metadata, command)}


def write_card(root: Path, repo_id: str, metadata: dict, license: str | None, command: str) -> Path:
    card = create_lerobot_dataset_card(
        dataset_info=load_info(root), repo_id=repo_id, **card_kwargs(metadata, license, command)
    )
    path = Path(root) / "README.md"
    card.save(path)
    return path


def describe_returns(metadata: dict, command: str) -> str:
    scale = metadata["normalisation"]
    source = metadata["source"]
    returns = np.array(list(metadata["episode_returns"].values()), dtype=np.float64)
    quantiles = np.quantile(returns, [0.0, 0.1, 0.5, 0.9, 1.0])
    lines = [
        f"Return-labelled copy of `{source['repo_id']}` ({source['total_episodes']} episodes, "
        f"{source['total_frames']} frames), written by `lerobot-diffuser-label-returns`. "
        "All source columns are unchanged; these columns are added:",
        "",
        f"- `{metadata['reward_key']}`: the per-frame reward under the reward specification below.",
        f"- `{metadata['return_key']}`: the discounted return-to-go to the end of the episode, "
        "R_t = sum_{k>=t} discount^(k-t) r_k, min-max normalised over all frames to "
        f"[{scale['range'][0]:g}, {scale['range'][1]:g}]: 1.0 is the best return-to-go in the data, "
        "0.0 the worst.",
        *(
            [
                f"- `{metadata['episode_return_feature']}`: the undiscounted return of the frame's whole "
                "episode (the same at every frame of it), min-max normalised over episodes to [0, 1]: "
                "1.0 is the best episode (what Decision Diffuser's default `target_return` of 1.0 asks "
                f"for), with raw_min = {metadata['episode_return_normalisation']['raw_min']:.6g}, "
                f"raw_max = {metadata['episode_return_normalisation']['raw_max']:.6g} (reward units).",
            ]
            if metadata.get("episode_return_feature")
            else []
        ),
        *(f"- `{key}`: {meaning} (a condition for Decision Diffuser's `--policy.conditions`)."
          for key, meaning in (metadata.get("episode_outcome_features") or {}).items()),
        "",
        f"The undiscounted episode return is the episode column `{metadata['episode_return_key']}`; "
        "everything below is also in [meta/returns.json](meta/returns.json).",
        "",
        "### Reward specification",
        "",
        "```json",
        json.dumps(metadata["reward_spec"], indent=2),
        "```",
        "",
        f"- **Success from:** {metadata['success_source'] or 'not used'}",
        f"- **Source episodes' env seeds:** {_seed_summary(source.get('collection'))}",
        f"- **Discount:** {metadata['discount']}",
        f"- **Normalisation:** `{scale['formula']}` with raw_min = {scale['raw_min']:.6g}, "
        f"raw_max = {scale['raw_max']:.6g} (reward units)",
        f"- **Reproduce:** `{command}`",
        "",
        "### Return distribution (undiscounted episode returns, reward units)",
        "",
        "| min | q10 | median | q90 | max | mean | std |",
        "|---|---|---|---|---|---|---|",
        "| " + " | ".join(f"{v:.4g}" for v in [*quantiles, returns.mean(), returns.std()]) + " |",
        "",
        "```",
        *_histogram(returns),
        "```",
    ]
    return "\n".join(lines)


def _seed_summary(collection: dict | None) -> str:
    if not collection or not collection.get("episode_seeds"):
        return "unknown (the source has no lerobot-diffuser-collect record); evaluations cannot check held-out seeds"
    seeds = collection["episode_seeds"]
    return f"{len(seeds)} episodes, seeds {min(seeds)}-{max(seeds)} (evaluate on seeds outside them)"


def _histogram(values: np.ndarray) -> list[str]:
    if values.min() == values.max():
        return [f"all {len(values)} episodes: {values[0]:.4g}"]
    counts, edges = np.histogram(values, bins=_HISTOGRAM_BINS)
    peak = counts.max()
    return [
        f"[{low:9.4g}, {high:9.4g}) {'#' * int(round(_BAR_WIDTH * count / peak)):<{_BAR_WIDTH}} {count}"
        for low, high, count in zip(edges[:-1], edges[1:], counts, strict=True)
    ]
