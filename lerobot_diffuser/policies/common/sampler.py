"""One sampling entry point for both planners, over diffusers' DDPM and DDIM schedulers.

`sample(...)` takes the solver (a diffusers scheduler instance), the number of steps, the guidance
weights and the temperature as arguments, so that comparing DDPM with DDIM, or w=1.2 with w=2.0,
is an argument and not a code path (see STYLE.md, CleanDiffuser). It supports:

- an inpainting mask (Diffuser's `apply_conditioning`: the current state at step 0, a goal at the
  last step), applied to the initial noise and after every reverse step with the clean values;
- classifier-free guidance (Decision Diffuser, Ajay et al. 2022, eq. 3):
  eps = eps_uncond + w * (eps_cond - eps_uncond), with both branches in one batched forward; and
  its composition over K conditions (Ajay et al. 2022, sec. 3.3, after Liu et al. 2022):
  eps = eps_uncond + sum_i w_i * (eps_i - eps_uncond), where eps_i keeps condition i alone, K + 1
  branches in one forward;
- gradient guidance from a value function (Diffuser, Janner et al. 2022, sec. 3.2 / `n_step_guided_p_sample`):
  before each reverse step, `n_guide_steps` ascent steps x <- x + guide_scale * var * grad J(x, t),
  where var is the variance of the reverse step actually taken (t -> t - k for a solver that strides
  k training steps, as DDIM with 10 of 100 does; the reference's DDPM takes k = 1), and none on the
  last `t_stopgrad` sampling steps;
- a sampling temperature that scales the initial noise and the noise injected by stochastic steps
  (Decision Diffuser samples with 0.5);
- N candidates per batch element drawn in one batch: the conditioning is expanded once, not once per step;
- a warm start from a previous plan (Ajay et al. 2022 report 20 warm-started steps against 100):
  the plan is re-noised to an intermediate time of the solver's own schedule and only the remaining
  reverse steps run, so DDIM's fixed stride and DDPM's posterior stay those of the cold schedule.

The denoiser is a callable `denoise_fn(x_t, t, condition, drop_condition) -> model_output` where
`condition` is a dict of tensors with a leading batch dimension (already expanded to B * N) that the
caller computed once per plan, and `drop_condition` is a bool tensor saying which rows must ignore
the classifier-free condition: (batch,) for one condition, (batch, K) per condition when composing.
"""

import functools
from collections.abc import Callable

import torch
from diffusers.schedulers.scheduling_ddim import DDIMScheduler
from diffusers.schedulers.scheduling_ddpm import DDPMScheduler
from torch import Tensor

from lerobot_diffuser.compat.lerobot_internals import make_noise_scheduler as _make_noise_scheduler

DenoiseFn = Callable[[Tensor, Tensor, dict[str, Tensor], Tensor], Tensor]
ValueFn = Callable[[Tensor, Tensor, dict[str, Tensor]], Tensor]


def expand_for_candidates(condition: dict[str, Tensor], num_candidates: int) -> dict[str, Tensor]:
    """Repeat every conditioning tensor so that row b*N + n is candidate n of batch element b."""
    if num_candidates == 1:
        return condition
    return {key: value.repeat_interleave(num_candidates, dim=0) for key, value in condition.items()}


def apply_inpainting(sample: Tensor, inpaint_mask: Tensor | None, inpaint_values: Tensor | None) -> Tensor:
    if inpaint_mask is None:
        return sample
    return torch.where(inpaint_mask, inpaint_values, sample)


def make_noise_scheduler(config) -> DDPMScheduler | DDIMScheduler:
    """diffusers' DDPM or DDIM scheduler from a planner config, through LeRobot's own factory.

    `timestep_spacing="trailing"` by default: with diffusers' "leading", 10 DDIM steps over 100
    visit t = 90, 80, ..., 0, so the first step hands the model pure noise labelled t = 90 (where
    the forward process still keeps sqrt(abar) = 0.14 of the signal) and no step starts at the
    pure-noise end the model was trained on; "trailing" visits 99, 89, ..., 9 (Lin et al. 2024,
    "Common Diffusion Noise Schedules and Sample Steps are Flawed").
    """
    return _make_noise_scheduler(
        config.noise_scheduler_type,
        num_train_timesteps=config.num_train_timesteps,
        beta_start=config.beta_start,
        beta_end=config.beta_end,
        beta_schedule=config.beta_schedule,
        clip_sample=config.clip_sample,
        clip_sample_range=config.clip_sample_range,
        prediction_type=config.prediction_type,
        timestep_spacing=config.timestep_spacing,
    )


@functools.lru_cache(maxsize=64)
def reverse_timesteps(scheduler_type: str, num_train_timesteps: int, num_inference_steps: int, timestep_spacing: str) -> tuple[int, ...]:
    """The training timesteps a plan's reverse steps visit (first = noisiest), for a schedule.

    Which timesteps the steps visit depends on these four settings only (not on the betas);
    the DDIM / DDPM grids are diffusers' own `set_timesteps`."""
    scheduler = _make_noise_scheduler(
        scheduler_type, num_train_timesteps=num_train_timesteps, timestep_spacing=timestep_spacing
    )
    scheduler.set_timesteps(num_inference_steps)
    return tuple(int(t) for t in scheduler.timesteps)


def noised_for_training(
    scheduler: DDPMScheduler | DDIMScheduler, clean: Tensor, inpaint_mask: Tensor, inpaint_values: Tensor
) -> tuple[Tensor, Tensor, Tensor]:
    """The forward process for one training batch: (x_t with the inpainted entries clean, eps, t).

    The denoiser sees the conditioning entries clean in training exactly as `sample` gives them.
    """
    noise = torch.randn_like(clean)
    timesteps = torch.randint(0, scheduler.config.num_train_timesteps, (clean.shape[0],), device=clean.device)
    noisy = apply_inpainting(scheduler.add_noise(clean, noise, timesteps), inpaint_mask, inpaint_values)
    return noisy, noise, timesteps


def previous_timestep(scheduler: DDPMScheduler | DDIMScheduler, timestep: int) -> int:
    """The training timestep the solver's reverse step from `timestep` lands on (-1 past the end)."""
    if isinstance(scheduler, DDIMScheduler):
        return timestep - scheduler.config.num_train_timesteps // scheduler.num_inference_steps
    return int(scheduler.previous_timestep(timestep))


def step_variance(scheduler: DDPMScheduler | DDIMScheduler, timestep: int) -> float:
    """Variance of the reverse step actually taken, t -> t' = previous_timestep(t): the posterior
    q(x_t' | x_t, x_0) (Ho et al. 2020, eq. 7, over the strided step; DDIM's sigma^2 at eta = 1),
    (1 - abar_t') / (1 - abar_t) * (1 - abar_t / abar_t'). For the reference's one-train-step DDPM
    this is its beta~_t; a DDIM step over 10 of 100 cosine-schedule steps has 2.5-6 times that.
    """
    prev = previous_timestep(scheduler, timestep)
    alpha_bar_t = scheduler.alphas_cumprod[timestep]
    final = scheduler.final_alpha_cumprod if isinstance(scheduler, DDIMScheduler) else scheduler.one
    alpha_bar_prev = scheduler.alphas_cumprod[prev] if prev >= 0 else final
    return float((1 - alpha_bar_prev) / (1 - alpha_bar_t) * (1 - alpha_bar_t / alpha_bar_prev))


def _ddpm_step_with_temperature(
    scheduler: DDPMScheduler, model_output: Tensor, timestep: int, sample: Tensor, temperature: float, generator
) -> Tensor:
    """A DDPM reverse step whose injected noise is scaled by `temperature`.

    diffusers' DDPMScheduler.step draws its own noise and has no `variance_noise` argument, so we
    take its `pred_original_sample` and recompute the posterior mean (Ho et al. 2020, eq. 7) to
    rescale the stochastic part: x_{t-1} = mu + temperature * (x_{t-1}^{diffusers} - mu).
    """
    out = scheduler.step(model_output, timestep, sample, generator=generator)
    if temperature == 1.0 or timestep == 0:
        return out.prev_sample
    prev_t = int(scheduler.previous_timestep(timestep))
    alpha_bar_t = scheduler.alphas_cumprod[timestep]
    alpha_bar_prev = scheduler.alphas_cumprod[prev_t] if prev_t >= 0 else scheduler.one
    current_alpha_t = alpha_bar_t / alpha_bar_prev
    current_beta_t = 1 - current_alpha_t
    mean = (alpha_bar_prev.sqrt() * current_beta_t / (1 - alpha_bar_t)) * out.pred_original_sample + (
        current_alpha_t.sqrt() * (1 - alpha_bar_prev) / (1 - alpha_bar_t)
    ) * sample
    return mean + temperature * (out.prev_sample - mean)


def sample(
    denoise_fn: DenoiseFn,
    scheduler: DDPMScheduler | DDIMScheduler,
    condition: dict[str, Tensor],
    trajectory_shape: tuple[int, int],
    *,
    batch_size: int,
    num_inference_steps: int,
    num_candidates: int = 1,
    inpaint_mask: Tensor | None = None,
    inpaint_values: Tensor | None = None,
    guidance_weight: float | None = None,
    value_fn: ValueFn | None = None,
    guide_scale: float = 0.0,
    n_guide_steps: int = 0,
    t_stopgrad: int = 0,
    scale_grad_by_std: bool = True,
    temperature: float = 1.0,
    eta: float = 0.0,
    generator: torch.Generator | None = None,
    noise: Tensor | None = None,
    init_trajectory: Tensor | None = None,
    warm_start_timestep: int | None = None,
) -> Tensor:
    """Draw `num_candidates` trajectories per batch element; returns (batch_size, num_candidates, *trajectory_shape).

    Args:
        trajectory_shape: (horizon, transition_dim) of one trajectory.
        inpaint_mask / inpaint_values: bool mask and clean values, shaped (batch_size, horizon, dim);
            broadcast over candidates.
        guidance_weight: classifier-free guidance weight w; None or 1.0 runs the conditional branch only.
            A sequence of K weights composes K conditions (one weight each; the denoiser then gets a
            (rows, K) drop mask, and the branches are: every condition dropped, then each alone).
        value_fn: J(x_t, t, condition) -> (batch,) value estimates, for gradient guidance.
        guide_scale: the ascent step on J per unit of step variance (`scale_grad_by_std`), in J's units.
        t_stopgrad: no guidance on the last `t_stopgrad` sampling (reverse) steps, as the reference's
            t < t_stopgrad where each of its sampling steps is one training step.
        temperature: scales the initial noise and any injected noise (DDPM, or DDIM with eta > 0).
        eta: DDIM's stochasticity (0 = deterministic DDIM); ignored by DDPM.
        noise: optional initial noise (batch_size * num_candidates, *trajectory_shape), before temperature.
        init_trajectory: a plan to warm-start from, (batch_size, *trajectory_shape), shared by the
            candidates (each gets its own noise). The reverse steps are the schedule's steps at or
            below `warm_start_timestep`; x starts as the plan noised to the first of them. When that
            is the schedule's first step (e.g. 99 of 100 with trailing spacing) x is the noise itself,
            as a cold start: the model treats that step as pure noise, and add_noise would keep
            sqrt(abar) of the plan there.
    """
    rows = batch_size * num_candidates
    device = next(iter(condition.values())).device if condition else torch.device("cpu")
    condition = expand_for_candidates(condition, num_candidates)
    if inpaint_mask is not None:
        inpaint_mask = inpaint_mask.repeat_interleave(num_candidates, dim=0)
        inpaint_values = inpaint_values.repeat_interleave(num_candidates, dim=0)

    if noise is None:
        noise = torch.randn((rows, *trajectory_shape), generator=generator, device=device)
    x = noise * temperature
    scheduler.set_timesteps(num_inference_steps)
    timesteps = scheduler.timesteps
    if init_trajectory is not None:
        if warm_start_timestep is None:
            raise ValueError("`init_trajectory` needs the `warm_start_timestep` to re-noise it to.")
        timesteps = timesteps[timesteps <= warm_start_timestep]
        if len(timesteps) == 0:
            raise ValueError(
                f"warm_start_timestep={warm_start_timestep} is below every reverse step of the schedule "
                f"{scheduler.timesteps.tolist()}; pass at least {int(scheduler.timesteps[-1])}."
            )
        if len(timesteps) < len(scheduler.timesteps):
            start = torch.full((rows,), int(timesteps[0]), dtype=torch.long, device=device)
            x = scheduler.add_noise(init_trajectory.repeat_interleave(num_candidates, dim=0), x, start)
    x = apply_inpainting(x, inpaint_mask, inpaint_values)

    weights = None if guidance_weight is None else (
        [float(guidance_weight)] if isinstance(guidance_weight, (int, float)) else [float(w) for w in guidance_weight]
    )
    composed = weights is not None and len(weights) > 1
    use_cfg = composed or (weights is not None and weights[0] != 1.0)
    branches = len(weights) + 1 if use_cfg else 1
    if use_cfg:
        # All branches in one forward. One condition: rows [0, rows) conditioned, [rows, 2 rows)
        # unconditioned. K conditions: block 0 drops every condition, block i keeps condition i alone.
        stacked_condition = {k: torch.cat([v] * branches) for k, v in condition.items()}
        if composed:
            k = len(weights)
            keep_alone = ~torch.eye(k, dtype=torch.bool, device=device)  # row i: drop all but i
            drop = torch.cat([torch.ones(rows, k, dtype=torch.bool, device=device),
                              *(keep_alone[i].expand(rows, k) for i in range(k))])
        else:
            drop = torch.cat([torch.zeros(rows, dtype=torch.bool), torch.ones(rows, dtype=torch.bool)]).to(device)
    keep = torch.zeros(rows, dtype=torch.bool, device=device)

    for step_index, t in enumerate(timesteps):
        timestep = int(t)
        t_batch = torch.full((rows,), timestep, dtype=torch.long, device=device)
        steps_left = len(timesteps) - 1 - step_index  # 0 on the last reverse step

        if value_fn is not None and guide_scale > 0 and n_guide_steps > 0 and steps_left >= t_stopgrad:
            grad_scale = guide_scale * (step_variance(scheduler, timestep) if scale_grad_by_std else 1.0)
            for _ in range(n_guide_steps):
                # lerobot-eval plans under torch.inference_mode(); the value gradient needs autograd,
                # and tensors made in inference mode must be cloned outside it before autograd sees them.
                with torch.inference_mode(False), torch.enable_grad():
                    x_req = x.clone().requires_grad_(True)
                    value = value_fn(x_req, t_batch.clone(), {k: v.clone() for k, v in condition.items()})
                    (grad,) = torch.autograd.grad(value.sum(), x_req)
                x = apply_inpainting(x + grad_scale * grad, inpaint_mask, inpaint_values)

        if use_cfg:
            out = denoise_fn(torch.cat([x] * branches), torch.cat([t_batch] * branches), stacked_condition, drop).chunk(branches)
            if composed:
                model_output = out[0] + sum(w * (branch - out[0]) for w, branch in zip(weights, out[1:], strict=True))
            else:
                model_output = out[1] + weights[0] * (out[0] - out[1])
        else:
            model_output = denoise_fn(x, t_batch, condition, keep)

        if isinstance(scheduler, DDIMScheduler):
            variance_noise = None
            if eta > 0:
                variance_noise = temperature * torch.randn(x.shape, generator=generator, device=device)
            x = scheduler.step(model_output, timestep, x, eta=eta, variance_noise=variance_noise).prev_sample
        else:
            x = _ddpm_step_with_temperature(scheduler, model_output, timestep, x, temperature, generator)
        x = apply_inpainting(x, inpaint_mask, inpaint_values)

    return x.reshape(batch_size, num_candidates, *trajectory_shape)
