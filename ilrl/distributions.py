"""Distribution math the actors, the losses and the fast update paths share."""

from __future__ import annotations

import math

import torch
from torch.nn import functional as F


def tanh_log_abs_det_jacobian(pre_tanh: torch.Tensor) -> torch.Tensor:
    """log|d tanh(u)/du| = log(1 - tanh²u) elementwise, in the stable form 2(log 2 - u - softplus(-2u))
    (finite for every u, where log(1 - tanh²u) underflows to -inf for |u| beyond about 9).

    Example:
        >>> u = torch.tensor([0.0, 1.0, 30.0])
        >>> torch.allclose(tanh_log_abs_det_jacobian(u)[:2], torch.log(1 - torch.tanh(u[:2]) ** 2))
        True
        >>> bool(torch.isfinite(tanh_log_abs_det_jacobian(u)).all())
        True
    """
    return 2 * (math.log(2) - pre_tanh - F.softplus(-2 * pre_tanh))
