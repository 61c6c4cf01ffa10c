"""Frozen TorchScript graphs of the planners' networks, for planning on the CPU.

A plan calls the temporal U-Net once per denoising step on every candidate at once (twice as many
rows for Decision Diffuser with guidance), and on a CPU that call is most of a plan. A graph traced
once per input shape and frozen (`torch.jit.trace` + `torch.jit.freeze` +
`torch.jit.optimize_for_inference`: weights folded in as constants, oneDNN convolutions with
pre-packed weights) runs the same U-Net faster and builds in about a second; its outputs equal the
eager module's to float precision. `torch.compile`, which PyTorch recommends instead, compiles for
minutes on a small CPU (docs/speed.md has the measurements).

Used only where it is safe: CPU tensors, the module in eval mode, no autograd (value guidance
differentiates through the value head and runs it eagerly), tensors only. A graph belongs to one
input shape and one version of the weights (any in-place update of a parameter, as loading a
state dict or the weight average does, makes a new one). Reading the weights' versions walks the
module tree, a noticeable share of a U-Net call, so inside `one_plan()` (which `PlannerPolicy.plan`
enters: a plan updates no weights) each module's is read once. If tracing fails, or a future
PyTorch drops these deprecated functions, the module runs eagerly from then on (one warning line).
"""

from __future__ import annotations

import contextlib
import contextvars
import logging
import warnings
import weakref

import torch
from torch import Tensor, nn

_GRAPHS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # module -> (weights key, {shape key: graph})
_EAGER_ONLY: weakref.WeakSet = weakref.WeakSet()
_MAX_SHAPES = 8
_PLAN_KEYS: contextvars.ContextVar[dict | None] = contextvars.ContextVar("plan_weights_keys", default=None)


class _Positional(nn.Module):
    """The module called with positional tensors only (what a trace records)."""

    def __init__(self, module: nn.Module):
        super().__init__()
        self.module = module

    def forward(self, *args: Tensor) -> Tensor:
        return self.module(*args)


def _weights_key(module: nn.Module) -> tuple:
    # Each submodule's own tensors: `module.parameters()` yields the same ones, at twice the cost
    # (it builds a prefixed name and a memo entry for every tensor).
    return tuple(
        (id(t), t._version)
        for m in module.modules()
        for tensors in (m._parameters, m._buffers)
        for t in tensors.values()
        if t is not None
    )


@contextlib.contextmanager
def one_plan():
    """Within it, `run` reads each module's weights key once: for code that updates no weights."""
    token = _PLAN_KEYS.set({})
    try:
        yield
    finally:
        _PLAN_KEYS.reset(token)


def _current_weights_key(module: nn.Module) -> tuple:
    keys = _PLAN_KEYS.get()
    if keys is None:
        return _weights_key(module)
    if module not in keys:
        keys[module] = _weights_key(module)
    return keys[module]


def _build(module: nn.Module, args: tuple[Tensor, ...]):
    with warnings.catch_warnings(), torch.inference_mode(False), torch.no_grad():
        warnings.simplefilter("ignore")  # deprecation notices; shape-check TracerWarnings of GroupNorm
        example = tuple(a.clone() for a in args)  # normal tensors, also when called under inference_mode
        traced = torch.jit.trace(_Positional(module).eval(), example, check_trace=False)
        return torch.jit.optimize_for_inference(torch.jit.freeze(traced))


def run(module: nn.Module, *args, enabled: bool = True) -> Tensor:
    """`module(*args)`, through a frozen graph where that is safe (see the module docstring)."""
    if (
        not enabled
        or module.training
        or torch.is_grad_enabled()
        or module in _EAGER_ONLY
        or not all(isinstance(a, Tensor) and a.device.type == "cpu" for a in args)
    ):
        return module(*args)
    weights = _current_weights_key(module)
    cached = _GRAPHS.get(module)
    if cached is None or cached[0] != weights:
        cached = (weights, {})
        _GRAPHS[module] = cached
    graphs = cached[1]
    key = tuple((tuple(a.shape), a.dtype) for a in args)
    graph = graphs.get(key)
    if graph is None:
        try:
            graph = _build(module, args)
        except Exception as error:  # noqa: BLE001 (any failure: the eager module is always right)
            logging.getLogger(__name__).warning(
                "frozen inference graph of %s unavailable (%s: %s); planning with the eager module "
                "(set --policy.frozen_inference=false to skip the attempt)",
                type(module).__name__, type(error).__name__, str(error).splitlines()[0] if str(error) else "")
            _EAGER_ONLY.add(module)
            return module(*args)
        if len(graphs) >= _MAX_SHAPES:
            graphs.pop(next(iter(graphs)))
        graphs[key] = graph
    return graph(*args)
