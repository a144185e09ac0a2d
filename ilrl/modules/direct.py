"""Calling a TensorDictModule's network directly on tensors, where that gives the same result.

tensordict 0.14's ``TensorDictModule`` passes every output through ``TensorDict.from_any``, which
runs ``importlib.util.find_spec("pandas")`` on each call (about 60 µs on this machine, about 10% of
a 2x256 BC update); the losses and reward transforms skip that round trip on their hot paths.
"""

from __future__ import annotations

from tensordict import TensorDictBase
from tensordict.nn import TensorDictModule, TensorDictModuleBase
from tensordict.utils import NestedKey
from torch import nn


def direct_network(module: TensorDictModuleBase, out_key: NestedKey | None = None) -> nn.Module | None:
    """The ``nn.Module`` inside a plain :class:`~tensordict.nn.TensorDictModule` (called
    positionally on its in_keys' tensors, it computes exactly what the TensorDictModule writes), or
    ``None`` for any other module (hooks, kwargs, methods, a subclass such as ``SafeModule``).
    With ``out_key``, the module must write that key alone."""
    out_keys = module.out_keys
    if (
        type(module) is TensorDictModule
        and (out_key is None or list(out_keys) == [out_key])
        and module._kwargs is None
        and module.method is None
        and not module._forward_hooks
        and not module._forward_pre_hooks
    ):
        return module.module
    return None


def module_outputs(module: TensorDictModuleBase, tensordict: TensorDictBase) -> dict:
    """``{out_key: tensor}`` of what ``module`` writes on ``tensordict``, without writing it back;
    through :func:`direct_network` when it can.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> net = TensorDictModule(torch.nn.Linear(2, 1), ["observation"], ["logits"])
        >>> td = TensorDict({"observation": torch.zeros(3, 2)}, [3])
        >>> torch.equal(module_outputs(net, td)["logits"], net(td)["logits"])
        True
    """
    network = direct_network(module)
    if network is None:
        out = module(tensordict.select(*module.in_keys, strict=True))
        return {key: out.get(key) for key in module.out_keys}
    outputs = network(*(tensordict.get(key) for key in module.in_keys))
    if not isinstance(outputs, tuple):
        outputs = (outputs,)
    if len(outputs) != len(module.out_keys):
        raise RuntimeError(f"{type(network).__name__} returned {len(outputs)} outputs for out_keys {module.out_keys}")
    return dict(zip(module.out_keys, outputs))


def module_output(module: TensorDictModuleBase, tensordict: TensorDictBase, out_key: NestedKey | None = None):
    """The tensor ``module`` writes under ``out_key`` (default its first out key)."""
    return module_outputs(module, tensordict)[module.out_keys[0] if out_key is None else out_key]


def parameter_module(actor: TensorDictModuleBase) -> TensorDictModuleBase | None:
    """The module computing a probabilistic actor's distribution parameters: the first of
    ``ProbabilisticActor(module, ...)``'s two parts, or ``None`` for any other layout."""
    parts = getattr(actor, "module", None)
    if isinstance(parts, nn.ModuleList) and len(parts) == 2 and hasattr(actor, "get_dist_params"):
        return parts[0]
    return None
