"""The value head has Diffuser's ValueFunction information: diffusion time in every block, time positions kept."""

import torch

from lerobot_diffuser.policies.common.networks import ValueHead

H, D = 32, 4


def _head():
    torch.manual_seed(0)
    return ValueHead(D, H, hidden_dim=64, time_embed_dim=32, kernel_size=5, n_groups=8)


def test_the_same_event_at_another_time_along_the_plan_has_another_value():
    # A mean-pooled convolutional head gives these two exactly the same value (translation by an
    # even number of steps, away from the borders): it cannot tell an early arrival from a late one.
    trajectory = torch.zeros(2, H, D)
    trajectory[0, 12, 0] = 1.0
    trajectory[1, 14, 0] = 1.0
    with torch.no_grad():
        value = _head()(trajectory, torch.full((2,), 50))
    assert (value[0] - value[1]).abs() > 1e-3


def test_every_block_sees_the_diffusion_time():
    head = _head()
    outputs = []
    hooks = [blocks[0].register_forward_hook(lambda module, args, out: outputs.append(out)) for blocks in head.blocks]
    trajectory = torch.randn(1, H, D)
    with torch.no_grad():
        head(trajectory, torch.tensor([5]))
        head(trajectory, torch.tensor([95]))
    for hook in hooks:
        hook.remove()
    n_blocks = len(head.blocks)
    assert n_blocks >= 2
    for early, late in zip(outputs[:n_blocks], outputs[n_blocks:], strict=True):
        assert not torch.allclose(early, late)


def test_the_value_gradient_reaches_every_step_of_the_plan():
    head = _head()
    trajectory = torch.randn(3, H, D, requires_grad=True)
    (gradient,) = torch.autograd.grad(head(trajectory, torch.full((3,), 20)).sum(), trajectory)
    assert (gradient.abs().sum(dim=(0, 2)) > 0).all()
