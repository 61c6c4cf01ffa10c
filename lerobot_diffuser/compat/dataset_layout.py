"""The files of a LeRobot v3 dataset, as LeRobot lays them out: `data/chunk-*/file-*.parquet` (the
frames) and `meta/episodes/chunk-*/file-*.parquet` (a row per episode, with its per-episode stats).

LeRobot's API reads a dataset whole: `LeRobotDataset` and `io_utils.load_nested_dataset` copy every
data file into HF `datasets`' arrow cache, and `load_episodes` drops the stats columns. It has no call
that reads a few frame columns, reads a parquet footer without loading the file, or adds a column to
the episodes table of a finished dataset. The return labeller (a few scalar columns of every frame,
an episode column and per-episode stats in the episodes table) and the dataset check (footers only,
before LeRobot's loader meets a damaged file) need exactly those, so they go through here, and
`tests/test_compat.py` pins these functions to what LeRobot's own writer produces and its reader loads.
"""

from collections.abc import Callable
from pathlib import Path

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
from lerobot.datasets.utils import DATA_DIR, EPISODES_DIR


def data_files(root: str | Path) -> list[Path]:
    """The frame files in LeRobot's order (its `load_nested_dataset` sorts the same glob)."""
    return sorted((Path(root) / DATA_DIR).glob("*/*.parquet"))


def episode_files(root: str | Path) -> list[Path]:
    """The files of the episodes table, in episode order."""
    return sorted((Path(root) / EPISODES_DIR).glob("*/*.parquet"))


def parquet_rows(path: Path) -> int:
    """Rows of one parquet file from its footer (raises for a truncated or unreadable file)."""
    return pq.read_metadata(path).num_rows


def read_frame_columns(root: str | Path, columns: list[str]) -> pa.Table:
    """`columns` of every frame, in the row order of LeRobot's `hf_dataset`, without the other columns."""
    return pa.concat_tables([pq.read_table(path, columns=columns) for path in data_files(root)])


def rewrite_episode_files(root: str | Path, update: Callable[[pd.DataFrame], None]) -> None:
    """Call `update(table)` on each file of the episodes table (it adds or replaces columns in place)
    and write the file back where LeRobot's metadata loader reads it."""
    for path in episode_files(root):
        table = pd.read_parquet(path)
        update(table)
        table.to_parquet(path)


def referenced_files(episodes_file: Path, info: dict) -> set[str]:
    """The data and video files (relative to the dataset's root) that the episodes of one file of the
    episodes table point to, through its `data/*` and `videos/<key>/*` index columns and info.json's
    path templates. Raises (pyarrow's error) if the file lacks those columns."""
    video_keys = [key for key, feature in info["features"].items() if feature["dtype"] == "video"]
    columns = ["data/chunk_index", "data/file_index"]
    for key in video_keys:
        columns += [f"videos/{key}/chunk_index", f"videos/{key}/file_index"]
    table = pq.read_table(episodes_file, columns=columns).to_pydict()
    referenced = set()
    for chunk, file in zip(table["data/chunk_index"], table["data/file_index"], strict=True):
        referenced.add(info["data_path"].format(chunk_index=chunk, file_index=file))
    for key in video_keys:
        chunks, files = table[f"videos/{key}/chunk_index"], table[f"videos/{key}/file_index"]
        for chunk, file in zip(chunks, files, strict=True):
            referenced.add(info["video_path"].format(video_key=key, chunk_index=chunk, file_index=file))
    return referenced
