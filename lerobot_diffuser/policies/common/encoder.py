"""The observation encoder: camera frames and proprioception -> one conditioning vector per plan.

Cameras go through LeRobot's `DiffusionRgbEncoder` (ResNet + spatial softmax). Cameras of the same
shape share one backbone unless `use_separate_rgb_encoder_per_camera`; cameras of different shapes
always get their own (Diffusion Policy requires equal shapes; we do not). The planners call this
once per plan and reuse the result at every denoising step.
"""

import dataclasses

import torch
from lerobot.policies.diffusion.modeling_diffusion import DiffusionRgbEncoder
from lerobot.utils.constants import OBS_STATE
from torch import Tensor, nn

from lerobot_diffuser.policies.common.configuration_planner import PlannerConfig


class ObservationEncoder(nn.Module):
    def __init__(self, config: PlannerConfig):
        super().__init__()
        self.n_obs_steps = config.n_obs_steps
        self.state_keys = list(config.planned_state_features)
        self.camera_keys = list(config.image_features)

        # encoder name -> cameras it encodes (in config order)
        self.encoder_cameras: dict[str, list[str]] = {}
        for key, feature in config.image_features.items():
            group = key if config.use_separate_rgb_encoder_per_camera else "x".join(map(str, feature.shape))
            self.encoder_cameras.setdefault(group, []).append(key)
        self.rgb_encoders = nn.ModuleDict()
        for group, cameras in self.encoder_cameras.items():
            single_camera = {cameras[0]: config.image_features[cameras[0]]}
            self.rgb_encoders[group.replace(".", "_")] = DiffusionRgbEncoder(
                dataclasses.replace(config, input_features=single_camera)
            )

        per_step = sum(ft.shape[0] for ft in config.planned_state_features.values())
        per_step += sum(self.rgb_encoders[g.replace(".", "_")].feature_dim * len(c) for g, c in self.encoder_cameras.items())
        self.output_dim = per_step * self.n_obs_steps

    def with_state_noise(self, embedding: Tensor, noise: Tensor) -> Tensor:
        """The embedding of the same history with `noise` (B, n_obs_steps, sum of the state dims, in
        `state_keys` order) added to its states, without encoding the cameras again: states enter
        the embedding as they are, the first features of each frame (see `forward`)."""
        per_frame = embedding.reshape(embedding.shape[0], self.n_obs_steps, -1)
        dim = noise.shape[-1]
        return torch.cat([per_frame[..., :dim] + noise, per_frame[..., dim:]], dim=-1).flatten(start_dim=1)

    def forward(self, batch: dict[str, Tensor]) -> Tensor:
        """batch[key]: (B, >= n_obs_steps, ...) with the history first; returns (B, output_dim)."""
        history = slice(0, self.n_obs_steps)
        batch_size = batch[OBS_STATE].shape[0]
        features = [batch[key][:, history] for key in self.state_keys]
        camera_features: dict[str, Tensor] = {}
        for group, cameras in self.encoder_cameras.items():
            # All cameras of one group in a single backbone forward: (B * n_obs * n_cam, C, H, W).
            images = torch.stack([_with_time_axis(batch[key], self.n_obs_steps)[:, history] for key in cameras], dim=2)
            encoded = self.rgb_encoders[group.replace(".", "_")](images.flatten(0, 2))
            encoded = encoded.reshape(batch_size, self.n_obs_steps, len(cameras), -1)
            for i, key in enumerate(cameras):
                camera_features[key] = encoded[:, :, i]
        features += [camera_features[key] for key in self.camera_keys]
        return torch.cat(features, dim=-1).flatten(start_dim=1)


def _with_time_axis(frames: Tensor, n_obs_steps: int) -> Tensor:
    """(B, T, C, H, W) frames. LeRobot's video reader drops the time axis of a one-frame window (it
    squeezes the decoded frames; image features keep it), so a video camera at n_obs_steps=1 arrives
    as (B, C, H, W)."""
    return frames.unsqueeze(1) if frames.ndim == 4 and n_obs_steps == 1 else frames
