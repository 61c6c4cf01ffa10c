"""Per-feature training windows for `lerobot-train` (a fix for LeRobot issue 2794).

LeRobot's `resolve_delta_timestamps(cfg, ds_meta)` (lerobot.datasets.factory) gives every
`observation.*` key of the dataset the same delta indices, `cfg.observation_delta_indices`. A
planner needs the robot and environment state over its whole window (o history frames, then the
H planned steps), but its encoder reads only the o history frames of a camera, and it reads a
return label or a goal at the current frame only. With one window for all, every training sample
decoded H + o - 1 camera frames (17 instead of 2) and queried two label columns 17 frames long.

LeRobot has no per-feature hook: the policy's three `*_delta_indices` properties are all it reads.
So `install()` wraps `lerobot.datasets.factory.resolve_delta_timestamps`, the function
`make_dataset` (and so `lerobot-train`) calls: it runs LeRobot's own function, then, only for a
config that defines `delta_indices_for(key, feature)` (our two planners), replaces each key's
window with the one that config asks for (`None`: not windowed, the sample's current frame, as
LeRobot loads any key without delta timestamps). Every other policy gets LeRobot's result
unchanged. `lerobot-train` stays the entry point; the dataset, its sampler and its padding masks
are LeRobot's. The windows of our planners come back as a `PlannerWindows` (a plain dict with a
name), which is how `dataset_queries` knows a dataset was loaded for one of our policies.
"""

import functools

from lerobot.datasets import factory


class PlannerWindows(dict):
    """Delta timestamps made for one of our planners (what `resolve_delta_timestamps` returns for them)."""


def resolve_delta_timestamps(cfg, ds_meta) -> dict[str, list] | None:
    """LeRobot's `resolve_delta_timestamps`, with each key's window from `cfg.delta_indices_for`."""
    delta_timestamps = _lerobot_resolve_delta_timestamps(cfg, ds_meta)
    per_feature = getattr(cfg, "delta_indices_for", None)
    if delta_timestamps is None or per_feature is None:
        return delta_timestamps
    windows = {}
    for key in delta_timestamps:
        indices = per_feature(key, ds_meta.features[key])
        if indices is not None:
            windows[key] = [i / ds_meta.fps for i in indices]
    return PlannerWindows(windows) if windows else None


_lerobot_resolve_delta_timestamps = getattr(
    factory.resolve_delta_timestamps, "__wrapped__", factory.resolve_delta_timestamps
)
functools.update_wrapper(resolve_delta_timestamps, _lerobot_resolve_delta_timestamps)


def install() -> None:
    """Idempotent; run on import of `lerobot_diffuser` (`compat.install`), before `lerobot-train` builds its dataset."""
    import lerobot.datasets

    factory.resolve_delta_timestamps = resolve_delta_timestamps
    lerobot.datasets.resolve_delta_timestamps = resolve_delta_timestamps
