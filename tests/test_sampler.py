"""The one sampler entry point: inpainting, classifier-free guidance, value guidance, temperature, candidates."""

import pytest
import torch
from diffusers.schedulers.scheduling_ddim import DDIMScheduler
from diffusers.schedulers.scheduling_ddpm import DDPMScheduler

from lerobot_diffuser.policies.common.sampler import sample

H, D = 8, 3


def _ddim():
    return DDIMScheduler(num_train_timesteps=100, beta_schedule="squaredcos_cap_v2", clip_sample=False)


def _ddpm():
    return DDPMScheduler(num_train_timesteps=100, beta_schedule="squaredcos_cap_v2", clip_sample=False)


def _towards(target: torch.Tensor, scheduler):
    """Stand-in epsilon predictor whose x0 estimate is `target` (per row of the condition)."""

    def denoise_fn(x_t, t, condition, drop_condition):
        alpha_bar = scheduler.alphas_cumprod[t].reshape(-1, 1, 1)
        goal = torch.where(drop_condition.reshape(-1, 1, 1), torch.zeros_like(x_t), condition["target"][:, None, :])
        return (x_t - alpha_bar.sqrt() * goal) / (1 - alpha_bar).sqrt()

    return denoise_fn


def test_candidates_come_in_one_batch_and_differ():
    scheduler = _ddim()
    calls = []
    base = _towards(None, scheduler)

    def denoise_fn(x_t, t, condition, drop):
        calls.append(x_t.shape[0])
        return base(x_t, t, condition, drop) * 0.9

    out = sample(denoise_fn, scheduler, {"target": torch.ones(2, D)}, (H, D), batch_size=2, num_inference_steps=5, num_candidates=4)
    assert out.shape == (2, 4, H, D)
    assert calls == [8] * 5  # B * N rows per step, one forward per step
    assert not torch.allclose(out[0, 0], out[0, 1])


def test_inpainted_entries_hold_their_values():
    scheduler = _ddim()
    mask = torch.zeros(1, H, D, dtype=torch.bool)
    mask[:, 0, 1:] = True
    mask[:, -1, 2] = True
    values = torch.full((1, H, D), 0.37)
    out = sample(
        lambda x, t, c, d: torch.randn_like(x), scheduler, {"c": torch.zeros(1, 1)}, (H, D),
        batch_size=1, num_inference_steps=5, num_candidates=3, inpaint_mask=mask, inpaint_values=values,
    )
    assert torch.all(out[:, :, 0, 1:] == 0.37) and torch.all(out[:, :, -1, 2] == 0.37)
    assert not torch.all(out[:, :, 1:-1] == 0.37)


def test_classifier_free_guidance_combines_both_branches():
    scheduler = _ddim()
    target = torch.full((1, D), 0.5)
    noise = torch.randn(1, H, D)
    kwargs = dict(batch_size=1, num_inference_steps=10, noise=noise)
    denoise = _towards(target, scheduler)
    conditional = sample(denoise, scheduler, {"target": target}, (H, D), guidance_weight=1.0, **kwargs)
    guided = sample(denoise, scheduler, {"target": target}, (H, D), guidance_weight=2.0, **kwargs)
    # x0 estimates: conditional -> 0.5, unconditional -> 0; w = 2 extrapolates to 2 * 0.5 - 0 = 1.0.
    assert torch.allclose(conditional, torch.full_like(conditional, 0.5), atol=1e-4)
    assert torch.allclose(guided, torch.full_like(guided, 1.0), atol=1e-4)


def test_value_guidance_moves_plans_towards_higher_value():
    scheduler = _ddpm()
    peak = torch.full((H, D), 2.0)

    def value_fn(x_t, t, condition):
        return -((x_t - peak) ** 2).sum(dim=(1, 2))

    def denoise_fn(x_t, t, condition, drop):
        # Its x0 estimate is x_t itself: without guidance the plan stays noise; only J can move it.
        alpha_bar = scheduler.alphas_cumprod[t].reshape(-1, 1, 1)
        return (1 - alpha_bar.sqrt()) * x_t / (1 - alpha_bar).sqrt()

    common = dict(batch_size=1, num_inference_steps=20, num_candidates=8, generator=torch.Generator().manual_seed(0))
    plain = sample(denoise_fn, scheduler, {"c": torch.zeros(1, 1)}, (H, D), **common)
    common["generator"] = torch.Generator().manual_seed(0)
    guided = sample(
        denoise_fn, scheduler, {"c": torch.zeros(1, 1)}, (H, D), value_fn=value_fn, guide_scale=0.1,
        n_guide_steps=2, t_stopgrad=2, scale_grad_by_std=False, **common,
    )
    guided_error = (guided - peak).abs().mean()
    assert guided_error < 0.5 * (plain - peak).abs().mean()


@pytest.mark.parametrize("make_scheduler", [_ddim, _ddpm])
def test_temperature_shrinks_the_spread(make_scheduler):
    scheduler = make_scheduler()

    def spread(temperature):
        out = sample(
            lambda x, t, c, d: 0.5 * torch.ones_like(x), scheduler, {"c": torch.zeros(1, 1)}, (H, D),
            batch_size=1, num_inference_steps=10, num_candidates=64, temperature=temperature,
            generator=torch.Generator().manual_seed(0),
        )
        return out.std(dim=1).mean()

    assert spread(0.5) < 0.75 * spread(1.0)


def _gaussian_data_denoiser(scheduler, data_std: float):
    """The exact epsilon predictor for data ~ N(0, data_std^2 I): plans have spread, so guidance can move them."""

    def denoise_fn(x_t, t, condition, drop):
        alpha_bar = scheduler.alphas_cumprod[t].reshape(-1, 1, 1)
        x0 = alpha_bar.sqrt() * data_std**2 * x_t / (alpha_bar * data_std**2 + 1 - alpha_bar)
        if scheduler.config.prediction_type == "sample":
            return x0
        return (x_t - alpha_bar.sqrt() * x0) / (1 - alpha_bar).sqrt()

    return denoise_fn


def test_value_guidance_steps_by_the_variance_of_the_ddim_step_taken():
    scheduler = _ddim()  # 10 reverse steps over 100 training steps: each one strides 10
    mask = torch.zeros(1, H, D, dtype=torch.bool)
    mask[:, 0] = True
    seen = []

    def value_fn(x_t, t, condition):
        seen.append((int(t[0]), x_t.detach().clone()))
        return x_t.sum(dim=(1, 2))  # grad J = 1 everywhere

    sample(
        _gaussian_data_denoiser(scheduler, 0.5), scheduler, {"c": torch.zeros(1, 1)}, (H, D), batch_size=1,
        num_inference_steps=10, inpaint_mask=mask, inpaint_values=torch.zeros(1, H, D),
        value_fn=value_fn, guide_scale=0.5, n_guide_steps=2, t_stopgrad=2,
    )
    timesteps = [int(t) for t in scheduler.timesteps]
    # t_stopgrad counts sampling steps: the last two reverse steps are unguided, whatever their t.
    assert [t for t, _ in seen[::2]] == timesteps[:-2]
    abar = scheduler.alphas_cumprod
    total_step_variance, total_one_train_step_variance = 0.0, 0.0
    for (t, before), (_, after) in zip(seen[::2], seen[1::2], strict=True):
        t_prev = timesteps[timesteps.index(t) + 1]
        step_variance = float((1 - abar[t_prev]) / (1 - abar[t]) * (1 - abar[t] / abar[t_prev]))
        moved = after - before
        torch.testing.assert_close(moved[~mask], torch.full_like(moved[~mask], 0.5 * step_variance))
        assert torch.all(moved[mask] == 0)  # inpainted entries are put back after every ascent step
        total_step_variance += step_variance
        total_one_train_step_variance += float((1 - abar[t - 1]) / (1 - abar[t]) * (1 - abar[t] / abar[t - 1]))
    # What the sampler used before: the one-train-step posterior variance, several times smaller.
    assert total_step_variance > 3 * total_one_train_step_variance


def test_raising_guide_scale_raises_the_value_of_plans_and_keeps_the_inpainting():
    scheduler = _ddim()
    mask = torch.zeros(1, H, D, dtype=torch.bool)
    mask[:, 0] = True
    mask[:, -1, 2] = True
    values = torch.full((1, H, D), -0.3)

    def value_fn(x_t, t, condition):
        return x_t[:, :, 0].mean(dim=1)  # "value": how high channel 0 runs over the plan

    def plans(guide_scale):
        return sample(
            _gaussian_data_denoiser(scheduler, 0.5), scheduler, {"c": torch.zeros(1, 1)}, (H, D), batch_size=1,
            num_inference_steps=10, num_candidates=32, inpaint_mask=mask, inpaint_values=values,
            value_fn=value_fn, guide_scale=guide_scale, n_guide_steps=2, t_stopgrad=2,
            generator=torch.Generator().manual_seed(0),
        )

    outs = [plans(scale) for scale in (0.0, 3.0, 10.0, 30.0)]
    plan_values = [float(value_fn(out[0], None, None).mean()) for out in outs]
    assert plan_values == sorted(plan_values) and plan_values[-1] > plan_values[0] + 0.2, plan_values
    for out in outs:
        assert torch.all(out[:, :, 0] == -0.3) and torch.all(out[:, :, -1, 2] == -0.3)
    # The dims the value ignores keep their unguided spread (the plan is still drawn, not collapsed).
    assert outs[-1][0, :, 1:-1, 1].std() > 0.5 * outs[0][0, :, 1:-1, 1].std()


def _two_mode_denoiser(scheduler, mode: float = 0.6, mode_std: float = 0.1):
    """The exact denoiser for data whose every entry is +-mode (equal odds) plus N(0, mode_std^2),
    predicting what the scheduler expects (the clean sample or the noise)."""

    def denoise_fn(x_t, t, condition, drop):
        alpha_bar = scheduler.alphas_cumprod[t].reshape(-1, 1, 1)
        variance = alpha_bar * mode_std**2 + 1 - alpha_bar
        centres = (-mode, mode)
        weights = torch.softmax(torch.stack([-((x_t - alpha_bar.sqrt() * c) ** 2) / (2 * variance) for c in centres]), dim=0)
        x0 = sum(w * (c + alpha_bar.sqrt() * mode_std**2 * (x_t - alpha_bar.sqrt() * c) / variance) for w, c in zip(weights, centres, strict=True))
        if scheduler.config.prediction_type == "sample":
            return x0
        return (x_t - alpha_bar.sqrt() * x0) / (1 - alpha_bar).sqrt()

    return denoise_fn


def test_decision_diffusers_low_temperature_concentrates_plans_on_the_modes_at_20_steps():
    # Ajay et al. scale DDPM's noise by 0.5 at every step. With DDIM eta=0 only the initial noise
    # was scaled, which left more samples between the modes, not fewer. With eta=1 it concentrates
    # them at 20 steps; at the default 5 it does not (the closed loop did not tell 5 from 20 steps:
    # README, Results), so this checks the sampler at 20.
    from lerobot_diffuser.policies.common.sampler import make_noise_scheduler
    from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import DecisionDiffuserConfig

    config = DecisionDiffuserConfig()
    scheduler = make_noise_scheduler(config)

    def draw(temperature):
        out = sample(
            _two_mode_denoiser(scheduler), scheduler, {"c": torch.zeros(1, 1)}, (H, D), batch_size=1,
            num_inference_steps=20, num_candidates=256, temperature=temperature,
            eta=config.ddim_eta, generator=torch.Generator().manual_seed(0),
        )
        distance_to_mode = (out.abs() - 0.6).abs().mean()
        between_modes = (out.abs() < 0.3).float().mean()
        return distance_to_mode, between_modes

    (cold_distance, cold_between), (warm_distance, warm_between) = draw(config.sampling_temperature), draw(1.0)
    assert config.sampling_temperature < 1.0
    assert cold_distance < 0.85 * warm_distance
    assert cold_between <= warm_between + 0.002


def test_the_planners_first_reverse_step_starts_from_pure_noise():
    # diffusers' default "leading" spacing visits 90, 80, ..., 0 of 100: pure noise handed to the
    # model as t = 90. The planners' schedulers visit 99, ..., 9, as the papers' DDPM starts at T - 1.
    from lerobot_diffuser.policies.common.sampler import make_noise_scheduler
    from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import DecisionDiffuserConfig
    from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig

    for config in (DiffuserConfig(), DecisionDiffuserConfig(), DiffuserConfig(noise_scheduler_type="DDPM")):
        scheduler = make_noise_scheduler(config)
        seen = []

        def denoise_fn(x_t, t, condition, drop):
            seen.append(int(t[0]))
            return torch.zeros_like(x_t)

        sample(denoise_fn, scheduler, {"c": torch.zeros(1, 1)}, (H, D), batch_size=1, num_inference_steps=config.num_inference_steps)
        assert seen[0] == config.num_train_timesteps - 1, (config.noise_scheduler_type, seen)
        assert scheduler.alphas_cumprod[seen[0]] < 1e-5  # no signal left: the initial draw is what it should be
        assert len(seen) == config.num_inference_steps and seen == sorted(seen, reverse=True)


def test_composed_guidance_adds_what_each_condition_asks_for():
    """Two conditions on Gaussian data N(mu, 0.3^2): "A" moves channel 0's mean to +0.5, "B" moves
    channel 1's to -0.4. With the exact denoisers, eps_u + (eps_A - eps_u) + (eps_B - eps_u) is the
    denoiser of N(mu_A + mu_B, 0.3^2): samples asked for both land on both (Ajay et al. sec. 3.3)."""
    scheduler = DDIMScheduler(num_train_timesteps=100, beta_schedule="squaredcos_cap_v2", clip_sample=False,
                              timestep_spacing="trailing", prediction_type="epsilon")
    shift = torch.tensor([[0.5, 0.0], [0.0, -0.4]])  # condition i's mean
    std = 0.3

    def denoise_fn(x_t, t, condition, drop):
        assert drop.shape == (x_t.shape[0], 2)
        mean = ((~drop).float() @ shift)[:, None, :]  # the conditions a row keeps, each adding its shift
        alpha_bar = scheduler.alphas_cumprod[t].reshape(-1, 1, 1)
        return (1 - alpha_bar).sqrt() * (x_t - alpha_bar.sqrt() * mean) / (alpha_bar * std**2 + 1 - alpha_bar)

    def draw(weights):
        out = sample(denoise_fn, scheduler, {"c": torch.zeros(1, 1)}, (4, 2), batch_size=1, num_inference_steps=20,
                     num_candidates=512, guidance_weight=weights, eta=1.0, generator=torch.Generator().manual_seed(0))
        return out.reshape(-1, 2)

    both, only_a, neither = draw([1.0, 1.0]), draw([1.0, 0.0]), draw([0.0, 0.0])
    torch.testing.assert_close(both.mean(0), torch.tensor([0.5, -0.4]), atol=0.03, rtol=0)
    torch.testing.assert_close(only_a.mean(0), torch.tensor([0.5, 0.0]), atol=0.03, rtol=0)
    torch.testing.assert_close(neither.mean(0), torch.tensor([0.0, 0.0]), atol=0.03, rtol=0)
    # The composition moves the samples and keeps their spread (20 DDIM steps draw it a little narrow).
    torch.testing.assert_close(both.std(0), neither.std(0), atol=0.01, rtol=0)


def test_decision_diffusers_shipped_sampler_on_the_two_mode_problem():
    """The shipped default (5 DDIM steps, eta 1, temperature 0.5) is coarse on the two-mode problem:
    about a quarter of the samples land between the modes (0.27; 20 steps: 0.002). It stays the
    default because the closed loop on the validation panel did not tell it from 10 or 20 steps, or
    from temperature 1 (docs/RESULTS.md), at a half to a quarter of the planning time. This pins
    what the default does, so that a change to it or to the sampler shows here."""
    from lerobot_diffuser.policies.common.sampler import make_noise_scheduler
    from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import DecisionDiffuserConfig

    config = DecisionDiffuserConfig()
    assert (config.num_inference_steps, config.ddim_eta, config.sampling_temperature) == (5, 1.0, 0.5)
    scheduler = make_noise_scheduler(config)

    def between_modes(steps):
        out = sample(
            _two_mode_denoiser(scheduler), scheduler, {"c": torch.zeros(1, 1)}, (H, D), batch_size=1,
            num_inference_steps=steps, num_candidates=256, temperature=config.sampling_temperature,
            eta=config.ddim_eta, generator=torch.Generator().manual_seed(0),
        )
        return float((out.abs() < 0.3).float().mean())

    shipped, fine = between_modes(config.num_inference_steps), between_modes(20)
    assert 0.15 < shipped < 0.35 and fine < 0.01
