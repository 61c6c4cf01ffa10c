"""`lerobot-diffuser-label-returns`: write a copy of a LeRobotDataset labelled with returns-to-go.

    lerobot-diffuser-label-returns --repo_id=local/obstacle_reach --root=IN \\
        --output_repo_id=local/obstacle_reach_rtg --output_root=OUT \\
        --reward.type=composite --reward.success_bonus=1.0 --reward.time_penalty=0.01 \\
        --reward.collision_penalty=0.5 --discount=0.99 [--overwrite=false] [--push_to_hub=false]

The output is a new dataset with every source column unchanged plus `next.labelled_reward` and
`observation.return_to_go` (see `lerobot_diffuser.returns`), their stats in `meta/stats.json` and
per-episode stats in `meta/episodes`, the undiscounted episode return as the episode column
`returns/episode_return`, `meta/returns.json` and a dataset card (`README.md`). The source is
only read. Every input is checked before anything is written; a failed write leaves no output.
"""

import logging
import os
import shlex
import shutil
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import draccus
import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
from lerobot.datasets import LeRobotDataset, modify_features
from lerobot.datasets.compute_stats import aggregate_stats, compute_episode_stats
from lerobot.datasets.io_utils import load_stats, write_stats
from lerobot.utils.constants import ACTION, HF_LEROBOT_HOME, SUCCESS
from lerobot.utils.io_utils import write_json
from lerobot.utils.utils import init_logging
from tqdm import tqdm

from lerobot_diffuser.cli import check_config_file, exit_on_user_error
from lerobot_diffuser.compat import dataset_layout
from lerobot_diffuser.data.check import check_dataset_files
from lerobot_diffuser.config_checks import check_finite
from lerobot_diffuser.data.provenance import collection_provenance
from lerobot_diffuser.returns import (
    ACTION_VALIDITY_FEATURE,
    EPISODE_NO_CONTACT_FEATURE,
    EPISODE_RETURN_FEATURE,
    EPISODE_SUCCESS_FEATURE,
    EPISODE_RETURN_KEY,
    LABELLED_REWARD_KEY,
    RETURN_TO_GO_KEY,
    RETURNS_METADATA_PATH,
)
from lerobot_diffuser.returns.card import card_kwargs, write_card
from lerobot_diffuser.returns.specs import (
    DEFAULT_COLLISION_KEY,
    EpisodeFrames,
    ReturnLabellingError,
    RewardSpec,
    SuccessSource,
    check_frame_columns,
    resolve_success_source,
)

SCALAR_FEATURE = {"dtype": "float32", "shape": (1,), "names": None}
NEW_FEATURES = {
    LABELLED_REWARD_KEY: SCALAR_FEATURE,
    RETURN_TO_GO_KEY: SCALAR_FEATURE,
    EPISODE_RETURN_FEATURE: SCALAR_FEATURE,
    EPISODE_SUCCESS_FEATURE: SCALAR_FEATURE,
    EPISODE_NO_CONTACT_FEATURE: SCALAR_FEATURE,
}
# What the labeller may also write: which frames' actions were recorded (--action_free_episodes).
WRITTEN_FEATURES = {**NEW_FEATURES, ACTION_VALIDITY_FEATURE: SCALAR_FEATURE}
_MAX_LISTED = 20


@dataclass
class LabelReturnsConfig:
    """What `lerobot-diffuser-label-returns` labels, how, and where the result goes."""

    # The source dataset, e.g. local/obstacle_reach (only read, never modified).
    repo_id: str
    # The reward specification: --reward.type=dataset|sparse_success|composite and its --reward.* fields.
    reward: RewardSpec
    # The source's local folder (the one holding meta/ and data/); None = $HF_LEROBOT_HOME/<repo_id>, fetched from the Hub if absent.
    root: str | None = None
    # The new dataset's id; None = <repo_id>_rtg.
    output_repo_id: str | None = None
    # The new dataset's folder (must not exist); None = $HF_LEROBOT_HOME/<output_repo_id>.
    output_root: str | None = None
    # gamma in R_t = sum_k gamma^(k-t) r_k, in (0, 1]; 1.0 gives the undiscounted return-to-go.
    discount: float = 0.99
    # Replace an existing output folder (only one that holds a LeRobotDataset or is empty).
    overwrite: bool = False
    # Upload the output with LeRobot's LeRobotDataset.push_to_hub (needs a Hub repo id and `huggingface-cli login`).
    push_to_hub: bool = False
    # With --push_to_hub=true, create the Hub repository as private.
    private: bool = False
    # License written to the dataset card (a Hub license identifier).
    license: str | None = "apache-2.0"
    # Episodes recorded without actions (their action column holds placeholders): the output marks their
    # frames 0.0 in observation.has_action (the others 1.0), which the planners' action losses skip, and
    # takes the action stats from the other episodes. None = every episode's actions were recorded.
    action_free_episodes: list[int] | None = None

    def __post_init__(self):
        _validate_scalars(self)  # its own sentence for the discount, then the generic check for the rest
        check_finite(self)


@dataclass
class LabelResult:
    output_repo_id: str
    output_root: Path
    metadata: dict
    seconds: float

    def summary(self) -> str:
        returns = np.array(list(self.metadata["episode_returns"].values()))
        source = self.metadata["source"]
        scale = self.metadata["normalisation"]
        return (
            f"labelled {source['total_frames']} frames / {source['total_episodes']} episodes in "
            f"{self.seconds:.1f}s with reward '{self.metadata['reward_spec']['type']}' "
            f"(discount {self.metadata['discount']}): episode return mean {returns.mean():.3f} "
            f"[{returns.min():.3f}, {returns.max():.3f}], return-to-go [{scale['raw_min']:.3f}, "
            f"{scale['raw_max']:.3f}] -> [0, 1]; wrote {self.output_repo_id} to {self.output_root}"
        )


def discounted_return_to_go(rewards: np.ndarray, discount: float) -> np.ndarray:
    """R_t = sum_{k=t}^{T-1} discount^(k-t) r_k for one episode, without a loop over frames.

    R_t = r_t + discount * R_{t+1} is a first-order IIR filter run backwards in time, so lfilter
    over the reversed rewards computes it exactly (no discount^-t blow-up on long episodes).
    """
    from scipy.signal import lfilter  # 0.15 s to import; not needed to parse the command line

    rewards = np.asarray(rewards, dtype=np.float64)
    if discount == 1.0:
        return np.cumsum(rewards[::-1])[::-1]
    return lfilter([1.0], [1.0, -discount], rewards[::-1])[::-1]


def label_returns(cfg: LabelReturnsConfig, progress: bool = True) -> LabelResult:
    """Validate everything, compute the labels in memory, then write the output dataset."""
    start_time = time.perf_counter()
    _validate_scalars(cfg)
    output_repo_id = cfg.output_repo_id or f"{cfg.repo_id}_rtg"
    output_root = Path(cfg.output_root) if cfg.output_root else HF_LEROBOT_HOME / output_repo_id
    source = _load_source(cfg)
    _check_output_path(Path(source.root), output_root, cfg.overwrite)
    success_source, table, successful, (outcome_success, collision_key) = _read_label_inputs(cfg, source)

    rewards, raw_rtg, episodes = _compute_labels(
        cfg.reward, cfg.discount, table, success_source, successful, progress
    )
    return_to_go, raw_min, raw_max = _normalise(raw_rtg)
    episode_returns = {ep: float(rewards[rows].sum()) for ep, rows in episodes}
    raw_episode_return = np.empty(len(rewards), dtype=np.float64)
    for ep, rows in episodes:
        raw_episode_return[rows] = episode_returns[ep]
    episode_return, episode_min, episode_max = _normalise(raw_episode_return, EPISODE_RETURN_FEATURE)
    metadata = {
        "return_key": RETURN_TO_GO_KEY,
        "reward_key": LABELLED_REWARD_KEY,
        "episode_return_key": EPISODE_RETURN_KEY,
        "reward_spec": cfg.reward.to_dict(),
        "success_source": success_source.describe() if success_source else None,
        "discount": float(cfg.discount),
        "normalisation": {
            "method": "min_max",
            "range": [0.0, 1.0],
            "raw_min": raw_min,
            "raw_max": raw_max,
            "formula": "return_to_go = (raw_return_to_go - raw_min) / (raw_max - raw_min), or 1.0 where "
            "raw_max == raw_min; 1.0 is the best return-to-go in the data",
        },
        "episode_returns": episode_returns,
        "episode_return_feature": EPISODE_RETURN_FEATURE,
        "episode_return_normalisation": {
            "method": "min_max",
            "range": [0.0, 1.0],
            "raw_min": episode_min,
            "raw_max": episode_max,
            "formula": "episode_return = (undiscounted episode return - raw_min) / (raw_max - raw_min), or 1.0 "
            "where raw_max == raw_min; the same at every frame of an episode; 1.0 is the best episode in the data",
        },
        # Where the frames came from, so that an evaluation can refuse the training seeds of a
        # planner trained on this copy (data/provenance.py): the source's folder and its collection record.
        "source": {
            "repo_id": cfg.repo_id,
            "root": str(Path(source.root).resolve()),
            "total_episodes": len(episodes),
            "total_frames": len(rewards),
            "collection": collection_provenance(source.root),
        },
    }
    new_columns = {
        LABELLED_REWARD_KEY: rewards.astype(np.float32),
        RETURN_TO_GO_KEY: return_to_go,
        EPISODE_RETURN_FEATURE: episode_return,
    }
    outcomes = _episode_outcomes(table, episodes, outcome_success, successful, collision_key)
    new_columns.update(outcomes)
    metadata["episode_outcome_features"] = {key: OUTCOME_MEANINGS[key] for key in outcomes}
    if cfg.action_free_episodes is not None:
        action_free = sorted(set(cfg.action_free_episodes))
        new_columns[ACTION_VALIDITY_FEATURE] = (~np.isin(table["episode_index"], action_free)).astype(np.float32)
        metadata["action_validity"] = {"feature": ACTION_VALIDITY_FEATURE, "action_free_episodes": action_free}

    _write_output(source, output_root, output_repo_id, new_columns, episodes, metadata, cfg, progress)
    if cfg.push_to_hub:
        LeRobotDataset(output_repo_id, root=output_root).push_to_hub(
            private=cfg.private, **card_kwargs(metadata, cfg.license, command_line(cfg))
        )
    return LabelResult(output_repo_id, output_root, metadata, time.perf_counter() - start_time)


def _read_label_inputs(cfg: LabelReturnsConfig, source: LeRobotDataset):
    """Check that the spec can work on this dataset and read the columns it needs (nothing else)."""
    spec, features = cfg.reward, source.meta.features
    for key in NEW_FEATURES:
        if key in features:
            raise ReturnLabellingError(
                f"the source dataset already has '{key}' (it was labelled before; see its "
                f"{RETURNS_METADATA_PATH}). Label the unlabelled original instead, or drop the labels "
                f"first: lerobot-edit-dataset --repo_id={cfg.repo_id} --root={source.root} --new_root=DIR "
                f"--operation.type=remove_feature --operation.feature_names='{list(NEW_FEATURES)}'"
            )
    frame_columns = {k for k, v in features.items() if v["dtype"] not in ("image", "video", "string")}
    check_frame_columns(spec, frame_columns, features)
    episodes_meta = source.meta.episodes
    episode_indices = {int(i) for i in episodes_meta["episode_index"]}
    _check_action_free_episodes(cfg, features, episode_indices)
    success_source = resolve_success_source(
        spec, frame_columns, set(episodes_meta.column_names), episode_indices
    )
    frame_keys = set(spec.frame_keys())
    # The episode-outcome label "success" reads the spec's success signal, or the dataset's own
    # per-frame flag (LeRobot's `next.success`) under a spec that has no use for success.
    outcome_success = success_source
    if outcome_success is None and SUCCESS in frame_columns:
        outcome_success = SuccessSource("frame", SUCCESS)
    for source_of_success in (success_source, outcome_success):
        if source_of_success is not None and source_of_success.kind == "frame":
            frame_keys.add(source_of_success.key)
    # The episode-outcome label "no contact" reads the spec's collision flag, or the dataset's own.
    collision_key = getattr(spec, "collision_key", DEFAULT_COLLISION_KEY)
    collision_key = collision_key if collision_key in frame_columns else None
    if collision_key is not None:
        frame_keys.add(collision_key)
    table = _read_frame_columns(Path(source.root), sorted(frame_keys))
    if len(table["episode_index"]) != source.meta.total_frames:
        raise ReturnLabellingError(
            f"{source.root}: meta/info.json says {source.meta.total_frames} frames but data/ holds "
            f"{len(table['episode_index'])}; the dataset is inconsistent. Repair or re-record it."
        )
    successful = _successful_episodes(spec, success_source, episodes_meta)
    return success_source, table, successful, (outcome_success, collision_key)


def _check_action_free_episodes(cfg: LabelReturnsConfig, features: dict, episode_indices: set[int]) -> None:
    if cfg.action_free_episodes is None:
        return
    flag = f"--action_free_episodes={list(cfg.action_free_episodes)}"
    if ACTION_VALIDITY_FEATURE in features:
        raise ReturnLabellingError(
            f"{flag}: the source dataset already has '{ACTION_VALIDITY_FEATURE}', which says which frames have "
            f"actions; leave {flag.split('=')[0]} out to keep it."
        )
    unknown = sorted(set(cfg.action_free_episodes) - episode_indices)
    if unknown:
        raise ReturnLabellingError(
            f"{flag}: the dataset has no episode {unknown} (its episodes are 0 to {max(episode_indices)}); "
            "pass indices of its own episodes."
        )
    if set(cfg.action_free_episodes) >= episode_indices:
        raise ReturnLabellingError(
            f"{flag} names every episode: the planners' actions (and the action stats) need at least one "
            "episode with recorded actions."
        )


def _validate_scalars(cfg: LabelReturnsConfig) -> None:
    if not (np.isfinite(cfg.discount) and 0.0 < cfg.discount <= 1.0):
        raise ReturnLabellingError(
            f"--discount={cfg.discount}: expected a discount in (0, 1] (0.99 is usual; 1.0 means "
            f"undiscounted returns)."
        )
    if not isinstance(cfg.reward, RewardSpec):
        raise ReturnLabellingError("--reward.type is required: one of dataset, sparse_success, composite.")
    cfg.reward.validate()


def _load_source(cfg: LabelReturnsConfig) -> LeRobotDataset:
    # Labelling never decodes a frame; naming the video backend spares LeRobot's torchcodec probe.
    if cfg.root is not None:
        if not (Path(cfg.root) / "meta" / "info.json").is_file():
            raise ReturnLabellingError(
                f"--root={cfg.root}: expected a LeRobotDataset folder holding meta/info.json. Pass the "
                f"folder that contains meta/ and data/, or leave --root out to use $HF_LEROBOT_HOME/{cfg.repo_id}."
            )
        check_dataset_files(cfg.root)
        return LeRobotDataset(cfg.repo_id, root=cfg.root, video_backend="pyav")
    try:  # from the cache or the Hub, which LeRobot completes file by file: not checked here
        return LeRobotDataset(cfg.repo_id, video_backend="pyav")
    except Exception as error:  # Hub / cache errors are long and vary; say what to do instead.
        raise ReturnLabellingError(
            f"--repo_id={cfg.repo_id}: could not load it from $HF_LEROBOT_HOME or the Hub ({error}). "
            f"For a local dataset pass --root=DIR."
        ) from error


def _check_output_path(source_root: Path, output_root: Path, overwrite: bool) -> None:
    source_root, resolved = source_root.resolve(), output_root.resolve()
    if resolved == source_root or source_root in resolved.parents or resolved in source_root.parents:
        raise ReturnLabellingError(
            f"--output_root={output_root} overlaps the source dataset at {source_root}; the source is "
            f"never modified. Choose a folder outside it."
        )
    if not output_root.exists():
        return
    if not overwrite:
        raise ReturnLabellingError(
            f"--output_root={output_root} already exists. Choose another folder, or pass --overwrite=true "
            f"to replace it."
        )
    is_dataset = (output_root / "meta" / "info.json").is_file()
    if not output_root.is_dir() or (any(output_root.iterdir()) and not is_dataset):
        raise ReturnLabellingError(
            f"--output_root={output_root} exists and is not a LeRobotDataset (no meta/info.json); "
            f"--overwrite only replaces datasets or empty folders. Choose another folder."
        )


def _read_frame_columns(root: Path, keys: list[str]) -> dict[str, np.ndarray]:
    """episode_index, frame_index and `keys` as float64 (bool -> 0/1, null -> NaN), in the row order
    of the sorted data files, which is the order in which `modify_features` consumes new columns."""
    table = dataset_layout.read_frame_columns(root, ["episode_index", "frame_index", *keys])
    columns = {
        "episode_index": table["episode_index"].to_numpy(),
        "frame_index": table["frame_index"].to_numpy(),
    }
    for key in keys:
        column = table[key]
        if pa.types.is_list(column.type) or pa.types.is_fixed_size_list(column.type):
            column = pc.list_flatten(column)  # shape (1,) stored as a one-element list
        columns[key] = pc.cast(column, pa.float64()).to_numpy(zero_copy_only=False)
    return columns


OUTCOME_MEANINGS = {
    EPISODE_SUCCESS_FEATURE: "1.0 at every frame of an episode that succeeded (the success signal above), else 0.0",
    EPISODE_NO_CONTACT_FEATURE: "1.0 at every frame of an episode none of whose frames has a collision flag, else 0.0",
}


def _episode_outcomes(table, episodes, success_source, successful, collision_key) -> dict[str, np.ndarray]:
    """Per-frame episode outcomes (success, no contact), each where its signal is known."""
    total = len(table["episode_index"])
    out = {}
    if success_source is not None:
        success = np.zeros(total, dtype=np.float32)
        for episode_index, rows in episodes:
            if success_source.kind == "frame":
                flags = table[success_source.key][rows]
                success[rows] = float(np.nansum(flags != 0) > 0)
            else:
                success[rows] = float(episode_index in successful)
        out[EPISODE_SUCCESS_FEATURE] = success
    if collision_key is not None:
        no_contact = np.zeros(total, dtype=np.float32)
        for _, rows in episodes:
            no_contact[rows] = float(not np.any(np.nan_to_num(table[collision_key][rows]) != 0))
        out[EPISODE_NO_CONTACT_FEATURE] = no_contact
    return out


def _successful_episodes(spec: RewardSpec, source: SuccessSource | None, episodes_meta) -> set[int]:
    if source is None or source.kind == "frame":
        return set()
    if source.kind == "successful_episodes":
        return set(spec.successful_episodes)
    flags = dict(zip(episodes_meta["episode_index"], episodes_meta[source.key], strict=True))
    missing = sorted(ep for ep, flag in flags.items() if flag is None or (isinstance(flag, float) and flag != flag))
    if missing:
        raise ReturnLabellingError(
            f"episode column '{source.key}' has no value for episodes {missing[:_MAX_LISTED]}; expected a "
            f"bool per episode. Fill it in, or pass --reward.successful_episodes='[...]' instead."
        )
    return {int(ep) for ep, flag in flags.items() if bool(flag)}


def _compute_labels(spec, discount, table, success_source, successful, progress):
    """Per-frame rewards and raw returns-to-go in data-file row order, plus each episode's rows.

    Loops over episodes, never over frames: each episode is a few numpy calls.
    """
    if len(table["episode_index"]) == 0:
        raise ReturnLabellingError("the source dataset has no frames; record some episodes first.")
    order = np.lexsort((table["frame_index"], table["episode_index"]))
    episode_of_row = table["episode_index"][order]
    starts = np.flatnonzero(np.r_[True, episode_of_row[1:] != episode_of_row[:-1]])
    ends = np.r_[starts[1:], len(order)]
    rewards = np.empty(len(order), dtype=np.float64)
    raw_rtg = np.empty(len(order), dtype=np.float64)
    episodes, bad_episodes = [], []
    for start, end in tqdm(
        zip(starts, ends, strict=True), total=len(starts), desc="Labelling episodes", disable=not progress
    ):
        rows = order[start:end]
        episode_index = int(episode_of_row[start])
        success = None
        if success_source is not None and success_source.kind == "frame":
            flag = table[success_source.key][rows]
            success = np.where(np.isnan(flag), np.nan, (flag != 0).astype(np.float64))
        elif success_source is not None:
            success = np.zeros(len(rows))
            success[-1] = float(episode_index in successful)
        frames = EpisodeFrames(episode_index, {k: table[k][rows] for k in spec.frame_keys()}, success)
        episode_rewards = np.asarray(spec.episode_rewards(frames), dtype=np.float64)
        if not np.all(np.isfinite(episode_rewards)):
            bad_episodes.append(episode_index)
        rewards[rows] = episode_rewards
        raw_rtg[rows] = discounted_return_to_go(episode_rewards, discount)
        episodes.append((episode_index, rows))
    if bad_episodes:
        listed = ", ".join(map(str, bad_episodes[:_MAX_LISTED])) + (" ..." * (len(bad_episodes) > _MAX_LISTED))
        columns_read = spec.frame_keys() + ([success_source.key] if success_source and success_source.key else [])
        raise ReturnLabellingError(
            f"{len(bad_episodes)} episode(s) get NaN or infinite rewards under reward spec '{spec.type}' "
            f"(columns read: {columns_read}): "
            f"episodes [{listed}]. Fix those values in the source, or drop the episodes with "
            f"lerobot-edit-dataset --operation.type=delete_episodes --operation.episode_indices='{bad_episodes}' "
            f"and label the result."
        )
    return rewards, raw_rtg, episodes


def _normalise(raw_rtg: np.ndarray, key: str = RETURN_TO_GO_KEY) -> tuple[np.ndarray, float, float]:
    raw_min, raw_max = float(raw_rtg.min()), float(raw_rtg.max())
    if raw_max == raw_min:
        logging.warning(
            f"every frame has the same raw value ({raw_min}) for {key}; it is 1.0 everywhere "
            f"and carries no information. Check the reward spec."
        )
        return np.ones_like(raw_rtg, dtype=np.float32), raw_min, raw_max
    normalised = (raw_rtg - raw_min) / (raw_max - raw_min)
    return np.clip(normalised.astype(np.float32), 0.0, 1.0), raw_min, raw_max


def _write_output(source, output_root, output_repo_id, new_columns, episodes, metadata, cfg, progress):
    """Write the dataset; on any failure remove what was written and put a replaced output back."""
    replaced = None
    if output_root.exists():  # --overwrite was checked: keep the old one aside until the new one is whole
        replaced = output_root.with_name(f".{output_root.name}.replaced-{os.getpid()}")
        output_root.rename(replaced)
    try:
        modify_features(
            source,
            add_features={key: (values, dict(WRITTEN_FEATURES[key])) for key, values in new_columns.items()},
            output_dir=output_root,
            repo_id=output_repo_id,
        )
        _write_new_stats(output_root, new_columns, episodes, metadata["episode_returns"], progress)
        if "action_validity" in metadata:
            _write_recorded_action_stats(output_root, source.meta.features[ACTION], metadata["action_validity"])
        write_json(metadata, output_root / RETURNS_METADATA_PATH)
        write_card(output_root, output_repo_id, metadata, cfg.license, command_line(cfg))
    except BaseException:
        shutil.rmtree(output_root, ignore_errors=True)
        if replaced is not None:
            replaced.rename(output_root)
        raise
    if replaced is not None:
        shutil.rmtree(replaced)


def _write_new_stats(root, new_columns, episodes, episode_returns, progress) -> None:
    """Stats of the new columns: per episode into meta/episodes (as LeRobot's save_episode does),
    aggregated into meta/stats.json (`modify_features` copies only the source's stats)."""
    per_episode = {}
    for episode_index, rows in tqdm(episodes, desc="Computing stats", disable=not progress):
        episode_data = {key: values[rows] for key, values in new_columns.items()}
        per_episode[episode_index] = compute_episode_stats(episode_data, WRITTEN_FEATURES)
    stats = load_stats(root) or {}
    stats.update(aggregate_stats(list(per_episode.values())))
    write_stats(stats, root)

    def add_columns(table) -> None:
        episode_index = table["episode_index"].astype(int)
        for key in new_columns:
            for stat in per_episode[episode_index.iloc[0]][key]:
                # short episodes get float32 stats, longer ones float64; one parquet column needs one dtype
                dtype = np.int64 if stat == "count" else np.float64
                table[f"stats/{key}/{stat}"] = [per_episode[ep][key][stat].astype(dtype) for ep in episode_index]
        table[EPISODE_RETURN_KEY] = [episode_returns[ep] for ep in episode_index]

    dataset_layout.rewrite_episode_files(root, add_columns)


def _write_recorded_action_stats(root: Path, action_feature: dict, validity: dict) -> None:
    """meta/stats.json's action stats from the episodes with recorded actions only (LeRobot's normaliser
    reads them; an action-free episode's placeholders must not widen them). The per-episode stats in
    meta/episodes stay each episode's own."""
    table = dataset_layout.read_frame_columns(root, ["episode_index", ACTION])
    episode_of_row = table["episode_index"].to_numpy()
    actions = np.asarray(table[ACTION].to_pylist(), dtype=np.float64)
    recorded = np.setdiff1d(np.unique(episode_of_row), validity["action_free_episodes"])
    per_episode = [compute_episode_stats({ACTION: actions[episode_of_row == ep]}, {ACTION: action_feature}) for ep in recorded]
    stats = load_stats(root)
    stats[ACTION] = aggregate_stats(per_episode)[ACTION]
    write_stats(stats, root)


def command_line(cfg: LabelReturnsConfig) -> str:
    """The command that reproduces this labelling (recorded in the dataset card)."""
    args = [f"--repo_id={cfg.repo_id}"]
    if cfg.output_repo_id:
        args.append(f"--output_repo_id={cfg.output_repo_id}")
    for name, value in cfg.reward.to_dict().items():
        if value is not None:
            args.append(f"--reward.{name}={value}".replace(" ", ""))
    args.append(f"--discount={cfg.discount}")
    if cfg.action_free_episodes is not None:
        args.append(f"--action_free_episodes={list(cfg.action_free_episodes)}".replace(" ", ""))
    return "lerobot-diffuser-label-returns " + " ".join(shlex.quote(arg) for arg in args)


@exit_on_user_error
def main() -> None:
    init_logging()
    check_config_file(sys.argv[1:])
    # draccus's own parser: its --help lists the fields of every reward spec.
    print(label_returns(draccus.parse(LabelReturnsConfig)).summary())


if __name__ == "__main__":
    main()
