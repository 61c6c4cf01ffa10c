"""Faster windowed queries in LeRobot's dataset reader: the same values, one column at a time.

`DatasetReader._query_hf_dataset` reads each windowed key as `hf_dataset[key][indices]`. LeRobot
formats its Hugging Face dataset with a custom transform (`set_transform`), and for such a
dataset `datasets`' `Column.__getitem__` formats *every* column of the requested rows, "as the
transform may require all columns". So a 17-frame state window decoded 17 camera frames stored
in the parquet files, and on a state-only dataset each key still paid for formatting all the
others: measured here, 18.7 ms for a 17-row `observation.state` window of an 84x84-camera dataset
and 3.4 ms on a state-only one, against 0.65 ms through a one-column view
(`hf_dataset.select_columns([key])`, which keeps LeRobot's transform). LeRobot's transform
converts each column on its own, so the view gives the same tensors.

`install()` (run on import of `lerobot_diffuser`) replaces `DatasetReader._query_hf_dataset` with
one that keeps such a view per key, built on first use and rebuilt whenever the reader's
`hf_dataset` changes, and falls back to LeRobot's own method on anything it does not expect. It
speeds up every policy's training, Diffusion Policy's included; `benchmarks/bench_training.py`
measures both with and without it.
"""

import torch

try:
    from lerobot.datasets.dataset_reader import DatasetReader
except ImportError:  # another LeRobot layout: install() leaves LeRobot's own reader alone
    DatasetReader = None

_CACHE = "_lerobot_diffuser_column_views"


def _query_hf_dataset(self, query_indices: dict[str, list[int]]) -> dict:
    """LeRobot's `DatasetReader._query_hf_dataset` over cached one-column views."""
    hf_dataset = self.hf_dataset
    cached = self.__dict__.get(_CACHE)
    if cached is None or cached[0] is not hf_dataset:
        cached = (hf_dataset, {})
        self.__dict__[_CACHE] = cached
    views = cached[1]
    try:
        result = {}
        for key, q_idx in query_indices.items():
            if key in self._meta.video_keys:
                continue
            relative_indices = (
                q_idx if self._absolute_to_relative_idx is None else [self._absolute_to_relative_idx[i] for i in q_idx]
            )
            view = views.get(key)
            if view is None:
                view = views[key] = hf_dataset.select_columns([key])
            result[key] = torch.stack(view[relative_indices][key])
        return result
    except Exception:  # a dataset layout this does not know: LeRobot's own query
        return _lerobot_query_hf_dataset(self, query_indices)


_lerobot_query_hf_dataset = getattr(DatasetReader, "_query_hf_dataset", None)
_lerobot_query_hf_dataset = getattr(_lerobot_query_hf_dataset, "__wrapped__", _lerobot_query_hf_dataset)
_query_hf_dataset.__wrapped__ = _lerobot_query_hf_dataset


def install() -> None:
    """Idempotent; run on import of `lerobot_diffuser`. A LeRobot without this reader method keeps its own path."""
    if _lerobot_query_hf_dataset is not None:
        DatasetReader._query_hf_dataset = _query_hf_dataset
