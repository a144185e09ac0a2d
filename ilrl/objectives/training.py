"""One optimisation step on a loss module's output, shared by every recipe."""

from __future__ import annotations

import functools
import operator

import torch
from tensordict import TensorDictBase

from ilrl.run import check_finite


def fused_default(parameters) -> tuple[list, bool]:
    """The parameters as a list, and whether PyTorch's fused Adam kernel can take them (floating
    point, CPU or CUDA; ``parameters`` may be tensors or param-group dicts)."""
    parameters = list(parameters)
    tensors = [p for item in parameters for p in (item["params"] if isinstance(item, dict) else [item])]
    fusable = bool(tensors) and all(p.is_floating_point() and p.device.type in ("cpu", "cuda") for p in tensors)
    return parameters, fusable


def adam(parameters, *, optimizer_class: type = torch.optim.Adam, **kwargs) -> torch.optim.Optimizer:
    """``torch.optim.Adam`` (or ``AdamW`` by ``optimizer_class``), fused unless ``fused=False``
    is passed: the same update rule as the default (foreach) implementation in one kernel over
    every parameter. Small networks' updates are dominated by per-tensor dispatch, which the
    fused kernel saves (BENCHMARKS.md, BC, has the figures).
    Every ilrl optimizer is built here."""
    parameters, fusable = fused_default(parameters)
    if "fused" not in kwargs and "foreach" not in kwargs and not kwargs.get("differentiable", False):
        kwargs["fused"] = fusable or None
    return optimizer_class(parameters, **kwargs)


def total_loss(losses: TensorDictBase) -> torch.Tensor:
    """The sum of the ``loss_*`` entries (TorchRL's convention: only these are backpropagated; some
    TorchRL losses, e.g. ``DQNLoss``, name their single term ``loss``)."""
    terms = [value for name, value in losses.items() if name == "loss" or name.startswith("loss_")]
    if not terms:
        raise ValueError(f"the loss output has no loss_* entry (keys: {list(losses.keys())})")
    # A term without a graph (BC's zero loss_entropy when there is no bonus) adds nothing to the
    # gradient: leaving it out of the sum saves an op forward and backward on every update.
    # (sum() would also add its start value 0, one more op.)
    terms = [value for value in terms if value.requires_grad] or terms
    return functools.reduce(operator.add, terms)


def optimizer_step(
    losses: TensorDictBase,
    optimizer: torch.optim.Optimizer | list[torch.optim.Optimizer],
    *,
    step: int | None = None,
    max_grad_norm: float | None = None,
) -> dict[str, float]:
    """Check every ``loss_*`` term is finite (a NaN stops the run naming the term), backpropagate
    their sum once, clip each optimizer's parameters, step each optimizer; returns the scalar
    entries as floats (``loss/...`` and diagnostics).

    Several optimizers step only after the single backward pass, so no in-place parameter update
    can corrupt a graph that another term still needs (SAC's actor term reads the critic)."""
    check_finite(losses, step)
    optimizers = optimizer if isinstance(optimizer, (list, tuple)) else [optimizer]
    for opt in optimizers:
        opt.zero_grad(set_to_none=True)
    total_loss(losses).backward()
    for opt in optimizers:
        if max_grad_norm is not None:
            params = [p for group in opt.param_groups for p in group["params"]]
            torch.nn.utils.clip_grad_norm_(params, max_grad_norm)
        opt.step()
    return {name: value.item() for name, value in losses.items() if value.numel() == 1}


def optimizer_step_per_loss(
    losses: TensorDictBase,
    optimizers: dict[str, torch.optim.Optimizer],
    *,
    step: int | None = None,
) -> dict[str, float]:
    """One step of each optimizer on its own ``loss_*`` term, backpropagated into its own parameters only
    (``optimizers`` maps a term's name to its optimizer): for min-max losses whose players' terms share
    a graph with opposite signs. (A loss can instead put a gradient reversal,
    :func:`ilrl.objectives.functional.reverse_gradient`, where one player's output enters the other's
    network, as :class:`ilrl.objectives.ValueDICELoss` does, and take one backward pass with
    :func:`optimizer_step`.) Every optimizer steps after all the backward passes. Returns the scalar
    entries as floats.

    Example:
        >>> from tensordict import TensorDict
        >>> x, y = torch.nn.Parameter(torch.ones(())), torch.nn.Parameter(torch.ones(()))
        >>> opt_x, opt_y = torch.optim.SGD([x], lr=0.1), torch.optim.SGD([y], lr=0.1)
        >>> game = x * y  # x minimises it, y maximises it
        >>> _ = optimizer_step_per_loss(TensorDict({"loss_x": game, "loss_y": -game}, []),
        ...                             {"loss_x": opt_x, "loss_y": opt_y})
        >>> round(x.item(), 3), round(y.item(), 3)
        (0.9, 1.1)
    """
    check_finite(losses, step)
    names = list(optimizers)
    for name in names:
        if name not in losses.keys():
            raise KeyError(f"optimizer for {name!r}, which the loss output lacks (it has {list(losses.keys())})")
        optimizers[name].zero_grad(set_to_none=True)
    for i, name in enumerate(names):
        params = [p for group in optimizers[name].param_groups for p in group["params"]]
        losses[name].backward(inputs=params, retain_graph=i + 1 < len(names))
    for name in names:
        optimizers[name].step()
    return {name: value.item() for name, value in losses.items() if value.numel() == 1}
