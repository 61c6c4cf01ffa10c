"""Warm-started replanning: the previous plan, shifted and re-noised, denoised over the schedule's tail."""

import pytest
import torch
from diffusers.schedulers.scheduling_ddim import DDIMScheduler
from diffusers.schedulers.scheduling_ddpm import DDPMScheduler
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.utils.constants import ACTION, OBS_STATE
from policy_helpers import make_config

from lerobot_diffuser.policies.common.sampler import make_noise_scheduler, sample
from lerobot_diffuser.policies.decision_diffuser import modeling_decision_diffuser
from lerobot_diffuser.policies.diffuser import modeling_diffuser

H, D = 8, 3
ENV_STATE = "observation.environment_state"


def _ddim():
    return DDIMScheduler(
        num_train_timesteps=100, beta_schedule="squaredcos_cap_v2", clip_sample=False, timestep_spacing="trailing"
    )


def _ddpm():
    return DDPMScheduler(
        num_train_timesteps=100, beta_schedule="squaredcos_cap_v2", clip_sample=False, timestep_spacing="trailing"
    )


def _gaussian_denoiser(scheduler, seen=None):
    """The exact epsilon predictor for data ~ N(0, I); `seen` collects (t, x_t) of every call."""

    def denoise_fn(x_t, t, condition, drop):
        if seen is not None:
            seen.append((int(t[0]), x_t.clone()))
        alpha_bar = scheduler.alphas_cumprod[t].reshape(-1, 1, 1)
        return (x_t - alpha_bar * x_t) / (1 - alpha_bar).sqrt()

    return denoise_fn


def _mask_step0(batch_size, value=0.37):
    mask = torch.zeros(batch_size, H, D, dtype=torch.bool)
    mask[:, 0] = True
    return mask, torch.full((batch_size, H, D), value)


def test_few_step_schedule_starts_from_pure_noise():
    for steps in (4, 10):
        scheduler = make_noise_scheduler(make_config("diffuser", num_inference_steps=steps))
        scheduler.set_timesteps(steps)
        assert int(scheduler.timesteps[0]) == 99  # num_train_timesteps - 1: the model's pure-noise end


@pytest.mark.parametrize("make_scheduler", [_ddim, _ddpm])
def test_warm_start_keeps_the_shape_and_the_inpainting_and_candidates_differ(make_scheduler):
    scheduler = make_scheduler()
    mask, values = _mask_step0(2)
    out = sample(
        _gaussian_denoiser(scheduler),
        scheduler,
        {"c": torch.zeros(2, 1)},
        (H, D),
        batch_size=2,
        num_inference_steps=10,
        num_candidates=4,
        inpaint_mask=mask,
        inpaint_values=values,
        init_trajectory=torch.randn(2, H, D),
        warm_start_timestep=39,
    )
    assert out.shape == (2, 4, H, D)
    assert torch.all(out[:, :, 0] == 0.37)
    assert not torch.allclose(out[0, 0], out[0, 1])  # fresh noise per candidate


@pytest.mark.parametrize("make_scheduler", [_ddim, _ddpm])
def test_renoising_to_the_first_step_equals_a_cold_start(make_scheduler):
    scheduler = make_scheduler()
    mask, values = _mask_step0(1)
    noise = torch.randn(3, H, D)
    common = {
        "batch_size": 1,
        "num_inference_steps": 10,
        "num_candidates": 3,
        "inpaint_mask": mask,
        "inpaint_values": values,
        "temperature": 0.5,
        "noise": noise,
    }
    cold = sample(
        _gaussian_denoiser(scheduler), scheduler, {}, (H, D), generator=torch.Generator().manual_seed(0), **common
    )
    warm = sample(
        _gaussian_denoiser(scheduler),
        scheduler,
        {},
        (H, D),
        generator=torch.Generator().manual_seed(0),
        init_trajectory=torch.randn(1, H, D),
        warm_start_timestep=99,
        **common,
    )
    torch.testing.assert_close(warm, cold, rtol=0, atol=0)


def test_warm_start_denoises_the_renoised_plan_over_the_schedules_tail():
    scheduler = _ddim()
    mask, values = _mask_step0(1)
    init, noise, seen = torch.randn(1, H, D), torch.randn(2, H, D), []
    sample(
        _gaussian_denoiser(scheduler, seen),
        scheduler,
        {},
        (H, D),
        batch_size=1,
        num_inference_steps=10,
        num_candidates=2,
        inpaint_mask=mask,
        inpaint_values=values,
        temperature=0.5,
        noise=noise,
        init_trajectory=init,
        warm_start_timestep=40,
    )
    assert [t for t, _ in seen] == [39, 29, 19, 9]  # the cold schedule's steps at or below 40
    alpha_bar = scheduler.alphas_cumprod[39]
    expected = alpha_bar.sqrt() * init + (1 - alpha_bar).sqrt() * 0.5 * noise
    expected[:, 0] = 0.37
    torch.testing.assert_close(seen[0][1], expected)


def test_warm_start_stays_near_the_previous_plan():
    scheduler = _ddim()
    generator = torch.Generator().manual_seed(0)
    init = torch.randn(1, H, D, generator=generator)
    common = {"batch_size": 1, "num_inference_steps": 10, "num_candidates": 64, "generator": generator}
    cold = sample(_gaussian_denoiser(scheduler), scheduler, {}, (H, D), **common)
    warm = sample(
        _gaussian_denoiser(scheduler), scheduler, {}, (H, D), init_trajectory=init, warm_start_timestep=39, **common
    )

    def correlation_with_init(plans):
        return torch.corrcoef(torch.stack([plans.flatten(), init.expand_as(plans[0]).flatten()]))[0, 1]

    # sqrt(abar_39) = 0.80 of the plan survives the re-noising: correlation ~0.8; a cold start's ~0.
    assert correlation_with_init(warm) > 0.6 and correlation_with_init(cold).abs() < 0.2
    assert warm.std(dim=1).mean() > 0.3  # still a distribution (noise std 0.59), not the previous plan copied


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"warm_start_timestep": 99}, r"warm_start_timestep=99 must be in \[9, 99\).*cold start"),
        ({"warm_start_timestep": 5}, "leaves no step"),
        ({"num_inference_steps": 1}, "at least 2"),
    ],
)
def test_warm_start_times_outside_the_schedule_are_rejected(overrides, message):
    with pytest.raises(ValueError, match=message):
        make_config("diffuser", warm_start=True, **overrides)
    make_config("diffuser", **overrides)  # only checked when warm starts are on


def _policy(policy_type, **overrides):
    config = make_config(policy_type, **overrides)
    config.input_features = {
        OBS_STATE: PolicyFeature(type=FeatureType.STATE, shape=(2,)),
        ENV_STATE: PolicyFeature(type=FeatureType.ENV, shape=(4,)),
        "observation.return_to_go": PolicyFeature(type=FeatureType.STATE, shape=(1,)),
        "observation.episode_return": PolicyFeature(type=FeatureType.STATE, shape=(1,)),
    }
    config.output_features = {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(2,))}
    stats = {key: {"min": -torch.ones(2), "max": torch.ones(2)} for key in (OBS_STATE, ACTION)}
    stats[ENV_STATE] = {"min": -torch.ones(4), "max": torch.ones(4)}
    policy_class = {
        "diffuser": modeling_diffuser.DiffuserPolicy,
        "decision_diffuser": modeling_decision_diffuser.DecisionDiffuserPolicy,
    }
    policy = policy_class[policy_type](config, dataset_stats=stats)
    return policy.eval()


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_plan_record_says_which_plans_were_warm_started(policy_type, monkeypatch):
    module = {"diffuser": modeling_diffuser, "decision_diffuser": modeling_decision_diffuser}[policy_type]
    inits = []

    def spy(*args, **kwargs):
        inits.append(kwargs["init_trajectory"])
        return sample(*args, **kwargs)

    monkeypatch.setattr(module, "sample", spy)
    # No state filter (Decision Diffuser's default has one), so that step 0 is the observation itself.
    policy = _policy(policy_type, warm_start=True, num_candidates=3, state_filter_gain=None)
    observation = {OBS_STATE: torch.rand(2, 2) - 0.5, ENV_STATE: torch.rand(2, 4) - 0.5}
    flags, previous = [], None
    for step in range(12):  # three plans, n_action_steps = 4
        policy.select_action(dict(observation))
        if step % 4 == 0:
            flags.append(policy.last_plan.warm_started)
            if previous is not None:  # the previous chosen plan, moved on by the 4 executed steps
                expected = torch.cat([previous[:, 4:], previous[:, -1:].expand(-1, 4, -1)], dim=1)
                torch.testing.assert_close(inits[-1], expected)
            previous = policy._chosen_trajectory
            record = policy.last_plan
            torch.testing.assert_close(  # step 0 of every candidate is still the current state
                torch.as_tensor(record.candidate_states[:, :, 0, :2]), observation[OBS_STATE][:, None].expand(-1, 3, -1)
            )
    assert flags == [False, True, True] and inits[0] is None
    policy.reset()
    policy.select_action(dict(observation))
    assert not policy.last_plan.warm_started and inits[-1] is None


def test_a_warm_start_into_a_batch_of_another_size_asks_for_reset():
    policy = _policy("diffuser", warm_start=True)
    policy.predict_action_chunk({OBS_STATE: torch.zeros(2, 2), ENV_STATE: torch.zeros(2, 4)})
    policy.last_plan.executed_steps = 4  # as after select_action ran the chunk
    with pytest.raises(ValueError, match=r"its 2 environments, but this batch has 1; call policy.reset\(\)"):
        policy.predict_action_chunk({OBS_STATE: torch.zeros(1, 2), ENV_STATE: torch.zeros(1, 4)})


def _replans(policy, steps: int = 9) -> list[bool]:
    """Whether each plan of `steps` control steps was warm-started (TINY: a plan every 4 steps)."""
    observation = {OBS_STATE: torch.zeros(1, 2), ENV_STATE: torch.zeros(1, 4)}
    flags = []
    for _ in range(steps):
        before = policy.last_plan
        policy.select_action(dict(observation))
        if policy.last_plan is not before:
            flags.append(policy.last_plan.warm_started)
    return flags


def test_diffuser_warm_starts_by_default_where_its_schedule_allows():
    policy = _policy("diffuser")
    assert policy.config.warm_start is None and policy.config.warm_start_enabled
    assert _replans(policy) == [False, True, True]  # the first plan after reset() is cold
    two_steps = _policy("diffuser", num_inference_steps=2)  # trailing: t = 99, 49, none below 39
    assert not two_steps.config.warm_start_enabled and _replans(two_steps) == [False, False, False]


def test_a_chunk_no_step_of_which_ran_is_not_continued():
    """predict_action_chunk alone (no select_action) plans cold each time: nothing says how far the
    caller got along the previous chunk."""
    policy = _policy("diffuser")
    observation = {OBS_STATE: torch.zeros(1, 2), ENV_STATE: torch.zeros(1, 4)}
    torch.manual_seed(0)
    first = policy.predict_action_chunk(observation)
    torch.manual_seed(0)
    assert torch.equal(policy.predict_action_chunk(observation), first) and not policy.last_plan.warm_started


def test_decision_diffuser_is_cold_by_default():
    policy = _policy("decision_diffuser")
    assert policy.config.warm_start is False and not policy.config.warm_start_enabled
    assert _replans(policy) == [False, False, False]


def test_after_the_hold_fallback_the_next_plan_is_cold():
    """The hold action ran, not the plan: there is no executed plan to continue."""
    from lerobot_diffuser.feasibility.config import FeasibilityConfig

    nowhere = FeasibilityConfig(workspace_low=[5.0, 5.0], workspace_high=[6.0, 6.0], workspace_dims=[0, 1],
                                fallback="hold", hold_action=[0.0, 0.0])
    policy = _policy("diffuser", warm_start=True, feasibility=nowhere)
    assert _replans(policy) == [False, False, False]
    assert policy.last_plan.status == ["fallback:hold"]
    policy = _policy("diffuser", warm_start=True)  # the same without the fallback: warm
    assert _replans(policy) == [False, True, True]


def test_replanning_builds_no_scheduler_to_decide_on_warm_start(monkeypatch):
    from lerobot_diffuser.policies.common import sampler

    policy = _policy("diffuser")
    _replans(policy, 1)
    built = []
    real = sampler._make_noise_scheduler
    monkeypatch.setattr(sampler, "_make_noise_scheduler", lambda *a, **k: built.append(a) or real(*a, **k))
    assert _replans(policy, 8) == [True, True]
    assert built == []


def test_a_filtered_state_blends_the_observation_with_the_previous_plans_prediction():
    """state_filter_gain=g: the inpainted current state is g x observed + (1 - g) x the state the
    previous plan predicted for now; the first plan after reset() starts from the observation."""
    policy = _policy("diffuser", state_filter_gain=0.25, warm_start=False)
    observation = {OBS_STATE: torch.full((1, 2), 0.5), ENV_STATE: torch.zeros(1, 4)}
    for _ in range(4):  # one plan, its four actions run
        policy.select_action(dict(observation))
    first = policy.last_plan
    torch.testing.assert_close(torch.as_tensor(first.candidate_states[0, 0, 0, :2]), torch.full((2,), 0.5))
    predicted = policy._chosen_states_normalised[0, 4, :2]
    policy.select_action(dict(observation))  # the second plan
    estimate = 0.25 * torch.full((2,), 0.5) + 0.75 * predicted
    expected = policy.units.unnormalize(OBS_STATE, estimate)
    torch.testing.assert_close(torch.as_tensor(policy.last_plan.candidate_states[0, 0, 0, :2]), expected.float())
    # The estimate replaces the reading in the history the next steps read; the step before keeps its own.
    torch.testing.assert_close(policy._queues[OBS_STATE][-1][0], estimate.float())
    torch.testing.assert_close(policy._queues[OBS_STATE][-2][0], torch.full((2,), 0.5))
    with pytest.raises(ValueError, match="state_filter_gain"):
        make_config("diffuser", state_filter_gain=0.0)
