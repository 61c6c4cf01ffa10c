"""Planning through frozen TorchScript graphs (`--policy.frozen_inference`, on by default on the CPU):
the same plans as the eager networks, a graph that follows the weights, and eager where it must be."""

import pytest
import torch
from policy_helpers import current_observation, policy_and_batch

from lerobot_diffuser.policies.common import inference_graph


def _chunk(policy, observation, noise_seed=5):
    policy.reset()
    torch.manual_seed(noise_seed)
    with torch.inference_mode():  # as lerobot-eval runs a policy
        return policy.predict_action_chunk(observation)


@pytest.mark.parametrize("policy_type", ["diffuser", "decision_diffuser"])
def test_frozen_graphs_plan_what_the_eager_networks_plan(policy_type, pusht_state_dataset):
    overrides = {"num_candidates": 4} if policy_type == "diffuser" else {}
    policy, batch, *_ = policy_and_batch(policy_type, pusht_state_dataset, batch_size=2, **overrides)
    policy.eval()
    observation = current_observation(batch)
    frozen = _chunk(policy, observation)
    unet = policy.planning_model.unet
    assert unet in inference_graph._GRAPHS and unet not in inference_graph._EAGER_ONLY, "planned eagerly"
    policy.config.frozen_inference = False
    eager = _chunk(policy, observation)
    torch.testing.assert_close(frozen, eager, rtol=1e-5, atol=1e-5)
    if policy_type == "diffuser" and policy.planning_model.value_head is not None:
        assert policy.planning_model.value_head in inference_graph._GRAPHS


def test_a_graph_follows_the_weights_and_stays_out_of_training(pusht_state_dataset):
    policy, batch, *_ = policy_and_batch("diffuser", pusht_state_dataset, batch_size=2, num_candidates=1)
    policy.eval()
    observation = current_observation(batch)
    before = _chunk(policy, observation)
    with torch.no_grad():  # an in-place update, as load_state_dict and the weight average make
        for parameter in policy.planning_model.unet.parameters():
            parameter.mul_(0.5)
    after = _chunk(policy, observation)
    assert not torch.allclose(before, after)
    policy.config.frozen_inference = False
    torch.testing.assert_close(after, _chunk(policy, observation), rtol=1e-5, atol=1e-5)

    # training mode and autograd always run the eager module (a frozen graph has no gradients)
    unet = policy.planning_model.unet
    x = torch.randn(3, policy.config.horizon, policy.planning_model.transition_dim)
    t = torch.full((3,), 4, dtype=torch.long)
    cond = torch.randn(3, policy.planning_model.encoder.output_dim)
    unet.train()
    out = inference_graph.run(unet, x, t, cond)
    assert out.requires_grad
    with torch.no_grad():
        inference_graph.run(unet, x, t, cond)
    shapes = inference_graph._GRAPHS[unet][1]
    assert not any(key[0][0] == (3, *x.shape[1:]) for key in shapes), "a graph was built in training mode"
    unet.eval()
    out = inference_graph.run(unet, x, t, cond)
    assert out.requires_grad
    with torch.no_grad():
        torch.testing.assert_close(inference_graph.run(unet, x, t, cond), unet(x, t, cond), rtol=1e-5, atol=1e-5)
    assert any(key[0][0] == tuple(x.shape) for key in shapes)


def test_a_plan_reads_each_networks_weights_once(pusht_state_dataset, monkeypatch):
    """The weights' versions are read once per network per plan, not at every denoising step;
    a change between plans is still seen (test above)."""
    policy, batch, *_ = policy_and_batch("diffuser", pusht_state_dataset, batch_size=2, num_candidates=4)
    policy.eval()
    observation = current_observation(batch)
    _chunk(policy, observation)
    reads, calls = [], []
    real_key, real_run = inference_graph._weights_key, inference_graph.run
    monkeypatch.setattr(inference_graph, "_weights_key", lambda module: reads.append(module) or real_key(module))
    monkeypatch.setattr(inference_graph, "run", lambda module, *a, **k: calls.append(module) or real_run(module, *a, **k))
    _chunk(policy, observation)
    unet = policy.planning_model.unet
    assert calls.count(unet) > 1
    assert reads.count(unet) == 1 and len(reads) == len(set(map(id, calls)))
    with torch.no_grad():  # outside a plan: read at every call
        inference_graph.run(unet, *_unet_inputs(policy))
        inference_graph.run(unet, *_unet_inputs(policy))
    assert reads.count(unet) == 3


def _unet_inputs(policy):
    model = policy.planning_model
    x = torch.randn(2, policy.config.horizon, model.transition_dim)
    return x, torch.full((2,), 4, dtype=torch.long), torch.randn(2, model.encoder.output_dim)
