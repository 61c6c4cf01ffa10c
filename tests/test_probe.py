"""The NumPy probe and the library sampler (diffusers DDIM) agree on the same denoiser and schedule."""

import numpy as np
import pytest
import torch
from diffusers.schedulers.scheduling_ddim import DDIMScheduler

from lerobot_diffuser import probe
from lerobot_diffuser.policies.common.sampler import sample


def _scheduler_with_alpha_bar(alpha_bar: np.ndarray) -> DDIMScheduler:
    # betas whose cumulative product is exactly alpha_bar: beta_0 = 1 - abar_0, beta_t = 1 - abar_t / abar_{t-1}
    betas = 1.0 - alpha_bar / np.concatenate([[1.0], alpha_bar[:-1]])
    return DDIMScheduler(
        num_train_timesteps=len(alpha_bar),
        trained_betas=betas.tolist(),
        clip_sample=False,
        set_alpha_to_one=True,
        steps_offset=0,
        prediction_type="epsilon",
    )


def _library_chunk(eps_theta, a_T: np.ndarray) -> np.ndarray:
    scheduler = _scheduler_with_alpha_bar(probe.ALPHA_BAR)

    def denoise_fn(x_t, t, condition, drop_condition):
        eps = [eps_theta(row.double().numpy(), int(t[0]), condition["obs"][0].numpy()) for row in x_t]
        return torch.as_tensor(np.stack(eps), dtype=x_t.dtype)

    out = sample(
        denoise_fn,
        scheduler,
        {"obs": torch.as_tensor(probe.OBSERVATION)[None]},
        a_T.shape,
        batch_size=1,
        num_inference_steps=len(probe.ALPHA_BAR),
        noise=torch.as_tensor(a_T, dtype=torch.float64)[None],
    )
    return out[0, 0].numpy()


def test_probe_prints_the_seed_result(capsys):
    probe.main()
    printed = capsys.readouterr().out
    assert "[[0.6, -0.2], [0.6, -0.2], [0.6, -0.2]]" in printed


@pytest.mark.parametrize("scale", [1.0, 0.7])
def test_library_sampler_matches_numpy_probe(scale):
    # scale=1.0 is the probe's stand-in (its x0 estimate is exact, so every path ends on the target);
    # scale=0.7 under-predicts the noise, so intermediate DDIM steps matter and a wrong update rule,
    # schedule direction or timestep order would show up as a different chunk.
    def eps_theta(a_t, t, observation):
        return scale * probe.stand_in_eps_theta(a_t, t, observation)

    a_T = np.random.default_rng(1).normal(size=(probe.H, probe.A))
    expected = probe.ddim_denoise_chunk(eps_theta, a_T, probe.OBSERVATION)
    got = _library_chunk(eps_theta, a_T)
    np.testing.assert_allclose(got, expected, rtol=1e-6, atol=1e-6)
    if scale == 1.0:
        np.testing.assert_allclose(got, np.tile(probe.OBSERVATION, (probe.H, 1)), atol=1e-6)
    else:
        assert not np.allclose(got, np.tile(probe.OBSERVATION, (probe.H, 1)), atol=1e-3)
