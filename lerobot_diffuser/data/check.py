"""Is a LeRobotDataset folder whole? Checked before our commands read one, so that a damaged dataset
is reported in one sentence that names the file and what to do, not as a traceback from deep
inside HF `datasets` (a truncated parquet file surfaces there as a 170-line `DatasetGenerationError`).

Reads only metadata: meta/info.json, the parquet footers, and which data / video files the episodes
point to (LeRobot's file layout is read in `lerobot_diffuser.compat.dataset_layout`).
"""

import json
from pathlib import Path

from lerobot.datasets.io_utils import load_info
from lerobot.datasets.utils import DATA_DIR, DEFAULT_TASKS_PATH, EPISODES_DIR, INFO_PATH

from lerobot_diffuser.compat import dataset_layout
from lerobot_diffuser.errors import UserInputError

_INFO_KEYS = ("codebase_version", "fps", "features", "total_episodes", "total_frames", "data_path")
DOWNLOAD_AGAIN = "Download it again (remove the folder and leave --root out to fetch it from the Hub) or record it again."


class DatasetDamagedError(UserInputError, ValueError):
    """A dataset folder that LeRobot cannot read: a file is missing, truncated or inconsistent."""


def check_dataset_files(root: str | Path, fix: str = DOWNLOAD_AGAIN) -> dict:
    """Raise `DatasetDamagedError` unless `root` holds a readable LeRobot v3 dataset; return its info.json.

    fix: what the message tells the user to do about a damaged file.
    """
    root = Path(root)
    info = _read_info(root, fix)
    episode_files = dataset_layout.episode_files(root)
    if info["total_episodes"] > 0 and not episode_files:
        raise _damaged(fix, root, EPISODES_DIR, "is missing or empty")
    if info["total_episodes"] > 0 and not (root / DEFAULT_TASKS_PATH).is_file():
        raise _damaged(fix, root, DEFAULT_TASKS_PATH, "is missing")
    for path in [root / DEFAULT_TASKS_PATH, *episode_files]:
        if path.exists():
            _parquet_rows(root, path, fix)

    referenced = set()
    for path in episode_files:
        try:
            referenced |= dataset_layout.referenced_files(path, info)
        except Exception as error:  # a column the episodes table should have
            raise _damaged(fix, root, path, f"lacks the episode index columns ({_first_line(error)})") from None
    for relative in sorted(referenced):
        if not (root / relative).is_file():
            raise _damaged(fix, root, relative, "is missing (meta/episodes refers to it)")

    frames = sum(_parquet_rows(root, path, fix) for path in dataset_layout.data_files(root))
    if frames != info["total_frames"]:
        raise _damaged(fix, root, INFO_PATH, f"says {info['total_frames']} frames but {DATA_DIR}/ holds {frames}")
    return info


def _read_info(root: Path, fix: str) -> dict:
    path = root / INFO_PATH
    if not path.is_file():
        raise DatasetDamagedError(
            f"{root} is not a LeRobotDataset folder (no {INFO_PATH}). Pass the folder that holds meta/ and data/."
        )
    try:
        info = json.loads(path.read_text())
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise _damaged(fix, root, INFO_PATH, f"is not valid JSON ({_first_line(error)})") from None
    missing = [key for key in _INFO_KEYS if not isinstance(info, dict) or key not in info]
    if missing:
        raise _damaged(fix, root, INFO_PATH, f"lacks {', '.join(missing)}")
    version = str(info["codebase_version"])
    if not version.startswith("v3."):
        raise DatasetDamagedError(
            f"{path}: codebase_version {version}, but LeRobot 0.6 reads v3.0 datasets. Convert it first: "
            "python -m lerobot.scripts.convert_dataset_v21_to_v30 --help."
        )
    try:
        load_info(root)  # LeRobot's own reading of it: field types, feature specs
    except Exception as error:
        raise _damaged(fix, root, INFO_PATH, f"is not what LeRobot expects ({_first_line(error)})") from None
    return info


def _parquet_rows(root: Path, path: Path, fix: str) -> int:
    try:
        return dataset_layout.parquet_rows(path)
    except Exception as error:  # ArrowInvalid for a truncated file, OSError for an unreadable one
        raise _damaged(fix, root, path, f"is not a readable parquet file ({_first_line(error)})") from None


def _damaged(fix: str, root: Path, file: str | Path, problem: str) -> DatasetDamagedError:
    file = Path(file) if Path(file).is_relative_to(root) else root / file
    return DatasetDamagedError(f"{file} {problem}: the dataset at {root} is damaged. {fix}")


def _first_line(error: BaseException) -> str:
    """The first sentence of an error's message, e.g. "Parquet magic bytes not found in footer"."""
    text = str(error).strip()
    return text.splitlines()[0].split(". ")[0].rstrip(".") if text else type(error).__name__
