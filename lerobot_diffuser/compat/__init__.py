"""The one seam between this package and LeRobot's (and draccus's) internals.

Everything that uses a private name of LeRobot or draccus, or changes how one of their functions
behaves, lives in this folder, and is scoped to our policies, configs and commands (or opt-in):

| module | what it touches | scope |
|---|---|---|
| `draccus_errors` | draccus's `decode_dataclass`, `decode_choice_class`, `ArgumentParser.parse_known_args`; `sys.excepthook` | our configs and commands; `UserInputError` only |
| `training_windows` | `lerobot.datasets.factory.resolve_delta_timestamps` (wrapped) | configs with `delta_indices_for` (our planners) |
| `dataset_queries` | `DatasetReader.__init__` (wrapped) and `_query_hf_dataset` (per reader) | datasets loaded for our planners; others with `LEROBOT_DIFFUSER_FAST_QUERIES=1` |
| `dataset_layout` | LeRobot's v3 file layout (`data/`, `meta/episodes/` parquet files): a few frame columns, parquet footers, a column added to the episodes table | the return labeller and the dataset check |
| `lerobot_internals` | `_make_noise_scheduler`, `NormalizerProcessorStep._apply_transform` / `_tensor_stats`, `policy._queues`, `DiffusionPolicy.diffusion.num_inference_steps` | read only |

Importing the package rebinds six functions outside it (seven names: LeRobot re-exports one), and
nothing else: `tests/test_compat.py` lists them and fails on any other attribute changed or added. Each
stays because no public hook serves it: draccus drops a config's `__post_init__` message inside
`decode_dataclass` before any caller sees it (so LeRobot's `lerobot-train` could only print "Couldn't
instantiate class"), names no choices for a missing `--x.type` (`decode_choice_class`) and prints its
errors after the whole usage (`parse_known_args`), an uncaught exception in LeRobot's own command has no handler but `sys.excepthook`,
LeRobot gives every observation key one window (`resolve_delta_timestamps`, LeRobot issue 2794), and its
dataset builds its reader with no way to pass another (`DatasetReader.__init__`; LeRobot after 0.6.1
caches the one-column view itself, PR 2895, and this goes with the pin). Each delegates to the original
for what is not ours; `tests/test_compat.py` also checks that LeRobot's `diffusion` trains the same with
and without the package and that LeRobot's own config errors are unchanged, and
`tests/test_lerobot_defaults.py` that the reader survives pickling into spawned workers.

`LEROBOT_VERSION` is the LeRobot release these were written against (pyproject pins it);
`tests/test_compat.py` pins the signatures they rely on, so a LeRobot upgrade fails there, in one
place, and is a one-folder job. `install()` runs on import of `lerobot_diffuser`.
"""

import logging
from importlib.metadata import PackageNotFoundError, version

LEROBOT_VERSION = "0.6.1"


def installed_lerobot_version() -> str | None:
    try:
        return version("lerobot")
    except PackageNotFoundError:
        return None


def check_lerobot_version() -> None:
    """One warning when the installed LeRobot is not the one these internals were written for."""
    found = installed_lerobot_version()
    if found is not None and found != LEROBOT_VERSION:
        logging.warning(
            "lerobot-diffuser was written against lerobot %s and found lerobot %s: the LeRobot internals it "
            "uses (lerobot_diffuser/compat) may not fit; run its tests/test_compat.py, or install lerobot==%s.",
            LEROBOT_VERSION, found, LEROBOT_VERSION,
        )


def install() -> None:
    """Idempotent; run on import of `lerobot_diffuser`."""
    from lerobot_diffuser.compat import dataset_queries, draccus_errors, training_windows

    check_lerobot_version()
    draccus_errors.install()
    training_windows.install()  # per-feature training windows in lerobot-train (LeRobot issue 2794)
    dataset_queries.install()  # one-column windowed queries for our planners' datasets
