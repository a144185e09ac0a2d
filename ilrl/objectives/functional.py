"""Pure tensor math of ilrl's losses: no modules, no TensorDicts, so each formula can be read and
tested against its closed form on its own."""

from __future__ import annotations

import math

import torch
from torch.nn import functional as F

_LOG_SQRT_2PI = 0.5 * math.log(2 * math.pi)


def categorical_log_prob(logits: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
    """log π(a | s) of integer actions [...] under categorical logits [..., n]."""
    return logits.log_softmax(-1).gather(-1, action.long().unsqueeze(-1)).squeeze(-1)


def categorical_entropy(logits: torch.Tensor) -> torch.Tensor:
    """Exact entropy [...] of categorical logits [..., n]."""
    log_p = logits.log_softmax(-1)
    return -(log_p.exp() * log_p).sum(-1)


def normal_log_prob(loc: torch.Tensor, scale: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
    """log N(a; loc, diag(scale²)) summed over the last (action) dimension."""
    z = (action - loc) / scale
    return (-0.5 * z.pow(2) - scale.log() - _LOG_SQRT_2PI).sum(-1)


def normal_entropy(scale: torch.Tensor) -> torch.Tensor:
    """Exact entropy of a diagonal Gaussian, summed over the action dimension."""
    return (scale.log() + 0.5 + _LOG_SQRT_2PI).sum(-1)


def tanh_normal_log_prob(
    loc: torch.Tensor,
    scale: torch.Tensor,
    action: torch.Tensor,
    low: torch.Tensor | float = -1.0,
    high: torch.Tensor | float = 1.0,
    eps: float = 1e-6,
) -> torch.Tensor:
    """log-density of a = low + (high - low)(tanh(u) + 1)/2 with u ~ N(loc, scale²).

    Expert actions on (or beyond) the bounds have no finite pre-image, so they are first pulled
    inside by ``eps`` (in the [-1, 1] scale) rather than producing infinite losses.
    log|d tanh(u)/du| = log(1 - tanh²u) = 2(log 2 - u - softplus(-2u)), the stable form.
    """
    half_range = (torch.as_tensor(high) - torch.as_tensor(low)) / 2
    unit = ((action - low) / half_range - 1).clamp(-1 + eps, 1 - eps)
    pre_tanh = torch.atanh(unit)
    log_det = 2 * (math.log(2) - pre_tanh - F.softplus(-2 * pre_tanh))
    log_half_range = torch.log(half_range).to(loc).expand_as(loc)
    return normal_log_prob(loc, scale, pre_tanh) - (log_det + log_half_range).sum(-1)


def tanh_normal_entropy_estimate(loc: torch.Tensor, scale: torch.Tensor) -> torch.Tensor:
    """One-sample reparameterised estimate of the tanh-Gaussian entropy in the [-1, 1] scale
    (it has no closed form): H = E[-log p(tanh u)] = H_normal + E[log(1 - tanh² u)]."""
    pre_tanh = loc + scale * torch.randn_like(loc)
    log_det = 2 * (math.log(2) - pre_tanh - F.softplus(-2 * pre_tanh))
    return normal_entropy(scale) + log_det.sum(-1)
