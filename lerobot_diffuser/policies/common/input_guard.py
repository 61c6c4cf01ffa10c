"""What the planners do with observed states that their normaliser cannot represent.

LeRobot's MIN_MAX normaliser maps a dimension whose minimum equals its maximum in the data with a
denominator of 1e-8 (MEAN_STD: a zero std plus 1e-8). In training every value of such a dimension
is that one value and normalises to -1 (MEAN_STD: 0), so nothing shows; at inference any change
to it (observation noise, an obstacle moved or scaled) arrives as ~1e6 in the encoder, the U-Net
and the inpainted state. Diffusion Policy leaves `observation.environment_state` raw and never
meets this; the planners normalise it because they denoise it. ObstacleReach's obstacle x and z
are such dimensions.

`StateGuard` sits between LeRobot's normaliser and the network, in normalised units:
- a dimension whose range in the training data is below `constant_state_floor` (in the feature's
  own units) is constant: the network always sees its training value, so a perturbation of a
  dimension that carried no information changes nothing;
- every other dimension is clamped to the training range widened by `state_clamp_margin` of it on
  each side (None: not clamped).
Both are derived from the dataset statistics the policy keeps as buffers (saved in the checkpoint)
and the two config fields (saved in config.json), so training and evaluation agree. Which values
were changed is returned, for the plan record.
"""

from __future__ import annotations

import torch
from torch import Tensor

from lerobot_diffuser.policies.common.units import PhysicalUnits


class StateGuard:
    def __init__(self, units: PhysicalUnits, keys: list[str], constant_floor: float, margin: float | None):
        self.units, self.keys = units, list(keys)
        self.constant_floor, self.margin = float(constant_floor), margin

    def constant_dims(self, key: str) -> list[int]:
        """Dimensions of `key` that have no range in the training data."""
        low, high = self.units.stat(key, "min"), self.units.stat(key, "max")
        return torch.nonzero((high - low) < self.constant_floor).flatten().tolist()

    def bounds(self, key: str) -> tuple[Tensor, Tensor]:
        """(low, high) per dimension in normalised units; low == high on constant dimensions."""
        low, high = self.units.stat(key, "min"), self.units.stat(key, "max")
        span = high - low
        constant = span < self.constant_floor
        widen = span * (self.margin if self.margin is not None else 0.0)
        physical = torch.stack([low - widen, high + widen, low])
        normalised = self.units.normalize(key, physical)
        lower, upper, training_value = normalised[0], normalised[1], normalised[2]
        if self.margin is None:
            lower, upper = torch.full_like(lower, -torch.inf), torch.full_like(upper, torch.inf)
        return torch.where(constant, training_value, lower), torch.where(constant, training_value, upper)

    def apply(self, batch: dict[str, Tensor]) -> tuple[dict[str, Tensor], dict[str, list[int]]]:
        """The batch with every guarded key bounded (a new dict; other keys shared), and per key the
        dimensions where an observed value was changed (beyond float rounding)."""
        out, changed = dict(batch), {}
        for key in self.keys:
            if key not in batch or not self.units.has_stats.get(key, False):
                continue
            value = batch[key]
            lower, upper = self.bounds(key)
            lower, upper = lower.to(value.dtype), upper.to(value.dtype)
            bounded = torch.maximum(torch.minimum(value, upper), lower)
            moved = (bounded - value).abs() > 1e-5
            if moved.any():
                changed[key] = torch.nonzero(moved.reshape(-1, moved.shape[-1]).any(dim=0)).flatten().tolist()
            out[key] = bounded
        return out, changed

    def describe(self) -> str | None:
        """One sentence on the constant dimensions, for the training log; None if there are none."""
        parts = [f"{key} dims {dims}" for key in self.keys if self.units.has_stats.get(key) and (dims := self.constant_dims(key))]
        if not parts:
            return None
        return (
            f"{'; '.join(parts)} have no range in the training data (max - min < --policy.constant_state_floor="
            f"{self.constant_floor:g}): the planner always sees their training value there, whatever is observed "
            "(LeRobot's normaliser would divide a change by 1e-8)."
        )
