"""Return labelling: make the return a declared, reproducible property of a LeRobotDataset.

`lerobot-diffuser-label-returns` (`lerobot_diffuser.returns.label`) writes a new dataset whose
frames carry, under a reward specification (`lerobot_diffuser.returns.specs`):

- `next.labelled_reward`: the per-frame reward the specification defines (float32, shape (1,));
- `observation.return_to_go`: the discounted return-to-go to the end of the episode,
  R_t = sum_{k=t}^{T-1} discount^(k-t) r_k (the definition of both Diffuser and Decision
  Diffuser), min-max normalised over all frames of the dataset to [0, 1]: 1.0 is the best
  return-to-go in the data, 0.0 the worst (float32, shape (1,)). It lives under `observation.*`
  because LeRobot's processor pipeline drops other keys;
- `observation.episode_return`: the undiscounted return of the frame's whole episode, the same at
  every frame of it, min-max normalised over the dataset's episodes to [0, 1] (1.0 = the best
  episode). Unlike the return-to-go, which under a time penalty reaches its maximum only just
  before success, a good episode carries a high value at every step, so a target of 1.0 is a
  condition seen in training from any state of such an episode: Decision Diffuser's default
  condition (float32, shape (1,));
- `observation.episode_success` (where a success signal is known) and
  `observation.episode_no_contact` (where the dataset has a per-frame collision flag): 1.0 at
  every frame of an episode that succeeded / that never touched, else 0.0; separate conditions that
  Decision Diffuser can ask for together (`--policy.conditions`, composed guidance);

and `meta/returns.json`, read by `load_return_metadata`, which records the spec, the discount and
the raw scale, so that a `target_return` means the same at inference as in training.
"""

import json
from pathlib import Path

from lerobot_diffuser.returns.specs import (  # noqa: F401
    CompositeReward,
    DatasetReward,
    EpisodeFrames,
    MissingColumnError,
    ReturnLabellingError,
    RewardSpec,
    SparseSuccessReward,
)

RETURN_TO_GO_KEY = "observation.return_to_go"
EPISODE_RETURN_FEATURE = "observation.episode_return"
# Episode outcomes, 1.0 or 0.0 at every frame of an episode: it succeeded / no frame of it had a
# collision. Decision Diffuser can condition on them together (composed guidance, `conditions`).
EPISODE_SUCCESS_FEATURE = "observation.episode_success"
EPISODE_NO_CONTACT_FEATURE = "observation.episode_no_contact"
# Every frame label the labeller writes under observation.*: conditions, never observations.
RETURN_CONDITION_KEYS = (RETURN_TO_GO_KEY, EPISODE_RETURN_FEATURE, EPISODE_SUCCESS_FEATURE, EPISODE_NO_CONTACT_FEATURE)
LABELLED_REWARD_KEY = "next.labelled_reward"
# 1.0 at a frame whose action was recorded, 0.0 at a frame of an episode recorded without actions
# (`lerobot-diffuser-label-returns --action_free_episodes`): the planners' action losses skip the latter,
# their state planner learns from every frame. Under observation.* only because LeRobot's processor
# keeps those keys; never an observation (PlannerConfig.action_validity_key).
ACTION_VALIDITY_FEATURE = "observation.has_action"
# Column added to meta/episodes: the undiscounted return of the episode, in reward units.
EPISODE_RETURN_KEY = "returns/episode_return"
RETURNS_METADATA_PATH = "meta/returns.json"


def load_return_metadata(root: str | Path) -> dict | None:
    """The return labelling record of the dataset at `root`, or None if it was never labelled.

    Keys: return_key, reward_key, episode_return_key, reward_spec (dict with "type"),
    success_source, discount, normalisation {method, range, raw_min, raw_max}, episode_returns
    {episode_index (int): undiscounted return}, source {repo_id, total_episodes, total_frames},
    and (datasets labelled since the episode-return condition) episode_return_feature and
    episode_return_normalisation, the same record for that feature.
    A raw return-to-go maps to the stored value as (raw - raw_min) / (raw_max - raw_min).
    """
    path = Path(root) / RETURNS_METADATA_PATH
    if not path.is_file():
        return None
    metadata = json.loads(path.read_text())
    # JSON object keys are strings; episode indices are ints everywhere else in LeRobot.
    metadata["episode_returns"] = {int(k): v for k, v in metadata.get("episode_returns", {}).items()}
    return metadata


def condition_normalisation(metadata: dict, key: str) -> dict | None:
    """The normalisation record of the return feature `key` (return-to-go or episode return)."""
    if key == metadata.get("return_key"):
        return metadata["normalisation"]
    if key == metadata.get("episode_return_feature"):
        return metadata.get("episode_return_normalisation")
    return None


def normalise_return(raw_return_to_go: float, metadata: dict) -> float:
    """A raw return-to-go (reward units) in the dataset's normalised scale (1.0 = best in the data)."""
    scale = metadata["normalisation"]
    span = scale["raw_max"] - scale["raw_min"]
    return 1.0 if span == 0 else (raw_return_to_go - scale["raw_min"]) / span


def denormalise_return(return_to_go: float, metadata: dict) -> float:
    """A normalised return-to-go (e.g. a `target_return`) back in reward units."""
    scale = metadata["normalisation"]
    return scale["raw_min"] + return_to_go * (scale["raw_max"] - scale["raw_min"])
