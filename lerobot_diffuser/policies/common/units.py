"""Dataset statistics carried inside the policy, to report plans in physical units.

LeRobot normalises inputs and unnormalises the executed action in its processor pipeline, outside
the policy. A planner also plans *states*, and the plan record must hold every candidate in
physical units, so the policy keeps the stats of the features it plans as buffers (saved in
model.safetensors, so `lerobot-eval` on a Hub checkpoint has them) and applies LeRobot's own
normaliser math (`compat.lerobot_internals.normalizer_transform`) rather than re-deriving it.
"""

import torch
from lerobot.configs import NormalizationMode, PolicyFeature
from lerobot.processor.normalize_processor import NormalizerProcessorStep
from torch import Tensor, nn

from lerobot_diffuser.compat.lerobot_internals import normalizer_transform

_STAT_NAMES = ("min", "max", "mean", "std")


def _buffer_name(key: str, stat: str) -> str:
    return f"{key.replace('.', '__')}___{stat}"


class PhysicalUnits(nn.Module):
    def __init__(
        self,
        features: dict[str, PolicyFeature],
        normalization_mapping: dict[str, NormalizationMode],
        dataset_stats: dict[str, dict] | None = None,
    ):
        super().__init__()
        self.features = dict(features)
        self.norm_map = {str(k): v for k, v in normalization_mapping.items()}
        for key, feature in self.features.items():
            for stat in _STAT_NAMES:
                value = (dataset_stats or {}).get(key, {}).get(stat)
                tensor = (
                    torch.as_tensor(value, dtype=torch.float32).reshape(feature.shape)
                    if value is not None
                    else torch.zeros(feature.shape)  # overwritten by the checkpoint's buffers
                )
                self.register_buffer(_buffer_name(key, stat), tensor)
        # Which features have real statistics: those given now, or every one once a checkpoint's
        # buffers are loaded (lerobot-train always passes the dataset's stats, so a checkpoint has them).
        self.has_stats = {key: key in (dataset_stats or {}) for key in self.features}
        self.register_load_state_dict_post_hook(lambda module, _incompatible: module.has_stats.update(dict.fromkeys(module.features, True)))

    def stat(self, key: str, stat: str) -> Tensor:
        return getattr(self, _buffer_name(key, stat))

    def _step(self, key: str) -> NormalizerProcessorStep:
        stats = {key: {stat: getattr(self, _buffer_name(key, stat)) for stat in _STAT_NAMES}}
        mode = self.norm_map.get(self.features[key].type.value, NormalizationMode.IDENTITY)
        norm_map = {self.features[key].type: mode}
        return NormalizerProcessorStep(features={key: self.features[key]}, norm_map=norm_map, stats=stats)

    def unnormalize(self, key: str, tensor: Tensor) -> Tensor:
        return normalizer_transform(self._step(key), tensor, key, self.features[key].type, inverse=True)

    def normalize(self, key: str, tensor: Tensor) -> Tensor:
        return normalizer_transform(self._step(key), tensor, key, self.features[key].type, inverse=False)

    def map_blocks(self, blocks: list[tuple[str, int]], tensor: Tensor, *, inverse: bool) -> Tensor:
        """(Un)normalise a concatenation of features along its last dim, block by block.

        blocks: (key, dim) of each feature in `tensor[..., :]`, e.g. [observation.state, environment_state].
        """
        parts, start = [], 0
        for key, dim in blocks:
            part = tensor[..., start : start + dim]
            parts.append(self.unnormalize(key, part) if inverse else self.normalize(key, part))
            start += dim
        return torch.cat(parts, dim=-1)
