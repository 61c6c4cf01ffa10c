"""The planners in-process: save/load round trip, determinism, fitting, the plan record, bad settings."""

import dataclasses

import numpy as np
import pytest
import torch
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.utils.constants import ACTION, OBS_STATE
from policy_helpers import current_observation, make_config, policy_and_batch

from lerobot_diffuser.policies.common.encoder import ObservationEncoder
from lerobot_diffuser.policies.common.policy import planned_states
from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import (
    DecisionDiffuserConfig,
)
from lerobot_diffuser.policies.decision_diffuser.modeling_decision_diffuser import (
    DecisionDiffuserPolicy,
)
from lerobot_diffuser.policies.diffuser.modeling_diffuser import DiffuserPolicy

POLICY_CLASSES = {"diffuser": DiffuserPolicy, "decision_diffuser": DecisionDiffuserPolicy}


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_save_load_round_trip_gives_same_parameters_and_actions(policy_type, pusht_image_dataset, tmp_path):
    policy, batch, *_ = policy_and_batch(policy_type, pusht_image_dataset)
    policy.eval()
    policy.save_pretrained(tmp_path)
    reloaded = POLICY_CLASSES[policy_type].from_pretrained(tmp_path)
    reloaded.eval()
    original_state, reloaded_state = policy.state_dict(), reloaded.state_dict()
    assert original_state.keys() == reloaded_state.keys()
    assert all(torch.equal(original_state[k], reloaded_state[k]) for k in original_state)

    observation = current_observation(batch)
    torch.manual_seed(7)
    first = policy.predict_action_chunk(observation)
    torch.manual_seed(7)
    second = reloaded.predict_action_chunk(observation)
    assert first.shape == (8, 4, 2)
    assert torch.equal(first, second)
    torch.manual_seed(8)
    assert not torch.equal(first, reloaded.predict_action_chunk(observation))


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_loss_decreases_on_a_tiny_dataset(policy_type, pusht_state_dataset):
    policy, batch, *_ = policy_and_batch(policy_type, pusht_state_dataset, batch_size=16)
    optimizer = torch.optim.Adam(policy.get_optim_params(), lr=3e-3)

    def evaluation_loss():
        torch.manual_seed(0)  # same noise and timesteps every time
        with torch.no_grad():
            return policy.forward(batch)[0].item()

    before = evaluation_loss()
    policy.train()
    for _ in range(120):
        loss, _ = policy.forward(batch)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    policy.eval()
    assert evaluation_loss() < 0.8 * before


def test_select_action_replans_every_n_action_steps(pusht_state_dataset):
    policy, batch, *_ = policy_and_batch("diffuser", pusht_state_dataset, batch_size=2)
    policy.eval()
    observation = current_observation(batch)
    plans = []
    for _ in range(8):
        action = policy.select_action(dict(observation))
        assert action.shape == (2, 2)
        if not plans or policy.last_plan is not plans[-1]:
            plans.append(policy.last_plan)
    assert len(plans) == 2  # 8 steps / n_action_steps 4


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_plan_record_holds_all_candidates_in_physical_units(policy_type, pusht_state_dataset):
    policy, batch, _, postprocessor, dataset = policy_and_batch(policy_type, pusht_state_dataset, num_candidates=5)
    policy.eval()
    observation = current_observation(batch)
    chunk = policy.predict_action_chunk(observation)
    record = policy.last_plan
    planned_horizon = 8 if policy_type == "diffuser" else 7
    assert record.candidate_actions.shape == (8, 5, planned_horizon, 2)
    assert record.candidate_states.shape == (8, 5, 8, 2 + 16)
    assert record.state_keys == [(OBS_STATE, 2), ("observation.environment_state", 16)]
    # Step 0 of every candidate is the current state (inpainted), in the dataset's own units (pixels).
    raw_state = torch.stack([dataset[i][OBS_STATE][1] for i in range(8)]).numpy()
    np.testing.assert_allclose(record.candidate_states[:, :, 0, :2], raw_state[:, None].repeat(5, 1), atol=1e-3)
    np.testing.assert_allclose(record.observation[OBS_STATE], raw_state, atol=1e-3)
    # The executed actions are the chosen candidate's first n_action_steps, and match what the
    # postprocessor sends to the env.
    rows = np.arange(8)
    np.testing.assert_allclose(record.executed_actions, record.candidate_actions[rows, record.chosen_index, :4], atol=1e-4)
    np.testing.assert_allclose(postprocessor(chunk).numpy(), record.executed_actions, atol=1e-3)
    assert set(record.timings_ms) == {"encode", "denoise", "filter", "total"}
    if policy_type == "diffuser":  # value head trained on the dataset's returns-to-go ranks candidates
        assert record.scores.shape == (8, 5)
        np.testing.assert_array_equal(record.chosen_index, record.scores.argmax(axis=1))
    else:
        assert record.conditioning["target_return"] == 1.0


def test_diffuser_draws_and_ranks_16_candidates_by_default_when_its_value_head_is_trained(pusht_state_dataset):
    ranked, batch, *_ = policy_and_batch("diffuser", pusht_state_dataset)
    assert ranked.config.train_value and ranked.config.num_candidates == 16
    record = ranked.eval().plan(current_observation(batch))
    assert record.scores.shape == (8, 16)
    np.testing.assert_array_equal(record.chosen_index, record.scores.argmax(axis=1))
    unranked, *_ = policy_and_batch("diffuser", pusht_state_dataset, train_value=False)
    assert unranked.config.num_candidates == 1  # nothing to rank by
    explicit, *_ = policy_and_batch("diffuser", pusht_state_dataset, num_candidates=3)
    assert explicit.config.num_candidates == 3


def test_diffuser_goal_is_inpainted_at_the_last_step(pusht_state_dataset):
    # Goal: the block position (environment_state dims 2, 3 in pusht's keypoint layout are not the
    # block centre, but any observation key of matching size serves to check the mechanism).
    policy, batch, *_ = policy_and_batch(
        "diffuser", pusht_state_dataset, goal_feature=OBS_STATE, goal_state_dims=[2, 3], num_candidates=2
    )
    policy.eval()
    policy.predict_action_chunk(current_observation(batch))
    record = policy.last_plan
    np.testing.assert_allclose(
        record.candidate_states[:, :, -1, 2:4], record.observation[OBS_STATE][:, None].repeat(2, 1), atol=1e-3
    )


def test_encoder_takes_cameras_of_different_sizes():
    config = make_config("diffuser")
    config.input_features = {
        OBS_STATE: PolicyFeature(type=FeatureType.STATE, shape=(3,)),
        "observation.images.front": PolicyFeature(type=FeatureType.VISUAL, shape=(3, 48, 64)),
        "observation.images.wrist": PolicyFeature(type=FeatureType.VISUAL, shape=(3, 32, 32)),
        "observation.images.side": PolicyFeature(type=FeatureType.VISUAL, shape=(3, 48, 64)),
    }
    config.output_features = {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(2,))}
    encoder = ObservationEncoder(config)
    assert len(encoder.rgb_encoders) == 2  # front and side share one backbone
    batch = {key: torch.rand(2, 2, *ft.shape) for key, ft in config.input_features.items()}
    assert encoder(batch).shape == (2, encoder.output_dim)
    assert encoder.output_dim == 2 * (3 + 3 * 2 * 8)


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"horizon": 10}, r"multiple of 2\*\*len\(down_dims\)"),
        ({"n_action_steps": 16}, "must be <= `horizon`"),
        ({"num_candidates": 0}, "num_candidates"),
    ],
)
def test_invalid_settings_are_rejected_with_the_fix(overrides, message):
    with pytest.raises(ValueError, match=message):
        make_config("diffuser", **overrides)


@pytest.mark.parametrize(
    ("dataset", "overrides", "expected"),
    [
        ("pusht_state_dataset", {"horizon": 16}, 2),  # no camera: replan every 2 steps
        ("pusht_image_dataset", {"horizon": 16}, 8),  # cameras: 8 steps per plan
        ("pusht_image_dataset", {"horizon": 8}, 7),  # capped at horizon - 1
        ("pusht_image_dataset", {"horizon": 16, "n_action_steps": 3}, 3),  # a value given is kept
    ],
)
def test_decision_diffusers_default_chunk_is_2_without_cameras_and_8_with(dataset, overrides, expected, request, tmp_path):
    assert DecisionDiffuserConfig().n_action_steps is None  # what `lerobot-train --policy.type=decision_diffuser` gets
    policy, *_ = policy_and_batch("decision_diffuser", request.getfixturevalue(dataset), **{"n_action_steps": None, **overrides})
    assert policy.config.n_action_steps == expected
    assert policy._queues[ACTION].maxlen == expected
    policy.save_pretrained(tmp_path)  # the checkpoint says what ran
    assert DecisionDiffuserPolicy.from_pretrained(tmp_path).config.n_action_steps == expected


@pytest.mark.parametrize(
    ("dataset", "overrides", "expected"),
    [
        ("pusht_state_dataset", {}, 3.0),  # no camera: the weight chosen on the state-based validation panel
        ("pusht_image_dataset", {}, 1.2),  # cameras: the weight every camera result ran at
        ("pusht_state_dataset", {"guidance_weight": 1.5}, 1.5),  # a value given is kept
    ],
)
def test_decision_diffusers_default_guidance_is_3_without_cameras_and_1_2_with(dataset, overrides, expected, request, tmp_path):
    assert DecisionDiffuserConfig().guidance_weight is None  # what `lerobot-train --policy.type=decision_diffuser` gets
    policy, batch, *_ = policy_and_batch("decision_diffuser", request.getfixturevalue(dataset), **{"guidance_weight": None, **overrides})
    assert policy.config.guidance_weight == expected and policy.config.weights == [expected]
    policy.eval()
    policy.predict_action_chunk(current_observation(batch))
    assert policy.last_plan.conditioning["guidance_weight"] == expected  # the plan says what it ran at
    policy.save_pretrained(tmp_path)  # and so does the checkpoint
    assert DecisionDiffuserPolicy.from_pretrained(tmp_path).config.guidance_weight == expected


def test_the_chunk_length_does_not_enter_training(pusht_image_dataset):
    """n_action_steps is a sampling setting: a checkpoint trained at one chunk length is the one
    trained at another, so a chunk length measured on one checkpoint is measured for its training."""
    short, batch, *_ = policy_and_batch("decision_diffuser", pusht_image_dataset, n_action_steps=2)
    long, long_batch, *_ = policy_and_batch("decision_diffuser", pusht_image_dataset, n_action_steps=7)
    long.load_state_dict(short.state_dict())
    assert batch.keys() == long_batch.keys()  # the same training windows
    assert all(torch.equal(batch[key], long_batch[key]) for key in batch if isinstance(batch[key], torch.Tensor))
    losses = []
    for policy in (short, long):
        torch.manual_seed(3)
        losses.append(policy.forward(batch)[0].item())
    assert losses[0] == losses[1]


def test_decision_diffuser_needs_a_state_to_derive_actions_from():
    with pytest.raises(ValueError, match="horizon - 1"):
        make_config("decision_diffuser", n_action_steps=8)


@pytest.mark.parametrize(
    ("features", "message"),
    [
        ({"observation.image": PolicyFeature(type=FeatureType.VISUAL, shape=(3, 96, 96))}, "observation.state"),
        (
            {
                OBS_STATE: PolicyFeature(type=FeatureType.STATE, shape=(2,)),
                "observation.image": PolicyFeature(type=FeatureType.VISUAL, shape=(3, 64, 64)),
            },
            "does not fit in camera",
        ),
    ],
)
def test_missing_or_mismatched_features_are_rejected(features, message):
    config = make_config("diffuser", crop_shape=(84, 84))
    config.input_features = features
    config.output_features = {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(2,))}
    with pytest.raises(ValueError, match=message):
        config.validate_features()


def test_feasibility_dims_outside_the_planned_state_are_rejected():
    from lerobot_diffuser.feasibility.config import FeasibilityConfig

    config = make_config("diffuser", feasibility=FeasibilityConfig(max_state_velocity=0.1))  # dims [0, 1, 2]
    config.input_features = {OBS_STATE: PolicyFeature(type=FeatureType.STATE, shape=(2,))}
    config.output_features = {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(2,))}
    with pytest.raises(ValueError, match=r"rate_state_dims=\[0, 1, 2\] indexes the planned state, which has 2 dims"):
        config.validate_features()


def test_train_value_without_returns_is_rejected():
    config = dataclasses.replace(make_config("diffuser"), train_value=True)
    config.input_features = {OBS_STATE: PolicyFeature(type=FeatureType.STATE, shape=(2,))}
    config.output_features = {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(2,))}
    with pytest.raises(ValueError, match="lerobot-diffuser-label-returns"):
        config.validate_features()


@pytest.mark.parametrize("solver", ["DDPM", "DDIM"])
def test_solver_and_temperature_are_flags_not_code_paths(solver, pusht_state_dataset):
    policy, batch, *_ = policy_and_batch(
        "decision_diffuser", pusht_state_dataset, noise_scheduler_type=solver, num_inference_steps=10,
        sampling_temperature=0.5, ddim_eta=0.5, num_candidates=3,
    )
    policy.eval()
    torch.manual_seed(0)
    chunk = policy.predict_action_chunk(current_observation(batch))
    assert chunk.shape == (8, 4, 2) and torch.isfinite(chunk).all()
    assert type(policy.model.noise_scheduler).__name__ == f"{solver}Scheduler"
    states = policy.last_plan.candidate_states
    assert not np.allclose(states[:, 0], states[:, 1])  # stochastic candidates differ


def test_guide_scale_is_in_raw_return_units_and_off_by_default(pusht_state_dataset, monkeypatch):
    from lerobot_diffuser.policies.diffuser import modeling_diffuser

    assert make_config("diffuser").guide_scale == 0.0
    policy, batch, *_ = policy_and_batch("diffuser", pusht_state_dataset, guide_scale=0.1)
    scale = policy.config.value_normalisation  # recorded from the labelled dataset at construction
    span = scale["raw_max"] - scale["raw_min"]
    assert span > 0
    seen = {}
    real_sample = modeling_diffuser.sample

    def spy(*args, **kwargs):
        seen.update(kwargs)
        return real_sample(*args, **kwargs)

    monkeypatch.setattr(modeling_diffuser, "sample", spy)
    policy.eval()
    policy.predict_action_chunk(current_observation(batch))
    # grad R = span * grad J for our J in [0, 1]: the paper's alpha per unit of raw return.
    assert seen["guide_scale"] == pytest.approx(0.1 * span) and seen["value_fn"] is not None
    assert policy.last_plan.conditioning["value_guidance"]


@pytest.mark.parametrize("gain", [None, 0.25])
def test_decision_diffuser_acts_from_the_observed_state_and_the_plans_next_state(gain, pusht_state_dataset):
    """a_j = f(observed s_j, planned s_{j+1}); with state_filter_gain g the observed s_j is
    g x observed + (1 - g) x the plan's s_j."""
    policy, batch, _, postprocessor, _ = policy_and_batch("decision_diffuser", pusht_state_dataset, batch_size=2,
                                                          state_filter_gain=gain)
    policy.eval()
    observation = current_observation(batch)
    torch.manual_seed(0)
    first = policy.select_action(dict(observation))
    record = policy.last_plan
    assert record.action_source == "inverse_dynamics_from_observed_state" and record.executed_steps == 1
    # At the planning step the observed state is the plan's (inpainted) step 0: the plan's own action.
    np.testing.assert_allclose(postprocessor(first).numpy(), record.candidate_actions[:, 0, 0], atol=1e-4)

    # The robot drifted off the plan: the next action is computed from where it is, not replayed.
    drifted = {**observation, OBS_STATE: observation[OBS_STATE] + 0.3}
    second = policy.select_action(dict(drifted))
    assert policy.last_plan is record and record.executed_steps == 2  # no replanning within the chunk
    model = policy.planning_model
    state_keys = (OBS_STATE, "observation.environment_state")
    # The drifted observation as the policy reads it (state-guarded, in planned-state units).
    raw_now = planned_states(policy.state_guard.apply({key: drifted[key][:, None] for key in state_keys})[0], policy.config)[:, -1]
    history = policy._history_batch(drifted)  # what the head read: the queues, the current step last
    states = planned_states(history, policy.config)[:, -1]
    planned_next = policy.units.map_blocks(
        record.state_keys, torch.as_tensor(record.candidate_states[:, 0, 2]), inverse=False
    )
    if gain is None:
        torch.testing.assert_close(states, raw_now)
    else:
        # The estimate, for the pair and the observation embedding alike, kept in the queue in place of the reading.
        planned_now = policy.units.map_blocks(record.state_keys, torch.as_tensor(record.candidate_states[:, 0, 1]), inverse=False)
        torch.testing.assert_close(states, gain * raw_now + (1 - gain) * planned_now, rtol=1e-4, atol=1e-4)
    expected = model.inverse_dynamics.act(states, planned_next, model.encode(history))
    torch.testing.assert_close(second, expected, rtol=1e-4, atol=1e-4)
    open_loop = record.candidate_actions[:, 0, 1]
    assert not np.allclose(postprocessor(second).numpy(), open_loop, atol=1e-3)
    np.testing.assert_allclose(record.executed_actions[:, 1], postprocessor(second).numpy(), atol=1e-4)

    # The next planning step: the plan is drawn from this observation (from the estimate with the
    # filter), so the action sent is the new plan's own first action, f(its s_0, its s_1).
    chunk = policy.config.n_action_steps
    for _ in range(chunk - 2):
        policy.select_action(dict(drifted))
    third = policy.select_action(dict(drifted))
    replanned = policy.last_plan
    assert replanned is not record and replanned.executed_steps == 1
    np.testing.assert_allclose(postprocessor(third).numpy(), replanned.candidate_actions[:, 0, 0], atol=1e-4)

    def normalised(physical):
        return policy.units.map_blocks(record.state_keys, torch.as_tensor(physical), inverse=False)

    observed_now = raw_now
    if gain is not None:  # from the estimate: g x observed + (1 - g) x the last plan's forecast of this step
        observed_now = gain * observed_now + (1 - gain) * normalised(record.candidate_states[:, 0, chunk])
    torch.testing.assert_close(normalised(replanned.candidate_states[:, 0, 0]), observed_now, rtol=1e-4, atol=1e-4)
    # The plan's own actions: one per pair (s_t, s_t+1), so horizon - 1 of them.
    assert record.candidate_actions.shape[2] == policy.config.horizon - 1


def test_value_guidance_scale_comes_from_the_value_labels_own_record(pusht_state_dataset):
    """With the episode return as the value label, guide_scale converts by that label's span, not
    the return-to-go's (it used to stay unconverted, span 1, for any label but the return-to-go)."""
    from lerobot_diffuser.returns import load_return_metadata

    metadata = load_return_metadata(pusht_state_dataset)
    policy, *_ = policy_and_batch("diffuser", pusht_state_dataset, value_key="observation.episode_return")
    assert policy.config.value_normalisation == metadata["episode_return_normalisation"]
    assert policy.config.value_normalisation != metadata["normalisation"]


def test_a_value_head_width_the_group_norm_cannot_split_is_refused_in_one_sentence():
    with pytest.raises(ValueError, match=r"`value_hidden_dim` \(36\) must be even with value_hidden_dim / 2 a multiple of n_groups \(8\).*--policy.value_hidden_dim=32"):
        make_config("diffuser", value_hidden_dim=36)
    make_config("diffuser", value_hidden_dim=48)


def test_decision_diffuser_composes_several_conditions(pusht_state_dataset, tmp_path, monkeypatch):
    """Conditioned on the episode return and the episode's success together: one embedding and one
    dropout each, K + 1 U-Net branches a step, the weights and targets in the plan record; saved and
    reloaded it plans the same."""
    from lerobot_diffuser.policies.decision_diffuser import modeling_decision_diffuser
    from lerobot_diffuser.returns import EPISODE_RETURN_FEATURE, EPISODE_SUCCESS_FEATURE

    conditions = [EPISODE_RETURN_FEATURE, EPISODE_SUCCESS_FEATURE]
    policy, batch, *_ = policy_and_batch("decision_diffuser", pusht_state_dataset, conditions=conditions,
                                         condition_weights=[1.2, 2.0])
    assert set(conditions) <= set(policy.config.condition_features) and len(policy.model.condition_embeddings) == 2
    loss, _ = policy.forward(batch)
    assert torch.isfinite(loss)
    branches = []
    real_sample = modeling_decision_diffuser.sample

    def spy(denoise_fn, *args, **kwargs):
        def counting(x_t, t, condition, drop):
            branches.append(tuple(drop.shape))
            return denoise_fn(x_t, t, condition, drop)
        return real_sample(counting, *args, **kwargs)

    monkeypatch.setattr(modeling_decision_diffuser, "sample", spy)
    policy.eval()
    observation = current_observation(batch)
    torch.manual_seed(3)
    chunk = policy.predict_action_chunk(observation)
    assert branches and all(shape == (3 * 8, 2) for shape in branches)  # uncond + one per condition, batch 8
    assert policy.last_plan.conditioning["guidance_weights"] == {EPISODE_RETURN_FEATURE: 1.2, EPISODE_SUCCESS_FEATURE: 2.0}
    policy.save_pretrained(tmp_path)
    reloaded = DecisionDiffuserPolicy.from_pretrained(tmp_path).eval()
    torch.manual_seed(3)
    assert torch.equal(reloaded.predict_action_chunk(observation), chunk)

    with pytest.raises(Exception, match="condition_weights has 1 values for 2"):
        make_config("decision_diffuser", conditions=conditions, condition_weights=[1.0])
    with pytest.raises(Exception, match="observation.episode_no_contact"):
        policy_and_batch("decision_diffuser", pusht_state_dataset, conditions=[EPISODE_SUCCESS_FEATURE, "observation.episode_no_contact"])


def test_decision_diffusers_inverse_dynamics_can_follow_the_pair_alone(pusht_state_dataset):
    """inverse_dynamics_observation=false: the reference's f(s_t, s_{t+1}); the observation cannot
    change the action, only the planned next state can."""
    policy, batch, *_ = policy_and_batch("decision_diffuser", pusht_state_dataset, inverse_dynamics_observation=False)
    head = policy.model.inverse_dynamics
    assert head.global_cond_dim == 0 and head.mlp[0].in_features == 2 * policy.config.state_dim
    loss, info = policy.forward(batch)
    assert torch.isfinite(loss) and info["inverse_dynamics_loss"] > 0
    states = torch.randn(3, 4, policy.config.state_dim)
    torch.testing.assert_close(head(states, None), head(states, torch.randn(3, 99)))


def test_decision_diffusers_inverse_dynamics_can_train_from_a_perturbed_current_state(pusht_state_dataset):
    """inverse_dynamics_state_noise (the state's own units): the head learns to act from s_t and an
    observation embedding whose states carry one shared draw of noise (as a state estimate's error
    reaches both at inference); s_{t+k} stays the data's, and so does the embedding the U-Net is
    conditioned on."""
    policy, batch, *_ = policy_and_batch("decision_diffuser", pusht_state_dataset, inverse_dynamics_state_noise=5.0)
    model, config = policy.model, policy.config
    n_obs, state_dim = config.n_obs_steps, config.state_dim
    # Perturbing the states of an embedding is encoding the perturbed history (the states enter it as they are).
    noise = 0.05 * torch.randn(batch[OBS_STATE].shape[0], n_obs, state_dim)
    perturbed, start = dict(batch), 0
    for key, feature in config.planned_state_features.items():
        dim = feature.shape[0]
        perturbed[key] = batch[key].clone()
        perturbed[key][:, :n_obs] += noise[..., start : start + dim]
        start += dim
    torch.testing.assert_close(model.encoder.with_state_noise(model.encode(batch), noise), model.encode(perturbed))

    seen = []
    model.inverse_dynamics.mlp.register_forward_hook(lambda module, inputs, output: seen.append(inputs[0]))
    seen_by_unet = []
    model.unet.register_forward_hook(lambda module, args, kwargs, output: seen_by_unet.append(kwargs["global_cond"]), with_kwargs=True)
    loss, info = policy.forward(batch)
    assert torch.isfinite(loss) and info["inverse_dynamics_loss"] > 0
    pairs = seen[-1]  # (B, H - 1, 2 S + embedding)
    states = planned_states(batch, config)[:, n_obs - 1 :].to(pairs.dtype)
    # s_{t+1} as in the data; s_t off by noise of about the configured std.
    torch.testing.assert_close(pairs[..., state_dim : 2 * state_dim], states[:, 1:])
    offset = pairs[..., :state_dim] - states[:, :-1]
    # 5 units of the state's own (PushT: pixels) in each dim, normalised by that dim's range in the data.
    low, high = policy.units.stat(OBS_STATE, "min"), policy.units.stat(OBS_STATE, "max")
    ratio = offset[..., :2].flatten(0, 1) / (5.0 * 2 / (high - low))
    assert 0.7 < ratio.std().item() < 1.3
    # The embedding's current frame carries the same draw as the first pair's s_t.
    embedding = pairs[:, 0, 2 * state_dim :].reshape(pairs.shape[0], n_obs, -1)
    clean = model.encode(batch).reshape(pairs.shape[0], n_obs, -1)
    torch.testing.assert_close(embedding[:, -1, :state_dim] - clean[:, -1, :state_dim], offset[:, 0])
    # The U-Net's conditioning starts with the clean embedding.
    torch.testing.assert_close(seen_by_unet[-1][:, : model.encoder.output_dim], model.encode(batch))
    with pytest.raises(ValueError, match="inverse_dynamics_state_noise"):
        make_config("decision_diffuser", inverse_dynamics_state_noise=-0.1)


def test_decision_diffusers_inverse_dynamics_can_learn_at_its_own_rate(pusht_state_dataset):
    """inverse_dynamics_lr: LeRobot's optimiser preset gets two parameter groups, the head at its rate,
    everything else at optimizer_lr; together they are the model's parameters, each once; null = one group."""
    policy, batch, *_ = policy_and_batch("decision_diffuser", pusht_state_dataset, inverse_dynamics_lr=1e-3)
    optimizer = policy.config.get_optimizer_preset().build(policy.get_optim_params())
    rest, head = optimizer.param_groups
    assert (rest["lr"], head["lr"]) == (policy.config.optimizer_lr, 1e-3)
    assert {id(p) for p in head["params"]} == {id(p) for p in policy.model.inverse_dynamics.parameters()}
    grouped = [id(p) for group in optimizer.param_groups for p in group["params"]]
    assert sorted(grouped) == sorted(id(p) for p in policy.model.parameters())
    loss, _ = policy.forward(batch)
    loss.backward()
    optimizer.step()  # a real step with both groups
    shared, *_ = policy_and_batch("decision_diffuser", pusht_state_dataset, inverse_dynamics_lr=None)
    assert len(shared.config.get_optimizer_preset().build(shared.get_optim_params()).param_groups) == 1
    assert make_config("decision_diffuser").inverse_dynamics_lr == 1e-3  # the default since it was measured
    with pytest.raises(ValueError, match="inverse_dynamics_lr"):
        make_config("decision_diffuser", inverse_dynamics_lr=0.0)


def test_decision_diffusers_observed_state_actions_pass_the_plans_filters(pusht_state_dataset):
    """An action recomputed from the observed state that breaks an action bound is not sent: the
    plan's own action (which passed) runs, and the record says at which step."""
    from lerobot_diffuser.feasibility.config import FeasibilityConfig

    policy, batch, _, _, _ = policy_and_batch("decision_diffuser", pusht_state_dataset, batch_size=1,
                                              feasibility=FeasibilityConfig(action_bounds=True))
    policy.eval()
    observation = current_observation(batch)
    policy.select_action(dict(observation))  # plans; the first action is the plan's own
    record = policy.last_plan
    assert record.status == ["feasible"]
    # An inverse-dynamics head that, from here on, answers far outside the data's action range.
    head = policy.planning_model.inverse_dynamics
    original = head.act
    head.act = lambda current, ahead, cond: original(current, ahead, cond) + 50.0
    action = policy.select_action(dict(observation))
    head.act = original
    low, high = policy.units.stat(ACTION, "min"), policy.units.stat(ACTION, "max")
    sent = policy.units.unnormalize(ACTION, action)
    assert bool(((sent >= low - 1e-5) & (sent <= high + 1e-5)).all())
    assert record.rejected_corrections == [1]
    np.testing.assert_allclose(record.executed_actions[0, 1], record.candidate_actions[0, record.chosen_index[0], 1], atol=1e-5)


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
@pytest.mark.parametrize("mask", [True, False])
def test_states_padded_past_the_episode_end_carry_no_loss(policy_type, mask, pusht_state_dataset):
    """A window that runs past its episode's end is padded by LeRobot with copies of the last frame,
    recorded before the final action: learned, they teach plans to stop short of the goal."""
    policy, _, preprocessor, _, dataset = policy_and_batch(policy_type, pusht_state_dataset, do_mask_loss_for_padding=mask)
    last = dataset.meta.episodes["dataset_to_index"][0] - 1  # the first episode's last frames
    samples = [dataset[i] for i in range(last - 5, last + 1)]
    batch = preprocessor(torch.utils.data.default_collate(samples))
    pad = batch[f"{OBS_STATE}_is_pad"][:, policy.config.n_obs_steps - 1 :]  # (B, H) future frames
    assert pad.any() and (~pad).any()

    outputs = {}
    model = policy.model
    model.unet.register_forward_hook(lambda module, args, out: outputs.setdefault("unet", out.retain_grad() or out))
    if policy_type == "decision_diffuser":  # its inverse dynamics learns from (s_t, s_t+1) pairs
        model.inverse_dynamics.register_forward_hook(lambda module, args, out: outputs.setdefault("id", out.retain_grad() or out))
    torch.manual_seed(0)
    policy.forward(batch)[0].backward()
    grad = outputs["unet"].grad.abs().sum(dim=-1) if policy_type == "decision_diffuser" else \
        outputs["unet"].grad[..., model.action_dim :].abs().sum(dim=-1)  # (B, H): the state columns
    grad, next_pad = grad[:, 1:], pad[:, 1:]  # step 0 is the inpainted current state: never a loss
    assert (grad[~next_pad] > 0).all()
    assert (grad[next_pad] == 0).all() == mask
    if policy_type == "decision_diffuser":  # the pair (last frame, its copy) is not a transition
        pair_grad = outputs["id"].grad.abs().sum(dim=-1)  # (B, H - 1)
        assert (pair_grad[next_pad] == 0).all() == mask and (pair_grad[~pad[:, 1:]] > 0).all()


def test_decision_diffuser_ranks_its_candidates_by_a_value_head_when_asked(pusht_state_dataset):
    ranked, batch, *_ = policy_and_batch("decision_diffuser", pusht_state_dataset, train_value=True, num_candidates=4)
    loss, info = ranked.forward(batch)
    assert info["value_loss"] > 0 and loss.requires_grad
    record = ranked.eval().plan(current_observation(batch))
    assert record.scores.shape == (8, 4) and np.isfinite(record.scores).all()
    np.testing.assert_array_equal(record.chosen_index, record.scores.argmax(axis=1))
    unranked, *_ = policy_and_batch("decision_diffuser", pusht_state_dataset, num_candidates=4)
    assert unranked.model.value_head is None  # the paper's: the first feasible candidate runs
    record = unranked.eval().plan(current_observation(batch))
    assert (record.chosen_index == 0).all()


def test_decision_diffuser_value_head_without_returns_is_refused_with_the_fix():
    config = dataclasses.replace(make_config("decision_diffuser"), train_value=True)
    config.input_features = {OBS_STATE: PolicyFeature(type=FeatureType.STATE, shape=(2,)),
                             "observation.episode_return": PolicyFeature(type=FeatureType.STATE, shape=(1,))}
    config.output_features = {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(2,))}
    with pytest.raises(ValueError, match="--policy.train_value=true needs the returns-to-go feature `observation.return_to_go`"):
        config.validate_features()
