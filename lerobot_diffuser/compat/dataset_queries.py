"""Faster windowed queries in LeRobot's dataset reader: the same values, one column at a time, for
datasets loaded for our policies (and, opted in, for every dataset).

`DatasetReader._query_hf_dataset` (a private method of LeRobot's private reader) reads each
windowed key as `hf_dataset[key][indices]`. LeRobot formats its Hugging Face dataset with a custom
transform (`set_transform`), and for such a dataset `datasets`' `Column.__getitem__` formats
*every* column of the requested rows, "as the transform may require all columns". So a 17-frame
state window decoded 17 camera frames stored in the parquet files, and on a state-only dataset each
key still paid for formatting all the others: measured here, 18.7 ms for a 17-row
`observation.state` window of an 84x84-camera dataset and 3.4 ms on a state-only one, against
0.65 ms through a one-column view (`hf_dataset.select_columns([key])`, which keeps LeRobot's
transform). LeRobot's transform converts each column on its own, so the view gives the same
tensors. Upstream LeRobot (after 0.6.1) caches such a view itself (PR 2895): drop this when the
pin moves.

Scope: `install()` wraps `DatasetReader.__init__`; a reader whose delta timestamps were made for
one of our planners (`training_windows.PlannerWindows`) becomes a `OneColumnReader`, a module-level
subclass with the one-column query (a class pickle finds again by name, so the reader survives the
spawned DataLoader workers of `lerobot-train`; a method bound to the instance did not). Every other
reader, Diffusion Policy's included, keeps LeRobot's method, unless `LEROBOT_DIFFUSER_FAST_QUERIES=1`
is set (the documented opt-in: the same samples, about 10x faster loading for any policy). A query the fast path cannot answer falls back to LeRobot's,
with one warning naming why; `QUERY_COUNTS` says which path ran (the tests assert it).
"""

import logging
import os

import torch

from lerobot_diffuser.compat.training_windows import PlannerWindows

try:
    from lerobot.datasets.dataset_reader import DatasetReader
except ImportError:  # another LeRobot layout: install() leaves LeRobot's own reader alone
    DatasetReader = None

OPT_IN = "LEROBOT_DIFFUSER_FAST_QUERIES"
QUERY_COUNTS = {"one_column": 0, "fallback": 0}
_VIEWS = "_lerobot_diffuser_column_views"


def opted_in() -> bool:
    return os.environ.get(OPT_IN, "").strip().lower() in ("1", "true", "yes")


def _one_column_query(reader, query_indices: dict[str, list[int]]) -> dict:
    """LeRobot's `DatasetReader._query_hf_dataset` over cached one-column views."""
    hf_dataset = reader.hf_dataset
    cached = reader.__dict__.get(_VIEWS)
    if cached is None or cached[0] is not hf_dataset:
        cached = (hf_dataset, {})
        reader.__dict__[_VIEWS] = cached
    views = cached[1]
    try:
        result = {}
        for key, q_idx in query_indices.items():
            if key in reader._meta.video_keys:
                continue
            relative_indices = (
                q_idx if reader._absolute_to_relative_idx is None else [reader._absolute_to_relative_idx[i] for i in q_idx]
            )
            view = views.get(key)
            if view is None:
                view = views[key] = hf_dataset.select_columns([key])
            result[key] = torch.stack(view[relative_indices][key])
    except (KeyError, ValueError, TypeError, RuntimeError) as error:  # a dataset layout this does not know
        if QUERY_COUNTS["fallback"] == 0:
            logging.warning(
                "lerobot-diffuser: the one-column dataset query failed (%s: %s); LeRobot's own query answers "
                "instead (the same samples, slower).", type(error).__name__, error,
            )
        QUERY_COUNTS["fallback"] += 1
        return _lerobot_query_hf_dataset(reader, query_indices)
    QUERY_COUNTS["one_column"] += 1
    return result


if DatasetReader is not None:

    class OneColumnReader(DatasetReader):
        """LeRobot's reader with the one-column query. A module-level class, so that a reader survives
        pickling into the spawned processes of lerobot-train's DataLoader workers (default
        `--num_workers=4`, `--dataloader_multiprocessing_context=spawn`): pickle stores the class by
        name, where a method bound to one instance cannot be found again."""

        def _query_hf_dataset(self, query_indices: dict[str, list[int]]) -> dict:
            return _one_column_query(self, query_indices)

        def __getstate__(self) -> dict:
            state = dict(self.__dict__)
            state.pop(_VIEWS, None)  # views of this process's Arrow table; a worker builds its own
            return state


def _reader_init(self, *args, **kwargs):
    _lerobot_reader_init(self, *args, **kwargs)
    if type(self) is DatasetReader and (isinstance(kwargs.get("delta_timestamps"), PlannerWindows) or opted_in()):
        self.__class__ = OneColumnReader


_lerobot_query_hf_dataset = getattr(DatasetReader, "_query_hf_dataset", None)
_lerobot_reader_init = getattr(DatasetReader, "__init__", None)
_lerobot_reader_init = getattr(_lerobot_reader_init, "__wrapped__", _lerobot_reader_init)
_reader_init.__wrapped__ = _lerobot_reader_init


def install() -> None:
    """Idempotent; run on import of `lerobot_diffuser` (`compat.install`). A LeRobot without this
    reader keeps its own path."""
    if DatasetReader is not None and _lerobot_query_hf_dataset is not None:
        DatasetReader.__init__ = _reader_init
