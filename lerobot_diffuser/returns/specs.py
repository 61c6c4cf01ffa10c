"""Reward specifications: what "reward" means for a dataset, declared and reproducible.

A reward specification turns the columns of one episode into one reward per frame. It is a
draccus `ChoiceRegistry`, like LeRobot's `EnvConfig` or `lerobot-edit-dataset`'s operations, so
the command line picks it with `--reward.type=...` and sets its fields with `--reward.<field>=...`.

    dataset         the dataset's own `next.reward`, unchanged
    sparse_success  `success_bonus` on success frames
    composite       success bonus - time penalty per step - collision penalty per colliding frame
                    + `dataset_reward_weight` * `next.reward`

Success frames come from, in this order of precedence:
  1. `successful_episodes` (an explicit list of episode indices): the last frame of each;
  2. a per-frame flag column `success_key` (default `next.success`): every frame where it is set;
  3. an episode-level column `episode_success_key` (default `success`) in `meta/episodes`:
     the last frame of each episode where it is true.
Where none exists, resolving the spec fails with a message naming the missing column and a spec
that would work on this dataset. Every spec computes an episode's rewards with a few numpy
operations over the whole episode (no Python loop over frames).
"""

import abc
import dataclasses
from dataclasses import dataclass

import draccus
import numpy as np
from lerobot.utils.constants import REWARD, SUCCESS

from lerobot_diffuser.errors import UserInputError
from lerobot_diffuser.config_checks import check_finite

DEFAULT_COLLISION_KEY = "next.collision"
DEFAULT_EPISODE_SUCCESS_KEY = "success"


class ReturnLabellingError(UserInputError, ValueError):
    """A user input (dataset, flag or path) that return labelling cannot work with.

    The message names the input, what was expected and what to do instead.
    """


class MissingColumnError(ReturnLabellingError):
    """The reward specification needs a column that the dataset lacks."""


@dataclass
class EpisodeFrames:
    """The inputs of one episode that a reward specification reads.

    episode_index: the episode's index in the dataset.
    columns: per-frame source columns the spec asked for (`RewardSpec.frame_keys`), each a 1-D
        float64 array with one value per frame (booleans become 0.0 / 1.0, NaN is kept).
    success: per-frame success mask (float64, 1.0 on success frames, NaN where the source flag is
        NaN), already resolved from whichever success source applies; None when the spec does not
        use success.
    """

    episode_index: int
    columns: dict[str, np.ndarray]
    success: np.ndarray | None = None

    @property
    def length(self) -> int:
        if self.success is not None:
            return len(self.success)
        return len(next(iter(self.columns.values())))


@dataclass
class SuccessSource:
    """Where success comes from, once resolved against one dataset.

    kind: "successful_episodes" (explicit list), "frame" (per-frame flag column) or "episodes"
        (episode-level column in meta/episodes).
    key: the column name for "frame" / "episodes", None for "successful_episodes".
    """

    kind: str
    key: str | None = None

    def describe(self) -> str:
        if self.kind == "frame":
            return f"per-frame column '{self.key}' (every frame where it is set)"
        if self.kind == "episodes":
            return f"episode column '{self.key}' in meta/episodes (last frame of successful episodes)"
        return "--reward.successful_episodes (last frame of each listed episode)"


@dataclass
class RewardSpec(draccus.ChoiceRegistry, abc.ABC):
    """How each frame's reward is computed: `--reward.type` picks a specification, `--reward.*` sets
    its fields. Subclasses register with `RewardSpec.register_subclass`."""

    def __post_init__(self):
        check_finite(self, "--reward.")

    @property
    def type(self) -> str:
        return self.get_choice_name(self.__class__)

    @property
    def uses_success(self) -> bool:
        return False

    def validate(self) -> None:
        """Reject field values that make no sense, whatever the dataset."""

    @abc.abstractmethod
    def frame_keys(self) -> list[str]:
        """Per-frame source columns this spec reads (success is resolved separately)."""

    @abc.abstractmethod
    def episode_rewards(self, episode: EpisodeFrames) -> np.ndarray:
        """One float64 reward per frame of `episode`."""

    def missing_column_fix(self, key: str, frame_columns: set[str]) -> str:
        """What to run instead when column `key` (one of `frame_keys()`) is missing."""
        return suggest_spec(frame_columns)

    def to_dict(self) -> dict:
        """The spec as written to meta/returns.json and the dataset card: `type` plus every field."""
        return {"type": self.type, **dataclasses.asdict(self)}


def _flag(values: np.ndarray) -> np.ndarray:
    """0/1 indicator of a non-zero flag, NaN kept so that bad flags surface as NaN rewards."""
    indicator = (values != 0).astype(np.float64)
    indicator[np.isnan(values)] = np.nan
    return indicator


@RewardSpec.register_subclass("dataset")
@dataclass
class DatasetReward(RewardSpec):
    """The dataset's own reward column, unchanged."""

    # Per-frame reward column to copy.
    reward_key: str = REWARD

    def frame_keys(self) -> list[str]:
        return [self.reward_key]

    def episode_rewards(self, episode: EpisodeFrames) -> np.ndarray:
        return episode.columns[self.reward_key].astype(np.float64, copy=True)


@RewardSpec.register_subclass("sparse_success")
@dataclass
class SparseSuccessReward(RewardSpec):
    """A bonus on success frames, zero elsewhere. Success frames come from `successful_episodes`,
    else the per-frame column `success_key`, else the episode column `episode_success_key`."""

    # Reward on each success frame (reward units; any sign, usually > 0).
    success_bonus: float = 1.0
    # Per-frame success flag column (bool or 0/1): every frame where it is set is a success frame.
    success_key: str = SUCCESS
    # Episode-level success column in meta/episodes, used when success_key is absent: the last frame of each true episode.
    episode_success_key: str = DEFAULT_EPISODE_SUCCESS_KEY
    # Episode indices whose last frame is a success frame, e.g. '[0,3]'; takes precedence over both columns.
    successful_episodes: list[int] | None = None

    @property
    def uses_success(self) -> bool:
        return self.success_bonus != 0.0

    def validate(self) -> None:
        _require_finite(self, "success_bonus")

    def frame_keys(self) -> list[str]:
        return []

    def episode_rewards(self, episode: EpisodeFrames) -> np.ndarray:
        if not self.uses_success:
            return np.zeros(episode.length, dtype=np.float64)
        return self.success_bonus * episode.success


@RewardSpec.register_subclass("composite")
@dataclass
class CompositeReward(SparseSuccessReward):
    """r_t = success_bonus * success_t - time_penalty - collision_penalty * collision_t
    + dataset_reward_weight * dataset_reward_t.

    The reward of the ObstacleReach demo: a sparse success bonus, a time penalty (plans get more
    direct) and a collision penalty (plans avoid contact). Success fields as in `sparse_success`.
    """

    # Cost per frame (reward units, >= 0, subtracted on every frame).
    time_penalty: float = 0.01
    # Cost per colliding frame (reward units, >= 0); 0 drops the term and the need for a collision column.
    collision_penalty: float = 0.5
    # Per-frame collision flag column (bool or 0/1; non-zero means colliding).
    collision_key: str = DEFAULT_COLLISION_KEY
    # Weight of the dataset's own reward (0 drops the term).
    dataset_reward_weight: float = 0.0
    # The dataset's reward column.
    dataset_reward_key: str = REWARD

    def validate(self) -> None:
        super().validate()
        for name in ("time_penalty", "collision_penalty"):
            value = _require_finite(self, name)
            if value < 0:
                raise ReturnLabellingError(
                    f"--reward.{name}={value}: a penalty is a cost and must be >= 0 (it is subtracted). "
                    f"Pass --reward.{name}={-value} for a cost of {-value} per frame."
                )
        _require_finite(self, "dataset_reward_weight")

    def frame_keys(self) -> list[str]:
        keys = []
        if self.collision_penalty != 0.0:
            keys.append(self.collision_key)
        if self.dataset_reward_weight != 0.0:
            keys.append(self.dataset_reward_key)
        return keys

    def missing_column_fix(self, key: str, frame_columns: set[str]) -> str:
        if key == self.collision_key:
            return (
                "name your per-frame collision flag with --reward.collision_key=..., or drop the "
                "collision term with --reward.collision_penalty=0"
            )
        return "drop the dataset reward term with --reward.dataset_reward_weight=0"

    def episode_rewards(self, episode: EpisodeFrames) -> np.ndarray:
        rewards = super().episode_rewards(episode) - self.time_penalty
        if self.collision_penalty != 0.0:
            rewards -= self.collision_penalty * _flag(episode.columns[self.collision_key])
        if self.dataset_reward_weight != 0.0:
            rewards += self.dataset_reward_weight * episode.columns[self.dataset_reward_key]
        return rewards


def _require_finite(spec: RewardSpec, name: str) -> float:
    value = getattr(spec, name)
    if not np.isfinite(value):
        raise ReturnLabellingError(f"--reward.{name}={value}: expected a finite number.")
    return float(value)


def resolve_success_source(
    spec: RewardSpec,
    frame_columns: set[str],
    episode_columns: set[str],
    episode_indices: set[int],
) -> SuccessSource | None:
    """Decide where `spec` reads success from on one dataset; None when it does not use success.

    Raises `MissingColumnError` (naming the columns it looked for and a spec that would work) when
    there is no source, and `ReturnLabellingError` for unknown `successful_episodes`.
    """
    if not spec.uses_success:
        return None
    if spec.successful_episodes is not None:
        unknown = sorted(set(spec.successful_episodes) - episode_indices)
        if unknown:
            raise ReturnLabellingError(
                f"--reward.successful_episodes lists episodes {unknown} that the dataset does not have "
                f"(it has episodes {min(episode_indices)}..{max(episode_indices)}). Fix the list."
            )
        return SuccessSource("successful_episodes")
    if spec.success_key in frame_columns:
        return SuccessSource("frame", spec.success_key)
    if spec.episode_success_key in episode_columns:
        return SuccessSource("episodes", spec.episode_success_key)
    raise MissingColumnError(
        f"reward spec '{spec.type}' needs success, but the dataset has no per-frame column "
        f"'{spec.success_key}' and no episode column '{spec.episode_success_key}' in meta/episodes. "
        f"Name the right column with --reward.success_key=... or --reward.episode_success_key=..., "
        f"mark successful episodes with --reward.successful_episodes='[0, 3, ...]', or "
        f"{suggest_spec(frame_columns, exclude_success=True)}. "
        f"Per-frame columns: {sorted(frame_columns)}."
    )


def check_frame_columns(spec: RewardSpec, frame_columns: set[str], features: dict) -> None:
    """Every column `spec` reads exists and holds one number per frame."""
    for key in spec.frame_keys():
        if key not in frame_columns:
            raise MissingColumnError(
                f"reward spec '{spec.type}' needs the per-frame column '{key}', which the dataset lacks. "
                f"Fix: {spec.missing_column_fix(key, frame_columns)}. "
                f"Per-frame columns: {sorted(frame_columns)}."
            )
        shape = tuple(features[key]["shape"])
        if features[key]["dtype"] in ("image", "video", "string") or int(np.prod(shape)) != 1:
            raise ReturnLabellingError(
                f"column '{key}' has dtype {features[key]['dtype']} and shape {shape}; reward spec "
                f"'{spec.type}' expects one number (or bool) per frame, shape (1,). Point the spec at a "
                f"scalar column."
            )


def suggest_spec(frame_columns: set[str], exclude_success: bool = False) -> str:
    """A reward spec that would work with these columns, as command-line flags."""
    if REWARD in frame_columns:
        return f"use --reward.type=dataset (the dataset has '{REWARD}')"
    if SUCCESS in frame_columns and not exclude_success:
        return f"use --reward.type=sparse_success (the dataset has '{SUCCESS}')"
    collision = "" if DEFAULT_COLLISION_KEY in frame_columns else " --reward.collision_penalty=0"
    return f"use a time-penalty-only reward: --reward.type=composite --reward.success_bonus=0{collision}"
