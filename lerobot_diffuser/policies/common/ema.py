"""An exponential moving average of a planning model's weights: the weights both papers plan with.

Janner et al. and Ajay et al. train with an EMA copy of the model (decay 0.995, copied outright for
the first `step_start_ema` steps) and sample only from that copy. Here the copy lives inside the
policy, so `model.safetensors` carries both the trained and the averaged weights: `from_pretrained`
plans with the average, and `lerobot-train --resume=true` continues both (the update count is a
buffer too). LeRobot's `lerobot-train` calls `policy.update()` after every optimiser step, which
advances it.
"""

import copy

import torch
from torch import nn


class WeightAverage(nn.Module):
    """averaged <- decay * averaged + (1 - decay) * model, after `start_step` updates of plain copying."""

    def __init__(self, model: nn.Module, decay: float, start_step: int):
        super().__init__()
        self.decay = decay
        self.start_step = start_step
        # The copy shares the model's config object, so settings changed on the policy after
        # construction (num_candidates, guide_scale, ...) reach the averaged model as well.
        memo = {id(model.config): model.config} if hasattr(model, "config") else {}
        self.averaged = copy.deepcopy(model, memo).requires_grad_(False)
        # 0 until the first update: a policy trained without lerobot-train (no update() calls), or a
        # checkpoint saved before EMA existed (no such key), then plans with its trained weights.
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    @property
    def ready(self) -> bool:
        return bool(self.num_updates > 0)

    @torch.no_grad()
    def update(self, model: nn.Module) -> None:
        self.num_updates += 1
        weight = 1.0 if int(self.num_updates) <= self.start_step else 1.0 - self.decay
        torch._foreach_lerp_(list(self.averaged.parameters()), list(model.parameters()), weight)
        for averaged_buffer, buffer in zip(self.averaged.buffers(), model.buffers(), strict=True):
            averaged_buffer.copy_(buffer)
